// Textures: DXT resident compressed and sampled like the CPU decode, RGBA8
// with generated mips, the placeholder for what cannot be decoded.
#include <gtest/gtest.h>

#include "formats/image/dds_reader.h"
#include "formats/image/dds_writer.h"
#include "raster/gl.h"
#include "raster/raster_test_util.h"

namespace lx::raster {

namespace {

constexpr int N = 64;

image::Image pattern() {
  image::Image img(N, N);
  for (uint32_t y = 0; y < N; ++y)
    for (uint32_t x = 0; x < N; ++x) {
      uint8_t* p = img.at(x, y);
      p[0] = uint8_t(x * 4);
      p[1] = uint8_t(y * 4);
      p[2] = uint8_t(((x / 8 + y / 8) % 2) ? 220 : 30);
      p[3] = uint8_t(x < N / 2 ? 255 : 128 + y);
    }
  return img;
}

// What a tes3 decoder would return for a DDS file: its blocks level by
// level, or their RGBA8 decode.
struct DdsTexture {
  std::vector<uint8_t> file;
  scene::TextureData blocks, rgba;
  explicit DdsTexture(image::DdsWriteFormat f) {
    image::DdsWriteOptions o;
    o.format = f;
    file = image::write_dds(pattern(), o, true);
    image::DdsFile dds = image::parse_dds(file);
    blocks.format = f == image::DdsWriteFormat::Dxt1 ? scene::PixelFormat::BC1 : scene::PixelFormat::BC3;
    for (const image::DdsLevel& l : dds.faces[0].levels) {
      blocks.levels.push_back({l.width, l.height, std::vector<uint8_t>(l.data.begin(), l.data.end())});
      image::Image d = image::decode_level(dds, l);
      rgba.levels.push_back({d.width, d.height, d.pixels});
    }
  }
};

// A quad filling an N x N frame exactly, unlit, nearest-sampled: pixel
// (x, y) shows texel (x, y).
scene::Scene texel_scene(int texture_count = 1) {
  scene::Scene s;
  for (int i = 0; i < texture_count; ++i) test::add_texture(s, "textures\\t" + std::to_string(i) + ".dds");
  scene::Material m = test::unlit(glm::vec3(1.0f));
  m.slot(scene::TextureSlot::Base).texture = 0;
  m.slot(scene::TextureSlot::Base).mipmaps = false;
  m.slot(scene::TextureSlot::Base).linear = false;
  test::add_instance(s, test::add_mesh(s, test::quad(N / 2.0f)), test::add_material(s, m));
  return s;
}

GLint level_param(Context& ctx, unsigned id, GLint level, GLenum what) {
  ctx.make_current();
  glBindTexture(GL_TEXTURE_2D, id);
  GLint v = -1;
  glGetTexLevelParameteriv(GL_TEXTURE_2D, level, what, &v);
  glBindTexture(GL_TEXTURE_2D, 0);
  return v;
}

}  // namespace

class DxtUpload : public ::testing::TestWithParam<image::DdsWriteFormat> {};

TEST_P(DxtUpload, ResidentCompressedAndSampledLikeTheCpuDecode) {
  ASSERT_TRUE(test::context().caps().s3tc) << "llvmpipe offers S3TC; this test needs it";
  // A fresh context so that the texture name is not already resident.
  auto ctx = Context::headless();
  DdsTexture t(GetParam());
  test::MapDecoder dec;
  dec.compressed["textures\\t0.dds"] = t.blocks;
  dec.rgba["textures\\t0.dds"] = t.rgba;
  scene::Scene s = texel_scene();
  Renderer r(*ctx, s, dec.fn());
  EXPECT_EQ(r.stats().textures_compressed, 1u);
  EXPECT_EQ(r.stats().textures_decoded, 0u);
  auto info = r.texture_info("textures\\t0.dds");
  ASSERT_TRUE(info);
  EXPECT_EQ(info->levels, 7);  // 64 .. 1
  ctx->make_current();
  glBindTexture(GL_TEXTURE_2D, info->gl_id);
  GLint compressed = 0, format = 0, size = 0;
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED, &compressed);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &format);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED_IMAGE_SIZE, &size);
  glBindTexture(GL_TEXTURE_2D, 0);
  EXPECT_EQ(compressed, GL_TRUE);
  EXPECT_EQ(format, GetParam() == image::DdsWriteFormat::Dxt1 ? 0x83F1 : 0x83F3);
  EXPECT_EQ(size_t(size), t.blocks.levels[0].bytes.size());

  Image img = r.render(test::top_down(N, N), test::small(N, N));
  // The driver's block decode against ours: the interpolated colours may
  // round differently, by a level or two (stated tolerance: 3).
  int worst = 0;
  const std::vector<uint8_t>& cpu = t.rgba.levels[0].bytes;
  for (int y = 0; y < N; ++y)
    for (int x = 0; x < N; ++x) {
      const uint8_t* want = &cpu[size_t(y * N + x) * 4];
      worst = std::max(worst, test::max_diff(test::rgb(img, x, y), glm::ivec3(want[0], want[1], want[2])));
    }
  EXPECT_LE(worst, 3);
  EXPECT_TRUE(r.warnings().empty());
}

