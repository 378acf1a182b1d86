// Inputs found by fuzzing (fuzz/raster_fuzz.cpp, fuzz/dds_fuzz.cpp;
// docs/RELIABILITY.md), rebuilt here from bytes and required to fail with a
// clean lx::Error before anything large is allocated.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>

#include "core/byte_writer.h"
#include "core/error.h"
#include "formats/image/raster_reader.h"

namespace lx::image {
namespace {

using ::testing::HasSubstr;

// An 8-bit RLE BMP of w x h whose RLE data is `codes` (the palette: 256 grey
// entries).
std::vector<uint8_t> rle8_bmp(int32_t w, int32_t h, std::vector<uint8_t> codes) {
  std::vector<uint8_t> out;
  ByteWriter o(out);
  const uint32_t data = 14 + 40 + 256 * 4;
  o.u8('B');
  o.u8('M');
  o.u32(static_cast<uint32_t>(data + codes.size()));
  o.u32(0);
  o.u32(data);
  o.u32(40);
  o.i32(w);
  o.i32(h);
  o.u16(1);
  o.u16(8);
  o.u32(1);  // BI_RLE8
  o.u32(static_cast<uint32_t>(codes.size()));
  o.u32(0);
  o.u32(0);
  o.u32(256);
  o.u32(0);
  for (uint32_t i = 0; i < 256; ++i) o.u32(i * 0x010101u);
  o.bytes(codes);
  return out;
}

// Found as an out-of-memory: 1080 bytes (header, palette and one
// end-of-bitmap code) claiming 16384x16384 took over 2 GiB to expand.
TEST(ImageFuzzRegressions, RleBitmapThatSkipsEverythingIsRefused) {
  std::vector<uint8_t> bmp = rle8_bmp(16384, 16384, {0x00, 0x01});
  ASSERT_EQ(bmp.size(), 1080u);
  try {
    decode_bmp(bmp, "bomb.bmp");
    FAIL() << "decoded";
  } catch (const RefusedError& e) {
    EXPECT_THAT(e.what(), HasSubstr("16384x16384 has only 2 bytes of RLE data"));
  }
}

TEST(ImageFuzzRegressions, SmallSparseRleBitmapStillDecodes) {
  // Below the free bound, skipping with end-of-bitmap is fine: index 0 (black).
  Image img = decode_bmp(rle8_bmp(64, 64, {0x02, 0x07, 0x00, 0x01}), "sparse.bmp");
  ASSERT_EQ(img.width, 64u);
  ASSERT_EQ(img.height, 64u);
  const uint8_t* bottom_left = img.at(0, 63);
  EXPECT_EQ(bottom_left[0], 7);
  EXPECT_EQ(img.at(2, 63)[0], 0);
}

}  // namespace
}  // namespace lx::image
