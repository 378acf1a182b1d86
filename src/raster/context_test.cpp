#include <gtest/gtest.h>

#include <cstdlib>

#include "raster/gl.h"
#include "raster/raster_test_util.h"

namespace lx::raster {

TEST(Context, HeadlessClearsAnFboAndReadsAPixelBack) {
  Context& ctx = test::context();
  ctx.make_current();
  EXPECT_TRUE(ctx.platform().rfind("egl-", 0) == 0) << ctx.platform();
  GLuint fbo = 0, rb = 0;
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glGenRenderbuffers(1, &rb);
  glBindRenderbuffer(GL_RENDERBUFFER, rb);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 4, 4);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
  ASSERT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER), GLenum(GL_FRAMEBUFFER_COMPLETE));
  glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  uint8_t px[4] = {};
  glReadPixels(1, 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteFramebuffers(1, &fbo);
  glDeleteRenderbuffers(1, &rb);
  EXPECT_EQ(px[0], 51);
  EXPECT_EQ(px[1], 102);
  EXPECT_EQ(px[2], 153);
  EXPECT_EQ(px[3], 255);
}

TEST(Context, ReportsWhatTheDriverOffers) {
  const Capabilities& c = test::context().caps();
  EXPECT_FALSE(c.renderer.empty());
  EXPECT_GE(c.max_samples, 1);
  EXPECT_GE(c.max_uniform_block_size, 16384);  // GL 3.3's guarantee: room for 256 lights
  EXPECT_GE(c.max_anisotropy, 1.0f);
}

TEST(Context, AnEmptySceneRendersTheBackground) {
  scene::Scene s;
  Renderer r(test::context(), s, nullptr);
  RasterOptions o = test::small(32, 16);
  o.background = glm::vec3(1.0f, 0.0f, 0.5f);
  Image img = r.render(s.camera, o);
  ASSERT_EQ(img.width, 32u);
  ASSERT_EQ(img.height, 16u);
  EXPECT_EQ(test::pixel(img, 31, 15), glm::ivec4(255, 0, 128, 255));
  EXPECT_TRUE(r.warnings().empty());
}

// Each EGL platform either gives a context that draws, named after it, or
// fails with a message that says which platform failed and why.
TEST(Context, EachEglPlatformDrawsOrSaysWhyNot) {
  const std::pair<EglPlatform, const char*> platforms[] = {
      {EglPlatform::Surfaceless, "egl-surfaceless"}, {EglPlatform::Device, "egl-device"}, {EglPlatform::Default, "egl-default"}};
  int working = 0;
  for (auto [platform, name] : platforms) {
    std::unique_ptr<Context> ctx;
    try {
      ctx = Context::headless(platform);
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
      continue;
    }
    ++working;
    EXPECT_EQ(ctx->platform(), name);
    scene::Scene s;
    Renderer r(*ctx, s, nullptr);
    RasterOptions o = test::small(8, 8);
    o.background = glm::vec3(0.0f, 1.0f, 0.0f);
    EXPECT_EQ(test::pixel(r.render(s.camera, o), 3, 3), glm::ivec4(0, 255, 0, 255)) << name;
  }
  EXPECT_GE(working, 1);
}

TEST(Context, AWindowWithoutADisplayIsAClearError) {
  if (std::getenv("DISPLAY") || std::getenv("WAYLAND_DISPLAY")) GTEST_SKIP() << "a display is present";
  try {
    Context::window(64, 64, "test");
    FAIL() << "a window opened without a display";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open a window"), std::string::npos) << e.what();
  }
}

TEST(Context, RefusesAFrameSizeOutsideTheDriversLimits) {
  scene::Scene s;
  Renderer r(test::context(), s, nullptr);
  RasterOptions o = test::small(0, 10);
  EXPECT_THROW(r.render(s.camera, o), Error);
  EXPECT_THROW(r.read(), Error);  // nothing drawn yet
}

}  // namespace lx::raster