INSTANTIATE_TEST_SUITE_P(Formats, DxtUpload, ::testing::Values(image::DdsWriteFormat::Dxt1, image::DdsWriteFormat::Dxt5),
                         [](const auto& info) { return info.param == image::DdsWriteFormat::Dxt1 ? "dxt1" : "dxt5"; });

TEST(TextureUpload, DxtAlphaReachesTheAlphaTest) {
  DdsTexture t(image::DdsWriteFormat::Dxt5);
  test::MapDecoder dec;
  dec.compressed["textures\\t0.dds"] = t.blocks;
  scene::Scene s = texel_scene();
  s.materials[0].alpha_mode = scene::AlphaMode::Test;
  s.materials[0].alpha_test = scene::CompareFunc::GreaterEqual;
  s.materials[0].alpha_threshold = 160.0f / 255.0f;
  auto ctx = Context::headless();
  Renderer r(*ctx, s, dec.fn());
  RasterOptions o = test::small(N, N);
  o.background = glm::vec3(0, 0, 1);
  Image img = r.render(test::top_down(N, N), o);
  // Left half opaque; right half alpha 128 + y: cut in the top half.
  EXPECT_NE(test::rgb(img, 10, 10), glm::ivec3(0, 0, 255));
  EXPECT_EQ(test::rgb(img, 50, 10), glm::ivec3(0, 0, 255));
  EXPECT_NE(test::rgb(img, 50, 60), glm::ivec3(0, 0, 255));
}

TEST(TextureUpload, SingleLevelRgbaGetsGeneratedMips) {
  auto ctx = Context::headless();
  test::MapDecoder dec;
  scene::TextureData checker = test::solid_texture(64, 64, {0, 0, 0, 255});
  for (size_t i = 0; i < 64 * 64; ++i)
    if (((i % 64) + (i / 64)) % 2) checker.levels[0].bytes[i * 4] = 255;
  dec.rgba["textures\\t0.dds"] = checker;
  scene::Scene s = texel_scene();
  s.materials[0].slot(scene::TextureSlot::Base).mipmaps = true;
  s.materials[0].slot(scene::TextureSlot::Base).linear = true;
  s.materials.push_back(s.materials[0]);
  s.materials[1].slot(scene::TextureSlot::Base).mipmaps = false;
  s.materials[1].slot(scene::TextureSlot::Base).linear = false;
  Renderer r(*ctx, s, dec.fn());
  auto info = r.texture_info("textures\\t0.dds");
  ASSERT_TRUE(info);
  EXPECT_FALSE(info->compressed);
  EXPECT_EQ(info->levels, 7);
  EXPECT_EQ(level_param(*ctx, info->gl_id, 6, GL_TEXTURE_WIDTH), 1);
  EXPECT_EQ(r.stats().textures_decoded, 1u);
  // Eight texels to a pixel: the mips average the one-texel checker to
  // grey; without them, nearest sampling picks black or red texels. The
  // left quad has mips, the right one not.
  s.instances[0].transform = glm::translate(glm::mat4(1.0f), {-32, 0, 0});
  test::add_instance(s, 0, 1, glm::translate(glm::mat4(1.0f), {32, 0, 0}));
  Renderer both(*ctx, s, dec.fn());
  scene::Camera cam = test::top_down(16, 8);
  cam.ortho_height = 64;
  Image img = both.render(cam, test::small(16, 8));
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      EXPECT_NEAR(test::rgb(img, x, y).r, 128, 3) << x << "," << y;
      int n = test::rgb(img, x + 8, y).r;
      EXPECT_TRUE(n == 0 || n == 255) << n;
    }
}

