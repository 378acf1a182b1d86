#include "core/shared_write.h"

#include <chrono>

#include <gtest/gtest.h>

#include "core/mapped_file.h"
#include "core/test_support.h"

namespace lx {
namespace {

// Writers of the same bytes leave the file alone; other bytes replace it;
// no temporary file stays behind.
TEST(SharedWrite, SkipsTheSameBytesAndReplacesOthers) {
  test::TempDir dir;
  std::vector<uint8_t> a = {1, 2, 3}, b = {4, 5};
  write_file_shared(dir / "s.json", a);
  auto earlier = std::filesystem::last_write_time(dir / "s.json") - std::chrono::hours(1);
  std::filesystem::last_write_time(dir / "s.json", earlier);
  write_file_shared(dir / "s.json", a);
  EXPECT_EQ(std::filesystem::last_write_time(dir / "s.json"), earlier);  // not rewritten
  write_file_shared(dir / "s.json", b);
  EXPECT_EQ(read_file(dir / "s.json"), b);
  size_t files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path())) ++files;
  EXPECT_EQ(files, 1u);
  EXPECT_THROW(write_file_shared(dir / "no" / "such" / "x", a), IoError);
}

}  // namespace
}  // namespace lx
