#include "raster/framebuffer.h"

#include <cstring>
#include <vector>

#include "core/error.h"

namespace lx::raster {

namespace {

GLuint renderbuffer(GLenum format, int w, int h, int samples) {
  GLuint rb = 0;
  glGenRenderbuffers(1, &rb);
  glBindRenderbuffer(GL_RENDERBUFFER, rb);
  if (samples > 1)
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, w, h);
  else
    glRenderbufferStorage(GL_RENDERBUFFER, format, w, h);
  return rb;
}

void check_complete(const char* what) {
  GLenum s = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (s != GL_FRAMEBUFFER_COMPLETE) throw Error(std::string(what) + " is incomplete (status " + std::to_string(s) + ")");
}

}  // namespace

Framebuffer::~Framebuffer() { release(); }

void Framebuffer::release() {
  GLuint fbos[] = {msaa_fbo_, fbo_};
  GLuint rbs[] = {msaa_color_, msaa_depth_, color_, depth_};
  glDeleteFramebuffers(2, fbos);
  glDeleteRenderbuffers(4, rbs);
  msaa_fbo_ = msaa_color_ = msaa_depth_ = fbo_ = color_ = depth_ = 0;
  width_ = height_ = samples_ = 0;
}

void Framebuffer::ensure(int w, int h, int samples) {
  if (samples < 2) samples = 1;
  if (w == width_ && h == height_ && samples == samples_) return;
  release();
  gl::clear_errors();
  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  color_ = renderbuffer(GL_RGBA8, w, h, 1);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
  if (samples == 1) {
    depth_ = renderbuffer(GL_DEPTH24_STENCIL8, w, h, 1);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth_);
  }
  check_complete("the frame buffer");
  if (samples > 1) {
    glGenFramebuffers(1, &msaa_fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
    msaa_color_ = renderbuffer(GL_RGBA8, w, h, samples);
    msaa_depth_ = renderbuffer(GL_DEPTH24_STENCIL8, w, h, samples);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_color_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, msaa_depth_);
    check_complete("the multisampled frame buffer");
  }
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  gl::check("frame buffer creation");
  width_ = w, height_ = h, samples_ = samples;
}

void Framebuffer::bind_for_drawing() const {
  glBindFramebuffer(GL_FRAMEBUFFER, samples_ > 1 ? msaa_fbo_ : fbo_);
  glViewport(0, 0, width_, height_);
}

void Framebuffer::resolve() const {
  if (samples_ < 2) return;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo_);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

Image Framebuffer::read() const {
  Image img(static_cast<uint32_t>(width_), static_cast<uint32_t>(height_));
  std::vector<uint8_t> bottom_up(img.pixels.size());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
  gl::check("glReadPixels");
  size_t row = img.row_bytes();
  for (int y = 0; y < height_; ++y)
    std::memcpy(img.pixels.data() + size_t(y) * row, bottom_up.data() + size_t(height_ - 1 - y) * row, row);
  return img;
}

void Framebuffer::blit_to_default(int w, int h) const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_LINEAR);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace lx::raster
