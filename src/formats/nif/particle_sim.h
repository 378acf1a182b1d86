// NIF particle systems at a moment: the particles alive `time` seconds after
// the model appeared, in the particle system's own space (the NiParticles
// object's frame), simulated from the saved particles and the emitter the
// way OpenMW runs them (components/nifosg/nifloader.cpp handleParticleSystem
// and friends, components/nifosg/particle.cpp, on top of osgParticle).
//
// describe_particles() reads what the simulation needs out of a File into
// plain data, so that a parsed model can be kept and simulated later at any
// time; simulate() is a pure function of that description, the time and a
// seed: the same arguments give the same particles on any thread.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <variant>
#include <vector>

#include "formats/nif/keyframes.h"
#include "formats/nif/math.h"
#include "formats/nif/types.h"

namespace lx::nif {

class File;

// One particle as drawn: a camera-facing square centred on `position` whose
// half side is `size` (osgParticle draws a quad from -size to +size along
// the view's right and up axes), in the colour `color` (alpha included).
struct Particle {
  Vec3 position;
  float size = 0;
  Color4 color{1, 1, 1, 1};
};

// The modifiers OpenMW applies (nifloader.cpp handleParticlePrograms);
// NiParticleRotation has no effect there, so none here.
struct GrowFadeModifier {
  float grow = 0, fade = 0;
};
struct GravityModifier {
  float force = 0, decay = 0;
  bool point = false;  // NiGravity field type 1; 0 is wind, a fixed direction
  Vec3 position, direction;  // direction normalised (or zero)
};
struct BombModifier {
  float range = 0, duration = 0, strength = 0, start = 0;
  uint32_t decay_type = 0;      // 0 none, 1 linear, 2 exponential
  uint32_t symmetry_type = 0;   // 0 spherical, 1 cylindrical, 2 planar
  Vec3 position, direction;     // direction normalised (or zero)
};
struct ColorModifier {
  KeyGroup<Color4> keys;  // over the particle's age / life span, 0..1
};
struct PlanarCollider {
  float bounce = 0;
  float extent_x = 0, extent_y = 0;  // the collider's two sizes, in file order
  Vec3 position, x_axis, y_axis;
  Vec3 normal;     // the stored plane normal negated, as OpenMW builds its plane
  float distance = 0;
};
struct SphericalCollider {
  float bounce = 0, radius = 0;
  Vec3 center;
};
using ParticleModifierDesc =
    std::variant<GrowFadeModifier, GravityModifier, BombModifier, ColorModifier, PlanarCollider, SphericalCollider>;

struct ParticleSystemDesc {
  int32_t block = -1;             // the NiParticles object
  int32_t controller_block = -1;  // its NiParticleSystemController
  // The flags of the nearest NiBSAnimationNode / NiBSParticleNode above:
  // 0x20 auto-play (the controller runs on frame time), 0x80 local space.
  uint16_t anim_flags = 0;
  bool auto_play() const { return (anim_flags & 0x20) != 0; }

  // The saved particles that start alive, in particle-system space.
  struct Saved {
    Vec3 position, velocity;
    float age = 0, life_span = 0, size = 0;
  };
  std::vector<Saved> saved;
  size_t quota = 0;  // most particles alive at once (capped: kMaxParticlesPerSystem)
  float initial_size = 1;
  Color4 initial_color{1, 1, 1, 1};

  // The controller's timing (NiTimeController), for the emit window.
  uint16_t controller_flags = 0;
  float frequency = 1, phase = 0, start_time = 0, stop_time = 0;

  // The emitter. A system that names one but whose node is not drawn (hidden,
  // or not reached) has has_emitter set and no frames: it emits nothing, as
  // in OpenMW, where a hidden emitter node stops firing.
  bool has_emitter = false;
  float emit_start = 0, emit_stop = 0;
  float birth_rate = 0;  // particles per second
  float speed_min = 0, speed_max = 0;
  float planar = 0, planar_variation = 0, declination = 0, declination_variation = 0;
  float lifetime = 0, lifetime_variation = 0;
  Vec3 box;  // the emitter box's full sizes, centred on the emitter
  // Emitter frames in particle-system space, scale removed: the emitter
  // object, or for NiBSPArrayController each NiNode under it, one picked at
  // random per burst.
  std::vector<Transform> emitter_frames;
  // With NiBSPArrayController's "at node" flag: each frame's parent, the
  // burst starting at a random point between the two.
  std::vector<Transform> emitter_parents;

  std::vector<ParticleModifierDesc> modifiers;  // the modifier chain, then the collider chain
};

// Limits on what one system may cost, so that a hostile file cannot make the
// simulation allocate or loop without bound. Real Morrowind systems keep at
// most a few hundred particles.
inline constexpr size_t kMaxParticlesPerSystem = 4096;
inline constexpr size_t kMaxParticleModifiers = 64;
inline constexpr size_t kMaxEmitterFrames = 1024;
// The simulation steps at 30 Hz ...
inline constexpr float kParticleStep = 1.0f / 30.0f;
// ... for at most this many steps (100 s); a later time takes longer steps.
inline constexpr size_t kMaxParticleSteps = 3000;
// And at most this many particle updates in all: a system with a large
// quota takes fewer, longer steps.
inline constexpr size_t kMaxParticleWork = size_t{1} << 21;

// The model-space transform of every block that the model view's walk
// reaches (same root, hidden and collision rules as build_model), indexed
// by block; nullopt for the others.
using ObjectTransforms = std::vector<std::optional<Transform>>;

// What simulate() needs for the particle object `block` (a NiParticles),
// whose model-space transform is `world`, under animation flags
// `anim_flags`; nullopt when the object has no active particle controller
// (OpenMW then draws nothing for it). Never throws on odd values: counts
// are capped by the limits above and links are checked.
std::optional<ParticleSystemDesc> describe_particles(const File& file, int32_t block, const Transform& world,
                                                     uint16_t anim_flags, const ObjectTransforms& objects);

// The particles alive `time` seconds after the model appeared (negative or
// non-finite times count as 0). `seed` picks the random sequence.
std::vector<Particle> simulate(const ParticleSystemDesc& system, float time, uint64_t seed);

// The controller's time for an elapsed time t (OpenMW's ControllerFunction,
// components/nifosg/controller.cpp): t·frequency + phase, then outside
// [start, stop] wrapped (cycle), mirrored (reverse) or clamped (constant)
// by the flags' bits 1-2.
float controller_time(uint16_t flags, float frequency, float phase, float start, float stop, float t);

}  // namespace lx::nif
