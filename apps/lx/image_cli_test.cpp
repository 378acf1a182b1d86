#include <gtest/gtest.h>

#include <cstring>

#include "core/mapped_file.h"
#include "core/test_support.h"
#include "formats/image/dds_reader.h"
#include "formats/image/image_file.h"
#include "formats/image/raster_reader.h"
#include "formats/image/raster_writer.h"
#include "formats/image/squish_threads.h"
#include "lx/cli_test_support.h"

namespace lx {
namespace {

namespace fs = std::filesystem;
using image::Image;

const bool kSquishSingleThread = image::set_squish_threads(1);  // see squish_threads.h

Image gradient(uint32_t w, uint32_t h, bool alpha) {
  Image img(w, h);
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      uint8_t* p = img.at(x, y);
      p[0] = static_cast<uint8_t>(x * 255 / (w - 1));
      p[1] = static_cast<uint8_t>(y * 255 / (h - 1));
      p[2] = 128;
      p[3] = alpha ? static_cast<uint8_t>(255 - p[0]) : 255;
    }
  return img;
}

image::LoadedImage load(const fs::path& p) {
  std::vector<uint8_t> b = read_file(p);
  return image::load_image(b, p.string());
}

TEST(ImageCli, PngToDdsWithMipsThenInfo) {
  test::TempDir dir;
  write_file(dir / "in.png", image::encode_png(gradient(64, 32, true)));
  auto r = test::run_lx({"image", "convert", (dir / "in.png").string(), (dir / "out.dds").string(), "--format",
                         "dxt5", "--quality", "fast", "--mips", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = r.json();
  EXPECT_EQ(j["format"], "dds");
  EXPECT_EQ(j["pixel_format"], "DXT5");
  EXPECT_EQ(j["mips"], 7);
  EXPECT_EQ(j["input_format"], "png");
  EXPECT_EQ(j["input_pixel_format"], "RGBA8");

  auto info = test::run_lx({"info", (dir / "out.dds").string(), "--json"});
  ASSERT_EQ(info.code, 0) << info.err;
  auto ij = info.json();
  EXPECT_EQ(ij["format"], "dds");
  EXPECT_EQ(ij["width"], 64);
  EXPECT_EQ(ij["height"], 32);
  EXPECT_EQ(ij["mips"], 7);
  EXPECT_EQ(ij["pixel_format"], "DXT5");
  EXPECT_EQ(ij["gl_format"], "0x83F3");
  EXPECT_EQ(ij["block_size"], 16);
  EXPECT_EQ(ij["cubemap"], false);
  EXPECT_EQ(ij["writer_tag"], "LXENGINE");
  EXPECT_FALSE(ij.contains("warnings"));
}

TEST(ImageCli, DefaultDdsFormatFollowsAlpha) {
  test::TempDir dir;
  write_file(dir / "opaque.png", image::encode_png(gradient(16, 16, false)));
  write_file(dir / "alpha.png", image::encode_png(gradient(16, 16, true)));
  ASSERT_EQ(test::run_lx({"image", "convert", (dir / "opaque.png").string(), (dir / "o.dds").string()}).code, 0);
  ASSERT_EQ(test::run_lx({"image", "convert", (dir / "alpha.png").string(), (dir / "a.dds").string()}).code, 0);
  EXPECT_EQ(load(dir / "o.dds").pixel_format, "DXT1");
  EXPECT_EQ(load(dir / "a.dds").pixel_format, "DXT5");
  EXPECT_EQ(load(dir / "a.dds").chain.size(), 1u);
  // rgba is lossless.
  ASSERT_EQ(test::run_lx({"image", "convert", (dir / "alpha.png").string(), (dir / "r.dds").string(), "--format",
                          "rgba"})
                .code,
            0);
  EXPECT_EQ(load(dir / "r.dds").chain.top(), gradient(16, 16, true));
}

TEST(ImageCli, RasterRoundTripsAreLossless) {
  test::TempDir dir;
  Image src = gradient(33, 17, true);
  write_file(dir / "a.png", image::encode_png(src));
  ASSERT_EQ(test::run_lx({"image", "convert", (dir / "a.png").string(), (dir / "b.tga").string()}).code, 0);
  ASSERT_EQ(test::run_lx({"image", "convert", (dir / "b.tga").string(), (dir / "c.bmp").string()}).code, 0);
  auto r = test::run_lx({"image", "convert", (dir / "c.bmp").string(), (dir / "d.png").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("33x17"), std::string::npos) << r.out;
  EXPECT_EQ(load(dir / "d.png").chain.top(), src);
  EXPECT_EQ(load(dir / "b.tga").format, image::ImageFileFormat::Tga);
  EXPECT_EQ(load(dir / "c.bmp").format, image::ImageFileFormat::Bmp);
}

TEST(ImageCli, RealDdsToPngMatchesTheDecoder) {
  LX_REQUIRE_REALDATA(root);
  test::TempDir dir;
  fs::path in = root / "dds/tool_made/pyffi_nvtt_dxt1_60x20.dds";
  std::vector<uint8_t> bytes = read_file(in);
  image::MipChain chain = image::read_dds(bytes);
  for (uint32_t mip : {0u, 2u}) {
    fs::path out = dir / ("level" + std::to_string(mip) + ".png");
    auto r = test::run_lx({"image", "convert", in.string(), out.string(), "--mip", std::to_string(mip)});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(load(out).chain.top(), chain.levels[mip]);
  }
  auto r = test::run_lx({"image", "convert", in.string(), (dir / "x.png").string(), "--mip", "6"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("--mip 6: the file has 6 levels"), std::string::npos) << r.err;
}

TEST(ImageCli, InfoOnRealTextures) {
  LX_REQUIRE_REALDATA(root);
  auto j = test::run_lx({"info", (root / "dds/tool_made/omwtemplate_land_default_gimp_dxt1_1024.dds").string(), "--json"})
               .json();
  EXPECT_EQ(j["pixel_format"], "DXT1");
  EXPECT_EQ(j["mips"], 11);
  EXPECT_EQ(j["gl_format"], "0x83F1");
  EXPECT_EQ(j["writer_tag"], "GIMP-DDS");

  auto p = test::run_lx({"info", (root / "dds/pillow/palette.dds").string(), "--json"}).json();
  EXPECT_EQ(p["pixel_format"], "P8");
  EXPECT_EQ(p["mips"], 1);
  EXPECT_EQ(p["declared_mips"], 8);
  EXPECT_TRUE(p.contains("warnings"));

  auto x = test::run_lx({"info", (root / "dds/pillow/argb-32bpp_MipMaps-1.dds").string(), "--json"});
  ASSERT_EQ(x.code, 0) << x.err;
  EXPECT_EQ(x.json()["pixel_format"], "DX10");
  EXPECT_EQ(x.json()["dxgi_format"], 28);
  EXPECT_EQ(x.json()["supported"], false);

  auto t = test::run_lx({"info", (root / "tga/pillow_common/200x32_la_bl_rle.tga").string(), "--json"}).json();
  EXPECT_EQ(t["format"], "tga");
  EXPECT_EQ(t["width"], 200);
  EXPECT_EQ(t["pixel_format"], "LA8");
  EXPECT_EQ(t["has_alpha"], true);

  auto b = test::run_lx({"info", (root / "bmp/bmpsuite_g/rgb24.bmp").string()});
  ASSERT_EQ(b.code, 0) << b.err;
  EXPECT_NE(b.out.find("RGB8"), std::string::npos) << b.out;

  fs::path bad = root / "bmp/bmpsuite_b/shortfile.bmp";
  auto e = test::run_lx({"info", bad.string()});
  EXPECT_EQ(e.code, 1);
  EXPECT_NE(e.err.find(bad.string()), std::string::npos) << e.err;
}

TEST(ImageCli, BadRequestsAndBadInput) {
  test::TempDir dir;
  write_file(dir / "in.png", image::encode_png(gradient(8, 8, false)));
  std::string in = (dir / "in.png").string();
  auto r = test::run_lx({"image", "convert", in, (dir / "out.jpg").string()});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("unknown output extension"), std::string::npos) << r.err;
  r = test::run_lx({"image", "convert", in, (dir / "out.png").string(), "--format", "dxt1"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find(".dds output only"), std::string::npos) << r.err;
  EXPECT_EQ(test::run_lx({"image", "convert", in, (dir / "out.dds").string(), "--format", "dxt3"}).code, 2);
  EXPECT_EQ(test::run_lx({"image", "convert", in}).code, 2);
  EXPECT_FALSE(fs::exists(dir / "out.png"));

  std::vector<uint8_t> junk = {'n', 'o', 'p', 'e'};
  write_file(dir / "junk.dds", junk);
  r = test::run_lx({"image", "convert", (dir / "junk.dds").string(), (dir / "x.png").string()});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("junk.dds"), std::string::npos) << r.err;

  // A cube map is not one image.
  std::vector<uint8_t> cube(128 + 6 * 8, 0);
  auto put = [&](size_t at, uint32_t v) { std::memcpy(&cube[at], &v, 4); };
  put(0, 0x20534444);
  put(4, 124);
  put(8, 0x1007);
  put(12, 4);
  put(16, 4);
  put(76, 32);
  put(80, 0x4);
  put(84, 0x31545844);  // DXT1
  put(108, 0x1008);
  put(112, 0xFE00);
  write_file(dir / "cube.dds", cube);
  r = test::run_lx({"image", "convert", (dir / "cube.dds").string(), (dir / "x.png").string()});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("cube map"), std::string::npos) << r.err;
  auto info = test::run_lx({"info", (dir / "cube.dds").string(), "--json"});
  ASSERT_EQ(info.code, 0) << info.err;
  EXPECT_EQ(info.json()["cubemap"], true);
  EXPECT_EQ(info.json()["faces"], 6);
}

}  // namespace
}  // namespace lx
