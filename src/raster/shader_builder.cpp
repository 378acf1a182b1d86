#include "raster/shader_builder.h"

#include "raster/shader_pieces.h"

namespace lx::raster {

ShaderSource ShaderComposer::finish() const {
  ShaderSource s;
  s.vertex = "#version 330 core\n" + defines_ + vs_decls_ + "void main() {\n" + vs_main_ + "}\n";
  s.fragment = "#version 330 core\n" + defines_ + fs_decls_ + "out vec4 o_color;\nvoid main() {\n";
  for (const std::string& stage : fs_stages_) s.fragment += stage;
  s.fragment += "  o_color = c;\n}\n";
  return s;
}

ShaderSource compose_shader(const FeatureKey& key, const ShaderLimits& limits) {
  ShaderComposer c;
  pieces::common(c, key.orthographic);
  bool uv_used[kMaxUvSets] = {};
  for (int i = 0; i < kShaderSlots; ++i)
    if (key.has(static_cast<ShaderSlot>(i))) uv_used[key.uv[i] % kMaxUvSets] = true;
  for (int set = 0; set < kMaxUvSets; ++set)
    if (uv_used[set]) pieces::uv_set(c, set);
  for (int i = 0; i < kShaderSlots; ++i)
    if (key.has(static_cast<ShaderSlot>(i))) pieces::texture(c, static_cast<ShaderSlot>(i), key.uv[i] % kMaxUvSets);
  pieces::vertex_colors(c, key.vertex_colors);
  if (!key.lit) pieces::unlit(c);
  if (key.alpha_test) pieces::alpha_test(c, key.alpha_func);
  if (key.lit || key.needs_light_block()) pieces::light_struct(c);
  if (key.needs_light_block()) pieces::light_block(c, light_buffer_capacity(key.light_buffer));
  if (key.lit) {
    pieces::attenuation(c, key.attenuation);
    pieces::light_loop(c, key.light_loop, limits);
  }
  pieces::lighting(c, key.lit);
  if (key.fog) pieces::fog(c);
  if (key.glow) pieces::light_glow(c, key.fog);
  if (key.debug_lights) pieces::debug_lights(c, key.debug_dropped, light_buffer_capacity(key.light_buffer));
  if (!key.blended) pieces::opaque_output(c);
  return c.finish();
}

}  // namespace lx::raster
