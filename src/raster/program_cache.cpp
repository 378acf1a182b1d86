#include "raster/program_cache.h"

#include <chrono>
#include <vector>

#include "core/error.h"
#include "raster/gl_program.h"

namespace lx::raster {

ProgramCache::~ProgramCache() {
  for (auto& [bits, p] : programs_) glDeleteProgram(p->id);
}

Program& ProgramCache::get(const FeatureKey& key, size_t* built) {
  uint64_t bits = key.bits();
  if (auto it = programs_.find(bits); it != programs_.end()) return *it->second;

  auto t0 = std::chrono::steady_clock::now();
  struct AddTime {  // on every way out, a driver error included
    double& to;
    std::chrono::steady_clock::time_point t0;
    ~AddTime() { to += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count(); }
  } add{build_ms_, t0};
  ShaderSource src = compose_shader(key, limits_);
  GLuint id = link_program(src.vertex, src.fragment, "program for [" + key.describe() + "]", true);

  auto p = std::make_unique<Program>();
  p->id = id;
  p->key = key;
  auto loc = [&](const char* name) { return glGetUniformLocation(id, name); };
  p->u = {loc("u_model"),       loc("u_normal_matrix"), loc("u_view_proj"),   loc("u_eye"), loc("u_view_forward"),
          loc("u_mat_ambient"), loc("u_mat_diffuse"),   loc("u_mat_emissive"), loc("u_mat_alpha"),
          loc("u_alpha_ref"),   loc("u_ambient"),       loc("u_sun_color"),   loc("u_sun_dir"),
          loc("u_light_count"), loc("u_draw_light_count"), loc("u_dropped"), loc("u_cell_origin"), loc("u_cell_scale"), loc("u_cell_dims"), loc("u_cells"),
          loc("u_fog_color"),   loc("u_fog_start"),     loc("u_fog_end"),     loc("u_debug_radius"),
          loc("u_highlight_light")};
  glUseProgram(id);
  for (int i = 0; i < kShaderSlots; ++i) {
    auto s = static_cast<ShaderSlot>(i);
    GLint l = loc((std::string("u_tex_") + slot_name(s)).c_str());
    if (l >= 0) glUniform1i(l, texture_unit(s));
  }
  GLuint block = glGetUniformBlockIndex(id, "Lights");
  if (block != GL_INVALID_INDEX) glUniformBlockBinding(id, block, kLightBlockBinding);
  GLuint draw_block = glGetUniformBlockIndex(id, "DrawLights");
  if (draw_block != GL_INVALID_INDEX) glUniformBlockBinding(id, draw_block, kDrawLightBlockBinding);
  glUseProgram(0);
  gl::check("program setup");

  Program& ref = *p;
  programs_.emplace(bits, std::move(p));
  if (built) ++*built;
  return ref;
}

}  // namespace lx::raster
