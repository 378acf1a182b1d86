#include "raster/texture_cache.h"

#include <algorithm>
#include <exception>
#include <vector>

#include "core/error.h"

namespace lx::raster {

namespace {

constexpr GLenum kDxt1 = 0x83F1, kDxt3 = 0x83F2, kDxt5 = 0x83F3;  // EXT_texture_compression_s3tc
constexpr GLenum kMaxAnisotropy = 0x84FE;                          // GL_TEXTURE_MAX_ANISOTROPY

GLenum gl_format(scene::PixelFormat f) {
  switch (f) {
    case scene::PixelFormat::BC1: return kDxt1;  // RGBA so that 3-colour blocks keep their transparent texels
    case scene::PixelFormat::BC2: return kDxt3;
    case scene::PixelFormat::BC3: return kDxt5;
    case scene::PixelFormat::RGBA8: return GL_RGBA8;
  }
  return GL_RGBA8;
}

uint64_t level_bytes(scene::PixelFormat f, uint32_t w, uint32_t h) {
  if (f == scene::PixelFormat::RGBA8) return uint64_t(w) * h * 4;
  uint64_t blocks = uint64_t((w + 3) / 4) * ((h + 3) / 4);
  return blocks * (f == scene::PixelFormat::BC1 ? 8 : 16);
}

uint32_t chain_length(uint32_t w, uint32_t h) {
  uint32_t n = 1;
  for (uint32_t m = std::max(w, h); m > 1; m >>= 1) ++n;
  return n;
}

}  // namespace

TextureCache::TextureCache(const Capabilities& caps) : caps_(caps) {
  // Magenta and black squares of 4 texels: unmistakable at any distance.
  constexpr int kSize = 16;
  std::vector<uint8_t> px(kSize * kSize * 4);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      bool on = ((x / 4) + (y / 4)) % 2 == 0;
      uint8_t* p = &px[(y * kSize + x) * 4];
      p[0] = on ? 255 : 0, p[1] = 0, p[2] = on ? 255 : 0, p[3] = 255;
    }
  glGenTextures(1, &placeholder_);
  glBindTexture(GL_TEXTURE_2D, placeholder_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, kSize, kSize, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
  glBindTexture(GL_TEXTURE_2D, 0);
  gl::check("placeholder texture");
}

TextureCache::~TextureCache() {
  for (auto& [name, t] : textures_)
    if (!t.failed && t.id) glDeleteTextures(1, &t.id);
  glDeleteTextures(1, &placeholder_);
  for (auto& [k, s] : samplers_) glDeleteSamplers(1, &s);
}

const GpuTexture* TextureCache::find(const std::string& name) const {
  auto it = textures_.find(name);
  return it == textures_.end() ? nullptr : &it->second;
}

GpuTexture& TextureCache::get(const scene::TextureHandle& handle, const scene::TextureDecoder& decoder,
                              bool* loaded_now) {
  if (auto it = textures_.find(handle.name); it != textures_.end()) return it->second;
  if (loaded_now) *loaded_now = true;
  GpuTexture t;
  try {
    if (!decoder) throw Error("no texture decoder was given");
    scene::TextureData data = decoder(handle, caps_.s3tc);
    t = upload(data, handle.name);
  } catch (const std::exception& e) {
    t = GpuTexture{};
    t.failed = true;
    t.problem = e.what();
  }
  if (t.failed) {
    t.id = placeholder_;
    t.width = t.height = 16;
    t.levels = 1;
    t.internal_format = GL_RGBA8;
  }
  return textures_.emplace(handle.name, std::move(t)).first->second;
}

GpuTexture TextureCache::upload(const scene::TextureData& data, const std::string& name) {
  if (data.levels.empty()) throw Error("the decoder returned no levels");
  if (data.format != scene::PixelFormat::RGBA8 && !caps_.s3tc)
    throw Error("the decoder returned DXT blocks, which this driver cannot sample (no S3TC)");
  const scene::TextureLevel& top = data.levels.front();
  if (top.width == 0 || top.height == 0 || top.width > uint32_t(caps_.max_texture_size) ||
      top.height > uint32_t(caps_.max_texture_size))
    throw Error("size " + std::to_string(top.width) + "x" + std::to_string(top.height) + " is outside 1.." +
                std::to_string(caps_.max_texture_size));

  GpuTexture t;
  t.width = top.width;
  t.height = top.height;
  t.compressed = data.format != scene::PixelFormat::RGBA8;
  t.internal_format = gl_format(data.format);
  // Keep the levels that follow the chain's sizes and hold their bytes;
  // the first that does not ends the chain.
  size_t usable = 0;
  for (size_t i = 0; i < data.levels.size() && i < 32; ++i) {
    const scene::TextureLevel& l = data.levels[i];
    uint32_t ew = std::max(1u, top.width >> i), eh = std::max(1u, top.height >> i);
    std::string where = "level " + std::to_string(i);
    if (l.width != ew || l.height != eh) {
      t.problem = where + " is " + std::to_string(l.width) + "x" + std::to_string(l.height) + ", expected " +
                  std::to_string(ew) + "x" + std::to_string(eh);
      break;
    }
    uint64_t want = level_bytes(data.format, l.width, l.height);
    if (l.bytes.size() != want) {
      t.problem = where + " holds " + std::to_string(l.bytes.size()) + " bytes, expected " + std::to_string(want);
      break;
    }
    ++usable;
  }
  if (usable == 0) throw Error(t.problem);
  if (!t.problem.empty()) t.problem += "; the levels from there on are left out";

  gl::clear_errors();
  glGenTextures(1, &t.id);
  glBindTexture(GL_TEXTURE_2D, t.id);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (size_t i = 0; i < usable; ++i) {
    const scene::TextureLevel& l = data.levels[i];
    GLint level = static_cast<GLint>(i);
    if (t.compressed)
      glCompressedTexImage2D(GL_TEXTURE_2D, level, t.internal_format, GLsizei(l.width), GLsizei(l.height), 0,
                             GLsizei(l.bytes.size()), l.bytes.data());
    else
      glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA8, GLsizei(l.width), GLsizei(l.height), 0, GL_RGBA,
                   GL_UNSIGNED_BYTE, l.bytes.data());
  }
  t.levels = static_cast<int>(usable);
  // A chain that stops before 1x1 is still complete up to its last level.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, t.levels - 1);
  glBindTexture(GL_TEXTURE_2D, 0);
  if (GLenum e = glGetError(); e != GL_NO_ERROR) {
    glDeleteTextures(1, &t.id);
    gl::clear_errors();
    throw Error("the driver refused the upload (GL error " + std::to_string(e) + ")");
  }
  (void)name;
  return t;
}

