// Particle systems: the particle shapes and their data, the controller that
// emits them (NiParticleSystemController), and the modifiers and colliders
// chained off it. A static renderer can ignore all of it, but it must still
// be parsed: 4.0.0.2 blocks carry no sizes.
#pragma once

#include <cstdint>
#include <vector>

#include "formats/nif/controllers.h"
#include "formats/nif/geometry.h"

namespace lx::nif {

class NiColorData;
class NiParticleModifier;
class NiParticleCollider;
class NiParticleSystemController;

class NiParticles : public NiGeometry {
 public:
  LX_NIF_BLOCK(NiParticles);
};
class NiAutoNormalParticles : public NiParticles {
 public:
  LX_NIF_BLOCK_SAME(NiAutoNormalParticles)
};
class NiRotatingParticles : public NiParticles {
 public:
  LX_NIF_BLOCK_SAME(NiRotatingParticles)
};

class NiParticlesData : public NiGeometryData {
 public:
  uint16_t num_particles = 0;
  float particle_radius = 0;
  uint16_t num_active = 0;
  uint32_t has_sizes = 0;
  std::vector<float> sizes;  // num_vertices of them
  LX_NIF_BLOCK(NiParticlesData);
};
class NiAutoNormalParticlesData : public NiParticlesData {
 public:
  LX_NIF_BLOCK_SAME(NiAutoNormalParticlesData)
};
class NiRotatingParticlesData : public NiParticlesData {
 public:
  uint32_t has_rotations = 0;
  std::vector<Quat> rotations;  // num_vertices of them
  LX_NIF_BLOCK(NiRotatingParticlesData);
};

// The saved state of one particle.
struct ParticleInfo {
  Vec3 velocity;
  Vec3 rotation_axis;
  float age = 0, life_span = 0, last_update = 0;
  uint16_t spawn_generation = 0, code = 0;
};

class NiEmitterModifier : public Block {
 public:
  LX_NIF_BLOCK(NiEmitterModifier);
};

class NiParticleSystemController : public NiTimeController {
 public:
  float speed = 0, speed_variation = 0;
  float declination = 0, declination_variation = 0;
  float planar_angle = 0, planar_angle_variation = 0;
  Vec3 initial_normal{1, 0, 0};
  Color4 initial_color{1, 1, 1, 1};
  float initial_size = 1;
  float emit_start_time = 0, emit_stop_time = 0;
  uint8_t reset_particle_system = 0;
  float birth_rate = 0, lifetime = 0, lifetime_variation = 0;
  uint8_t use_birth_rate = 0, spawn_on_death = 0;
  Vec3 emitter_dimensions;
  Ptr<NiAVObject> emitter;
  uint16_t num_spawn_generations = 1;
  float percentage_spawned = 1;
  uint16_t spawn_multiplier = 0;
  float spawn_speed_chaos = 0, spawn_direction_chaos = 0;
  uint16_t num_valid = 0;
  std::vector<ParticleInfo> particles;
  Ref<NiEmitterModifier> emitter_modifier;
  Ref<NiParticleModifier> particle_modifier;
  Ref<NiParticleCollider> particle_collider;
  uint8_t static_target_bound = 0;
  LX_NIF_BLOCK(NiParticleSystemController);
};
class NiBSPArrayController : public NiParticleSystemController {
 public:
  LX_NIF_BLOCK_SAME(NiBSPArrayController)
};

// A modifier chain hangs off the controller through `next`.
class NiParticleModifier : public Block {
 public:
  Ref<NiParticleModifier> next;
  Ptr<NiParticleSystemController> controller;
  LX_NIF_ABSTRACT(NiParticleModifier);
};

class NiGravity : public NiParticleModifier {
 public:
  float decay = 0, force = 0;
  uint32_t field_type = 0;  // 0 wind (a fixed direction), 1 point (a fixed origin)
  Vec3 position, direction;
  LX_NIF_BLOCK(NiGravity);
};

class NiParticleBomb : public NiParticleModifier {
 public:
  float decay = 0, duration = 0, delta_v = 0, start = 0;
  uint32_t decay_type = 0;
  // nif.xml has this only from 4.1.0.12; Morrowind files have it already.
  uint32_t symmetry_type = 0;
  Vec3 position, direction;
  LX_NIF_BLOCK(NiParticleBomb);
};

class NiParticleColorModifier : public NiParticleModifier {
 public:
  Ref<NiColorData> color_data;
  LX_NIF_BLOCK(NiParticleColorModifier);
};

class NiParticleGrowFade : public NiParticleModifier {
 public:
  float grow = 0, fade = 0;
  LX_NIF_BLOCK(NiParticleGrowFade);
};

class NiParticleRotation : public NiParticleModifier {
 public:
  uint8_t random_initial_axis = 0;
  Vec3 initial_axis;
  float rotation_speed = 0;
  LX_NIF_BLOCK(NiParticleRotation);
};

class NiParticleCollider : public NiParticleModifier {
 public:
  float bounce = 0;
  LX_NIF_ABSTRACT(NiParticleCollider);
};

class NiPlanarCollider : public NiParticleCollider {
 public:
  float height = 0, width = 0;
  Vec3 position, x_vector, y_vector;
  Plane plane;
  LX_NIF_BLOCK(NiPlanarCollider);
};

class NiSphericalCollider : public NiParticleCollider {
 public:
  float radius = 0;
  Vec3 position;
  LX_NIF_BLOCK(NiSphericalCollider);
};

}  // namespace lx::nif
