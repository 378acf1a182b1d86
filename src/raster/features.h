// The feature key of a shader program: everything that changes the GLSL a
// draw needs, from its material and mesh (texture slots and their UV sets,
// vertex colours, lighting on or off, alpha test) and from the frame (fog,
// how lights are looped over, the attenuation curve, debug lights, glow).
// Programs are composed from one GLSL piece per feature and cached by the
// packed key, so a scene builds only the combinations it uses.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "scene/lighting.h"
#include "scene/scene.h"

namespace lx::raster {

// The texture slots the shading pipeline uses, in pipeline order
// (FORMATS.md 3.4). Gloss and bump maps are not drawn.
enum class ShaderSlot : uint8_t { Base, Dark, Detail, Glow, Decal0, Decal1, Decal2, Decal3, Count };
constexpr int kShaderSlots = static_cast<int>(ShaderSlot::Count);
constexpr int kMaxUvSets = 4;
scene::TextureSlot scene_slot(ShaderSlot s);
const char* slot_name(ShaderSlot s);

enum class VertexColors : uint8_t { None, Emissive, AmbientDiffuse };
// How a fragment finds its lights: loop over the whole light buffer, or over
// the draw's own list (per-object choice, nearest-camera choice, or the
// per-object radius cull of All mode), whose light data the renderer copies
// into a block of its own so that the loop reads it in order (an index into
// the shared buffer costs llvmpipe twice as much per light), or over the
// list of the grid cell of the draw's bounds that the fragment lies in.
enum class LightLoop : uint8_t { All, List, Grid };
constexpr int kMaxGridCells = 64;
constexpr int light_buffer_capacity(int size_class) { return 64 << (2 * size_class); }

struct FeatureKey {
  uint8_t textures = 0;               // bit i: ShaderSlot i sampled
  std::array<uint8_t, kShaderSlots> uv{};  // UV set per sampled slot (0 when not sampled)
  VertexColors vertex_colors = VertexColors::None;
  bool lit = true;
  bool alpha_test = false;
  scene::CompareFunc alpha_func = scene::CompareFunc::Always;  // Always when no test
  bool fog = false;
  LightLoop light_loop = LightLoop::All;
  scene::Attenuation attenuation = scene::Attenuation::Vanilla;
  bool debug_lights = false;
  bool debug_dropped = false;  // hatch the lights an object's limit dropped
  bool glow = false;
  bool orthographic = false;  // parallel eye rays (fog, glow and debug distances)
  bool blended = false;       // alpha goes to the blend; otherwise the frame gets 1
  // Size of the frame's light block, 64 << (2 * class) lights: llvmpipe
  // compares or copies a bound block whole at every draw, so it is sized to
  // the scene rather than to the driver's limit.
  uint8_t light_buffer = 0;

  bool has(ShaderSlot s) const { return textures & (1u << static_cast<int>(s)); }
  // The frame's light block: loops over every light (debug balls, glow, an
  // unculled All loop). Lit draws with lists read only their own block.
  bool needs_light_block() const { return debug_lights || glow || (lit && light_loop == LightLoop::All); }
  uint64_t bits() const;  // canonical packing: equal keys, equal bits
  std::string describe() const;
  bool operator==(const FeatureKey& o) const { return bits() == o.bits(); }
};

struct FeatureKeyHash {
  size_t operator()(const FeatureKey& k) const noexcept { return std::hash<uint64_t>()(k.bits()); }
};

// The frame's share of a key.
struct FrameFeatures {
  bool fog = false;
  LightLoop light_loop = LightLoop::All;
  scene::Attenuation attenuation = scene::Attenuation::Vanilla;
  bool debug_lights = false, debug_dropped = false, glow = false;
  bool orthographic = false;
  uint8_t light_buffer = 0;
};

FeatureKey with_frame(FeatureKey material_part, const FrameFeatures& frame);

}  // namespace lx::raster
