#include "core/byte_reader.h"

#include <gtest/gtest.h>

#include <vector>

#include "core/byte_writer.h"

namespace lx {

TEST(ByteReader, ReadsLittleEndianAndTracksFileOffsets) {
  std::vector<uint8_t> buf;
  ByteWriter w(buf);
  w.u32(0xA1B2C3D4);
  w.u16(0x1234);
  w.f32(1.5f);
  w.fixed("abc", 6);
  ByteReader r(buf, 100);
  EXPECT_EQ(r.u32(), 0xA1B2C3D4u);
  EXPECT_EQ(r.file_offset(), 104u);
  EXPECT_EQ(r.u16(), 0x1234);
  EXPECT_EQ(r.f32(), 1.5f);
  ByteReader s = r.sub(6);
  EXPECT_EQ(s.base_offset(), 110u);
  EXPECT_EQ(s.zstring(6), "abc");
  EXPECT_TRUE(r.at_end());
}

TEST(ByteReader, ShortReadNamesOffsetAndCounts) {
  uint8_t b[3] = {};
  ByteReader r(Bytes(b, 3), 0x40);
  r.u8();
  try {
    r.u32();
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_EQ(e.offset(), 0x41u);
    EXPECT_EQ(e.message(), "needs 4 bytes, 2 remain");
  }
  EXPECT_EQ(r.position(), 1u) << "a failed read must not move the cursor";
}

TEST(ByteReader, CountCheckedBeforeAllocationWithoutOverflow) {
  uint8_t b[8] = {};
  ByteReader r(Bytes(b, 8));
  EXPECT_EQ(r.require_count(2, 4), 2u);
  EXPECT_THROW(r.require_count(3, 4), FormatError);
  EXPECT_THROW(r.require_count(UINT64_MAX / 2, 16), FormatError);
  std::vector<uint32_t> v;
  EXPECT_THROW(r.array<uint32_t>(1u << 30, v), FormatError);
  EXPECT_TRUE(v.empty());
}

TEST(ByteReader, SeekPastEndThrows) {
  uint8_t b[4] = {};
  ByteReader r(Bytes(b, 4));
  r.seek(4);
  EXPECT_TRUE(r.at_end());
  EXPECT_THROW(r.seek(5), FormatError);
}

}  // namespace lx