void TextureCache::ensure_mips(GpuTexture& t) {
  if (t.failed || t.compressed || t.levels != 1 || (t.width == 1 && t.height == 1)) return;
  glBindTexture(GL_TEXTURE_2D, t.id);
  t.levels = static_cast<int>(chain_length(t.width, t.height));
  // glGenerateMipmap fills levels up to MAX_LEVEL only: raise it first.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, t.levels - 1);
  glGenerateMipmap(GL_TEXTURE_2D);
  glBindTexture(GL_TEXTURE_2D, 0);
}

GLuint TextureCache::sampler(const scene::TextureBinding& b) {
  int k = (b.wrap_s ? 1 : 0) | (b.wrap_t ? 2 : 0) | (b.mipmaps ? 4 : 0) | (b.linear ? 8 : 0);
  if (auto it = samplers_.find(k); it != samplers_.end()) return it->second;
  GLuint s = 0;
  glGenSamplers(1, &s);
  glSamplerParameteri(s, GL_TEXTURE_WRAP_S, b.wrap_s ? GL_REPEAT : GL_CLAMP_TO_EDGE);
  glSamplerParameteri(s, GL_TEXTURE_WRAP_T, b.wrap_t ? GL_REPEAT : GL_CLAMP_TO_EDGE);
  GLint min = b.linear ? (b.mipmaps ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR)
                       : (b.mipmaps ? GL_NEAREST_MIPMAP_NEAREST : GL_NEAREST);
  glSamplerParameteri(s, GL_TEXTURE_MIN_FILTER, min);
  glSamplerParameteri(s, GL_TEXTURE_MAG_FILTER, b.linear ? GL_LINEAR : GL_NEAREST);
  if (b.linear && b.mipmaps && caps_.max_anisotropy > 1.0f) glSamplerParameterf(s, kMaxAnisotropy, anisotropy_);
  samplers_.emplace(k, s);
  return s;
}

GLuint TextureCache::placeholder_sampler() {
  scene::TextureBinding b;
  b.mipmaps = false;
  b.linear = false;
  return sampler(b);
}

void TextureCache::set_anisotropy(float requested) {
  float a = std::clamp(requested, 1.0f, caps_.max_anisotropy);
  if (a == anisotropy_) return;
  anisotropy_ = a;
  if (caps_.max_anisotropy <= 1.0f) return;
  for (auto& [k, s] : samplers_)
    if ((k & 12) == 12) glSamplerParameterf(s, kMaxAnisotropy, a);
}

}  // namespace lx::raster
