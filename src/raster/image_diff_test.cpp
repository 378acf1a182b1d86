#include "raster/image_diff.h"

#include <gtest/gtest.h>

#include "core/test_support.h"
#include "raster/golden_test_util.h"

namespace lx::raster {

namespace {
Image gradient(uint32_t w, uint32_t h) {
  Image img(w, h);
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      uint8_t* p = img.at(x, y);
      p[0] = uint8_t(x * 2), p[1] = uint8_t(y * 2), p[2] = 90, p[3] = 255;
    }
  return img;
}
}  // namespace

TEST(ImageDiff, IdenticalImagesMatch) {
  Image a = gradient(100, 100);
  DiffResult r = diff_images(a, a);
  EXPECT_TRUE(r.passed);
  EXPECT_EQ(r.differing, 0u);
  EXPECT_EQ(r.max_delta, 0);
  EXPECT_EQ(r.diff.width, 100u);
  // Matching pixels show the expected image at a third.
  EXPECT_EQ(r.diff.at(50, 10)[0], a.at(50, 10)[0] / 3);
}

TEST(ImageDiff, ToleranceAndShareGateTheResult) {
  Image a = gradient(100, 100), b = a;
  b.at(3, 4)[1] += 3;  // within the default tolerance of 3
  DiffResult r = diff_images(b, a);
  EXPECT_EQ(r.differing, 0u);
  EXPECT_EQ(r.max_delta, 3);
  b.at(7, 8)[2] += 10;  // one pixel in 10,000: 0.01% <= 0.1%
  r = diff_images(b, a);
  EXPECT_EQ(r.differing, 1u);
  EXPECT_TRUE(r.passed) << r.summary();
  EXPECT_EQ(r.diff.at(7, 8)[0], 138);  // red, 128 + the error
  EXPECT_EQ(r.diff.at(7, 8)[1], 0);
  for (uint32_t x = 0; x < 20; ++x) b.at(x, 50)[0] ^= 0x40;  // 21 pixels: 0.21%
  r = diff_images(b, a);
  EXPECT_EQ(r.differing, 21u);
  EXPECT_FALSE(r.passed) << r.summary();
  EXPECT_NE(r.summary().find("MISMATCH"), std::string::npos);
  DiffOptions loose;
  loose.max_differing_share = 0.01;
  EXPECT_TRUE(diff_images(b, a, loose).passed);
  DiffOptions strict;
  strict.tolerance = 0;
  EXPECT_EQ(diff_images(b, a, strict).differing, 22u);  // the +3 pixel counts too
}

TEST(ImageDiff, AlphaIsIgnoredUnlessAskedFor) {
  Image a = gradient(10, 10), b = a;
  b.at(1, 1)[3] = 0;
  EXPECT_EQ(diff_images(b, a).differing, 0u);
  DiffOptions o;
  o.compare_alpha = true;
  EXPECT_EQ(diff_images(b, a, o).differing, 1u);
}

TEST(ImageDiff, SizeMismatchFails) {
  DiffResult r = diff_images(gradient(10, 10), gradient(10, 11));
  EXPECT_FALSE(r.same_size);
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(r.diff.pixels.empty());
  Image broken = gradient(10, 10);
  broken.pixels.pop_back();  // bytes that do not match the size
  EXPECT_FALSE(diff_images(broken, gradient(10, 10)).passed);
}

TEST(ImageDiff, GoldenRoundTripWritesActualAndDiffOnMismatch) {
  lx::test::TempDir dir;
  ::setenv("LX_TEST_ARTIFACTS", dir.path().c_str(), 1);
  Image a = gradient(64, 32);
  test::save_png(a, dir / "hall.png");
  EXPECT_TRUE(test::matches_golden(a, dir / "hall.png"));
  Image b = a;
  for (uint32_t x = 0; x < 64; ++x) b.at(x, 5)[0] = 255;
  auto res = test::matches_golden(b, dir / "hall.png");
  EXPECT_FALSE(res);
  EXPECT_TRUE(std::filesystem::exists(dir / "hall.actual.png"));
  ASSERT_TRUE(std::filesystem::exists(dir / "hall.diff.png"));
  Image diff = test::load_png(dir / "hall.diff.png");
  EXPECT_GT(diff.at(10, 5)[0], 128);
  EXPECT_FALSE(test::matches_golden(a, dir / "missing.png"));
  ::unsetenv("LX_TEST_ARTIFACTS");
}

}  // namespace lx::raster
