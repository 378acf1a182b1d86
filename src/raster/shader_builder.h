// GLSL 3.30 programs composed from pieces, one per feature of a FeatureKey.
// A piece adds its own inputs, uniforms and functions (declarations) and the
// lines it contributes to main() at its stage of the shading pipeline
// (FORMATS.md 3.4: base x dark, alpha test, x detail*2, decals, x lighting,
// + glow map, fog; then the light glow and debug overlays).
#pragma once

#include <string>
#include <vector>

#include "raster/features.h"

namespace lx::raster {

struct ShaderLimits {
  int light_buffer_classes = 2;  // light_buffer size classes the driver's blocks allow (64, 256, 1024 lights)
  int list_capacity = 256;       // lights in a draw's own block (a list, or a grid's lists end to end)
};

struct ShaderSource {
  std::string vertex, fragment;
};

// Main-body stages, in the order they run.
enum class Stage { Setup, Base, SurfaceAlpha, Dark, AlphaTest, Detail, Decal, Lighting, GlowMap, Fog, LightGlow, Debug, Output, Count };

class ShaderComposer {
 public:
  void vs_decl(const std::string& s) { vs_decls_ += s; }
  void vs_main(const std::string& s) { vs_main_ += s; }
  void fs_decl(const std::string& s) { fs_decls_ += s; }
  void fs_main(Stage stage, const std::string& s) { fs_stages_[static_cast<int>(stage)] += s; }
  void define(const std::string& name, const std::string& value) { defines_ += "#define " + name + " " + value + "\n"; }
  ShaderSource finish() const;

 private:
  std::string defines_, vs_decls_, vs_main_, fs_decls_;
  std::string fs_stages_[static_cast<int>(Stage::Count)];
};

ShaderSource compose_shader(const FeatureKey& key, const ShaderLimits& limits);

}  // namespace lx::raster
