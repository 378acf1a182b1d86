// Textures as the tracer samples them: RGBA8 mip chains decoded once through
// the application's TextureDecoder, sampled on the CPU with the filter a
// binding asks for (trilinear, bilinear without mips, or nearest) at a level
// of detail the caller derives from the ray's footprint.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"
#include "scene/texture_data.h"

namespace lx::trace {

struct Texture {
  struct Level {
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> rgba;  // rows top to bottom
  };
  std::vector<Level> levels;  // largest first, each half the one before
  bool placeholder = false;
};

// Builds the levels below `top` down to 1x1 with a 2x2 box filter (what
// glGenerateMipmap does for a texture that comes with one level).
std::vector<Texture::Level> build_mip_chain(Texture::Level top);

// Checks what a decoder returned and turns it into a Texture; throws
// lx::Error saying what is wrong.
Texture make_texture(scene::TextureData data, const std::string& name);

// The texture the tracer shows when one cannot be had: opaque magenta.
Texture placeholder_texture();

// Filtered lookup; uv with v = 0 at the top row, lod = log2 of texels per
// footprint (0 = level 0).
glm::vec4 sample_texture(const Texture& t, glm::vec2 uv, float lod, const scene::TextureBinding& b);

// out[k] = sample_texture(t, uv[k], lod[k], b) for k < n, bit for bit:
// eight lanes at a time with AVX2 where the CPU has it (texture_lanes.cpp).
void sample_texture_lanes(const Texture& t, const scene::TextureBinding& b, const glm::vec2* uv, const float* lod,
                          int n, glm::vec4* out);

class TextureCache {
 public:
  TextureCache() = default;
  // Decodes the scene's textures whose `wanted` flag is set, in parallel.
  // Failures become placeholders and a line in `warnings`.
  TextureCache(const scene::Scene& scene, const scene::TextureDecoder& decode, const std::vector<bool>& wanted,
               std::vector<std::string>& warnings);

  // nullptr for "no texture" (index -1 or not decoded).
  const Texture* get(int index) const {
    return index >= 0 && static_cast<size_t>(index) < textures_.size() && !textures_[index].levels.empty()
               ? &textures_[index]
               : nullptr;
  }

 private:
  std::vector<Texture> textures_;
};

}  // namespace lx::trace
