#include "core/safe_path.h"

#include <gtest/gtest.h>

#include <vector>

#include "core/error.h"

namespace lx {

TEST(SafeJoin, JoinsRelativeNamesWithEitherSeparator) {
  EXPECT_EQ(safe_join("/out", "meshes\\f\\chair.nif"), std::filesystem::path("/out/meshes/f/chair.nif"));
  EXPECT_EQ(safe_join("/out", "a/./b"), std::filesystem::path("/out/a/b"));
}

TEST(SafeJoin, RefusesEscapes) {
  for (std::string bad : std::vector<std::string>{"..\\x", "a/../../x", "/etc/passwd", "\\x", "C:\\x", "c:x", "", ".", std::string("a\0b", 3)}) {
    try {
      safe_join("/out", bad);
      FAIL() << "accepted " << bad;
    } catch (const RefusedError& e) {
      EXPECT_NE(std::string(e.what()).find("refused entry name"), std::string::npos);
    }
  }
}

}  // namespace lx
