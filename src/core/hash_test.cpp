#include "core/hash.h"

#include <gtest/gtest.h>

namespace lx {
namespace {

TEST(Hash, StreamingEqualsOneShot) {
  std::vector<uint8_t> b(1000);
  for (size_t i = 0; i < b.size(); ++i) b[i] = static_cast<uint8_t>(i * 7);
  Hasher h;
  h.bytes(std::span(b).first(300)).bytes(std::span(b).subspan(300));
  EXPECT_EQ(h.digest(), hash_bytes(b));
  // XXH3-64 is specified: the empty input's value is the same everywhere.
  EXPECT_EQ(hash_hex(hash_bytes({})), "2d06800538d394c2");
}

TEST(Hash, TextIsLengthPrefixed) {
  Hasher a, b;
  a.text("ab").text("c");
  b.text("a").text("bc");
  EXPECT_NE(a.digest(), b.digest());
  EXPECT_EQ(a.hex().size(), 16u);
}

}  // namespace
}  // namespace lx
