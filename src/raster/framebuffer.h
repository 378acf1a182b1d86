// Internal: the offscreen target a frame is drawn into: a multisampled
// colour + depth pair resolved into a single-sampled colour buffer, or the
// single-sampled pair alone.
#pragma once

#include "raster/gl.h"
#include "raster/image.h"

namespace lx::raster {

class Framebuffer {
 public:
  Framebuffer() = default;
  ~Framebuffer();
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;

  // (Re)creates the buffers when the size or sample count changes.
  void ensure(int width, int height, int samples);
  void bind_for_drawing() const;
  void resolve() const;  // multisampled to single-sampled; nothing to do otherwise
  Image read() const;    // the resolved colour, top row first
  void blit_to_default(int width, int height) const;
  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }

 private:
  void release();
  int width_ = 0, height_ = 0, samples_ = 0;
  GLuint msaa_fbo_ = 0, msaa_color_ = 0, msaa_depth_ = 0;
  GLuint fbo_ = 0, color_ = 0, depth_ = 0;
};

}  // namespace lx::raster
