#include "map/tiles.h"

#include <gtest/gtest.h>

#include "core/mapped_file.h"
#include "core/test_support.h"
#include "formats/image/raster_reader.h"
#include "formats/image/raster_writer.h"

namespace lx::map {
namespace {

image::Image solid(uint8_t r, uint8_t g, uint8_t b, uint8_t a) {
  image::Image im(kTileSize, kTileSize);
  for (size_t i = 0; i < im.pixels.size(); i += 4) {
    im.pixels[i] = r, im.pixels[i + 1] = g, im.pixels[i + 2] = b, im.pixels[i + 3] = a;
  }
  return im;
}

TEST(Tiles, CutTakesTheRightSquare) {
  image::Image block(512, 512);
  block.at(256 + 3, 256 + 5)[0] = 77;
  image::Image t = cut_tile(block, 1, 1);
  EXPECT_EQ(t.at(3, 5)[0], 77);
  EXPECT_EQ(cut_tile(block, 0, 1).at(3, 5)[0], 0);
  EXPECT_THROW(cut_tile(block, 2, 0), Error);
}

TEST(Tiles, DownsampleQuartersAndWeighsByAlpha) {
  image::Image red = solid(200, 0, 0, 255), blue = solid(0, 0, 100, 255);
  const image::Image* kids[4] = {&red, nullptr, nullptr, &blue};
  image::Image d = downsample(kids);
  EXPECT_EQ(d.at(10, 10)[0], 200);              // top-left quarter from the first child
  EXPECT_EQ(d.at(200, 10)[3], 0);               // a missing child is transparent
  EXPECT_EQ(d.at(200, 200)[2], 100);            // bottom-right from the fourth
  // A pixel that averages an opaque and a transparent one keeps the opaque
  // colour at half alpha (no dark fringe).
  image::Image edge = solid(0, 0, 0, 0);
  for (uint32_t y = 0; y < kTileSize; ++y) edge.at(0, y)[0] = 240, edge.at(0, y)[3] = 255;
  const image::Image* one[4] = {&edge, nullptr, nullptr, nullptr};
  image::Image e = downsample(one);
  EXPECT_EQ(e.at(0, 0)[0], 240);
  EXPECT_EQ(e.at(0, 0)[3], 128);
}

TEST(Tiles, PyramidSkipsWhatIsUnchanged) {
  test::TempDir dir;
  std::vector<Grid> cells{{0, 0}, {1, 0}, {2, 0}};
  TileScheme s = TileScheme::make(cells, 256);
  ASSERT_EQ(s.max_zoom, 2);
  TileKeys full;
  for (int x = 0; x < 3; ++x) {
    auto p = tile_path(dir.path(), 2, x, 0);
    std::filesystem::create_directories(p.parent_path());
    write_file(p, image::encode_png(solid(uint8_t(60 * x), 50, 50, 255)));
    full[{x, 0}] = "k" + std::to_string(x);
  }
  std::map<std::string, std::string> state;
  PyramidStats a = build_pyramid(dir.path(), s, full, state);
  EXPECT_EQ(a.written, 3u);  // zoom 1: 2 tiles, zoom 0: 1
  EXPECT_EQ(a.skipped, 0u);
  auto z1 = image::decode_png(read_file(tile_path(dir.path(), 1, 1, 0)), "z1");
  EXPECT_EQ(z1.at(10, 10)[0], 120);  // the third full-zoom tile, halved into the top-left quarter
  EXPECT_EQ(z1.at(200, 10)[3], 0);   // nothing east of it
  PyramidStats b = build_pyramid(dir.path(), s, full, state);
  EXPECT_EQ(b.written, 0u);
  EXPECT_EQ(b.skipped, 3u);
  full[{2, 0}] = "changed";  // one child: its parent and the root change, the other zoom-1 tile does not
  PyramidStats c = build_pyramid(dir.path(), s, full, state);
  EXPECT_EQ(c.written, 2u);
  EXPECT_EQ(c.skipped, 1u);
}

}  // namespace
}  // namespace lx::map
