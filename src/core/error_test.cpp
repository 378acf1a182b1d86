#include "core/error.h"

#include <gtest/gtest.h>

#include "core/byte_reader.h"

namespace lx {

TEST(Error, FormatsFileContextOffsetAndMessage) {
  try {
    with_file("Balmora Expanded.esp", [] {
      with_context("CELL 'Balmora, Guild of Mages'", 0x1A2B0, [] {
        with_context("subrecord FRMR", std::nullopt, [] {
          uint8_t two[2] = {1, 2};
          ByteReader r(Bytes(two, 2), 0x1A2C0);
          r.u32();
        });
      });
    });
    FAIL() << "no throw";
  } catch (const FormatError& e) {
    EXPECT_STREQ(e.what(),
                 "Balmora Expanded.esp: CELL 'Balmora, Guild of Mages' at 0x1A2B0: subrecord FRMR: "
                 "at 0x1A2C0: needs 4 bytes, 2 remain");
    EXPECT_EQ(e.file(), "Balmora Expanded.esp");
    EXPECT_EQ(e.offset(), 0x1A2C0u);
    ASSERT_EQ(e.context().size(), 2u);
    EXPECT_EQ(e.message(), "needs 4 bytes, 2 remain");
  }
}

TEST(Error, InnermostFileNameWins) {
  Error e("bad");
  e.set_file("inner.nif");
  e.set_file("outer.bsa");
  EXPECT_EQ(e.file(), "inner.nif");
  EXPECT_STREQ(e.what(), "inner.nif: bad");
}

TEST(Error, OffsetNotRepeatedWhenFrameHasIt) {
  Error e("bad magic", 0x10);
  e.add_context("header", 0x10);
  EXPECT_STREQ(e.what(), "header at 0x10: bad magic");
}

}  // namespace lx
