#include "raster/features.h"

namespace lx::raster {

scene::TextureSlot scene_slot(ShaderSlot s) {
  switch (s) {
    case ShaderSlot::Base: return scene::TextureSlot::Base;
    case ShaderSlot::Dark: return scene::TextureSlot::Dark;
    case ShaderSlot::Detail: return scene::TextureSlot::Detail;
    case ShaderSlot::Glow: return scene::TextureSlot::Glow;
    case ShaderSlot::Decal0: return scene::TextureSlot::Decal0;
    case ShaderSlot::Decal1: return scene::TextureSlot::Decal1;
    case ShaderSlot::Decal2: return scene::TextureSlot::Decal2;
    case ShaderSlot::Decal3: return scene::TextureSlot::Decal3;
    case ShaderSlot::Count: break;
  }
  return scene::TextureSlot::Base;
}

const char* slot_name(ShaderSlot s) {
  static const char* names[] = {"base", "dark", "detail", "glow", "decal0", "decal1", "decal2", "decal3"};
  return names[static_cast<int>(s)];
}

uint64_t FeatureKey::bits() const {
  uint64_t b = textures;  // bits 0-7
  for (int i = 0; i < kShaderSlots; ++i)
    if (has(static_cast<ShaderSlot>(i))) b |= static_cast<uint64_t>(uv[i] & 3u) << (8 + 2 * i);  // 8-23
  b |= static_cast<uint64_t>(vertex_colors) << 24;                                           // 24-25
  b |= static_cast<uint64_t>(lit) << 26;
  b |= static_cast<uint64_t>(alpha_test) << 27;
  b |= static_cast<uint64_t>(alpha_test ? static_cast<int>(alpha_func) : 0) << 28;  // 28-30
  b |= static_cast<uint64_t>(fog) << 31;
  // The light loop and the attenuation curve matter only to lit surfaces
  // (debug balls and glow read the light buffer but neither).
  if (lit) {
    b |= static_cast<uint64_t>(attenuation) << 32;  // 32-33
    b |= static_cast<uint64_t>(light_loop) << 39;   // 39-40
  }
  b |= static_cast<uint64_t>(debug_lights) << 35;
  b |= static_cast<uint64_t>(debug_lights && debug_dropped) << 36;
  b |= static_cast<uint64_t>(glow) << 37;
  b |= static_cast<uint64_t>(orthographic) << 38;
  b |= static_cast<uint64_t>(blended) << 41;
  if (needs_light_block()) b |= static_cast<uint64_t>(light_buffer & 3u) << 42;  // 42-43
  return b;
}

std::string FeatureKey::describe() const {
  std::string s;
  auto add = [&](const std::string& w) { s += s.empty() ? w : " " + w; };
  for (int i = 0; i < kShaderSlots; ++i)
    if (has(static_cast<ShaderSlot>(i)))
      add(std::string(slot_name(static_cast<ShaderSlot>(i))) + (uv[i] ? ":uv" + std::to_string(uv[i]) : ""));
  if (vertex_colors == VertexColors::Emissive) add("vc-emissive");
  if (vertex_colors == VertexColors::AmbientDiffuse) add("vc-ambient-diffuse");
  add(lit ? "lit" : "unlit");
  if (alpha_test) add("alpha-test:" + std::to_string(static_cast<int>(alpha_func)));
  if (fog) add("fog");
  if (lit) {
    add(light_loop == LightLoop::All ? "loop-all" : light_loop == LightLoop::List ? "loop-list" : "loop-grid");
    add(std::string(scene::attenuation_name(attenuation)));
  }
  if (debug_lights) add(debug_dropped ? "debug-lights+dropped" : "debug-lights");
  if (glow) add("glow");
  if (orthographic) add("ortho");
  if (blended) add("blended");
  if (needs_light_block()) add("lights:" + std::to_string(light_buffer_capacity(light_buffer)));
  return s;
}

FeatureKey with_frame(FeatureKey k, const FrameFeatures& f) {
  k.fog = f.fog;
  k.light_loop = f.light_loop;
  k.attenuation = f.attenuation;
  k.debug_lights = f.debug_lights;
  k.debug_dropped = f.debug_lights && f.debug_dropped;
  k.glow = f.glow;
  k.orthographic = f.orthographic;
  k.light_buffer = f.light_buffer;
  return k;
}

}  // namespace lx::raster