TEST(TextureUpload, UndecodableTextureIsReportedOnceAndDrawnAsThePlaceholder) {
  auto ctx = Context::headless();
  test::MapDecoder dec;  // knows no texture
  scene::Scene s = texel_scene();
  s.materials.push_back(s.materials[0]);  // a second material on the same texture
  test::add_instance(s, 0, 1, glm::translate(glm::mat4(1.0f), {0, 0, -5}));
  Renderer r(*ctx, s, dec.fn());
  ASSERT_EQ(r.warnings().size(), 1u);
  EXPECT_NE(r.warnings()[0].find("textures\\t0.dds"), std::string::npos) << r.warnings()[0];
  EXPECT_NE(r.warnings()[0].find("placeholder"), std::string::npos);
  EXPECT_EQ(dec.calls, 1);
  EXPECT_EQ(r.stats().textures_failed, 1u);
  Image img = r.render(test::top_down(N, N), test::small(N, N));
  EXPECT_EQ(test::rgb(img, 0, 0), glm::ivec3(255, 0, 255));  // magenta and black squares
  int magenta = 0, black = 0;
  for (int y = 0; y < N; ++y)
    for (int x = 0; x < N; ++x) {
      glm::ivec3 c = test::rgb(img, x, y);
      magenta += c == glm::ivec3(255, 0, 255);
      black += c == glm::ivec3(0);
    }
  EXPECT_EQ(magenta + black, N * N);
  EXPECT_GT(magenta, N * N / 3);
  EXPECT_GT(black, N * N / 3);
  // A second renderer on the same context does not decode it again.
  Renderer again(*ctx, s, dec.fn());
  EXPECT_EQ(dec.calls, 1);
  EXPECT_EQ(again.stats().textures_reused, 1u);
}

TEST(TextureUpload, BadLevelsAreCutAndReported) {
  auto ctx = Context::headless();
  test::MapDecoder dec;
  scene::TextureData d = test::solid_texture(16, 16, {1, 2, 3, 255});
  d.levels.push_back({8, 8, std::vector<uint8_t>(8 * 8 * 4, 9)});
  d.levels.push_back({3, 4, std::vector<uint8_t>(3 * 4 * 4, 9)});  // should be 4x4
  dec.rgba["textures\\t0.dds"] = d;
  dec.rgba["textures\\t1.dds"] = test::solid_texture(16, 16, {1, 2, 3, 255});
  dec.rgba["textures\\t1.dds"].levels[0].bytes.resize(100);  // truncated first level
  scene::Scene s = texel_scene(2);
  s.materials.push_back(s.materials[0]);
  s.materials[1].slot(scene::TextureSlot::Base).texture = 1;
  test::add_instance(s, 0, 1);
  Renderer r(*ctx, s, dec.fn());
  ASSERT_EQ(r.warnings().size(), 2u);
  EXPECT_NE(r.warnings()[0].find("level 2 is 3x4, expected 4x4"), std::string::npos) << r.warnings()[0];
  EXPECT_NE(r.warnings()[1].find("holds 100 bytes, expected 1024"), std::string::npos) << r.warnings()[1];
  EXPECT_EQ(r.texture_info("textures\\t0.dds")->levels, 2);
  EXPECT_TRUE(r.texture_info("textures\\t1.dds")->failed);
}

}  // namespace lx::raster
