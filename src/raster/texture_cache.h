// Internal: textures resident in a context, loaded once per TextureHandle
// name through the scene's TextureDecoder. DXT data goes up as it is
// (glCompressedTexImage2D, level by level) when the driver has S3TC; a
// texture that cannot be had becomes the shared magenta checker.
#pragma once

#include <map>
#include <string>
#include <unordered_map>

#include "raster/context.h"
#include "raster/gl.h"
#include "scene/texture_data.h"

namespace lx::raster {

struct GpuTexture {
  GLuint id = 0;  // the placeholder's id when failed
  uint32_t width = 0, height = 0;
  int levels = 0;
  bool compressed = false;
  GLenum internal_format = 0;
  bool failed = false;
  std::string problem;  // why it failed, or what was left out of it; empty when all is well
};

class TextureCache {
 public:
  explicit TextureCache(const Capabilities& caps);
  ~TextureCache();
  TextureCache(const TextureCache&) = delete;
  TextureCache& operator=(const TextureCache&) = delete;

  // The texture named by the handle; decoded and uploaded on the first call
  // for that name (then *loaded_now is set).
  GpuTexture& get(const scene::TextureHandle& handle, const scene::TextureDecoder& decoder, bool* loaded_now);
  const GpuTexture* find(const std::string& name) const;
  // Builds the mip chain of a single-level uncompressed texture.
  void ensure_mips(GpuTexture& t);

  // Sampler for a binding's wrap and filter; the placeholder's is nearest.
  GLuint sampler(const scene::TextureBinding& b);
  GLuint placeholder_sampler();
  void set_anisotropy(float requested);
  GLuint placeholder() const { return placeholder_; }

 private:
  GpuTexture upload(const scene::TextureData& data, const std::string& name);

  Capabilities caps_;
  GLuint placeholder_ = 0;
  float anisotropy_ = 1.0f;
  std::unordered_map<std::string, GpuTexture> textures_;
  std::map<int, GLuint> samplers_;  // by wrap_s | wrap_t | mipmaps | linear bits
};

}  // namespace lx::raster
