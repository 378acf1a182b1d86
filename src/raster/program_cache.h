// Internal: compiled programs, one per feature key, kept by the context.
#pragma once

#include <memory>
#include <unordered_map>

#include "raster/features.h"
#include "raster/gl.h"
#include "raster/shader_builder.h"

namespace lx::raster {

// Texture unit of each ShaderSlot: its index.
constexpr GLint texture_unit(ShaderSlot s) { return static_cast<GLint>(s); }
constexpr GLuint kLightBlockBinding = 0;      // the frame's lights
constexpr GLuint kDrawLightBlockBinding = 1;  // the draw's list

struct Program {
  GLuint id = 0;
  FeatureKey key;
  struct {
    GLint model, normal_matrix, view_proj, eye, view_forward;
    GLint mat_ambient, mat_diffuse, mat_emissive, mat_alpha, alpha_ref;
    GLint ambient, sun_color, sun_dir, light_count, draw_light_count, dropped;
    GLint cell_origin, cell_scale, cell_dims, cells;
    GLint fog_color, fog_start, fog_end, debug_radius, highlight_light;
  } u{};
  uint64_t frame = ~0ull;  // the frame whose uniforms it holds
};

class ProgramCache {
 public:
  explicit ProgramCache(ShaderLimits limits) : limits_(limits) {}
  ~ProgramCache();
  ProgramCache(const ProgramCache&) = delete;
  ProgramCache& operator=(const ProgramCache&) = delete;

  // The program for `key`, compiled on first use; `built` is incremented
  // when it had to be. Throws lx::Error with the driver's log and the key.
  Program& get(const FeatureKey& key, size_t* built = nullptr);
  size_t size() const { return programs_.size(); }
  // Milliseconds spent composing, compiling and linking, in total.
  double build_ms() const { return build_ms_; }
  const ShaderLimits& limits() const { return limits_; }

 private:
  ShaderLimits limits_;
  std::unordered_map<uint64_t, std::unique_ptr<Program>> programs_;
  double build_ms_ = 0.0;
};

}  // namespace lx::raster
