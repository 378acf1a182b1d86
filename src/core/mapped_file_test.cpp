#include "core/mapped_file.h"

#include <gtest/gtest.h>

#include "core/test_support.h"

namespace lx {

TEST(MappedFile, MapsWrittenFileAndReadsEmptyOne) {
  test::TempDir dir;
  std::vector<uint8_t> data = {1, 2, 3, 4, 5};
  write_file(dir / "a.bin", data);
  MappedFile f = MappedFile::open(dir / "a.bin");
  EXPECT_TRUE(f.mapped());
  ASSERT_EQ(f.size(), 5u);
  EXPECT_EQ(f.bytes()[4], 5);
  MappedFile moved = std::move(f);
  EXPECT_EQ(moved.bytes()[0], 1);

  write_file(dir / "empty", {});
  MappedFile e = MappedFile::open(dir / "empty");
  EXPECT_EQ(e.size(), 0u);
}

TEST(MappedFile, MissingFileNamesPath) {
  try {
    MappedFile::open("/nonexistent/x.esm");
    FAIL();
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x.esm: cannot open"), std::string::npos);
  }
}

}  // namespace lx
