#include "vfs/glob.h"

#include <gtest/gtest.h>

namespace lx::vfs {

TEST(Glob, StarsAndQuestionMarks) {
  EXPECT_TRUE(glob_match("*", "meshes\\f\\chair.nif"));
  EXPECT_TRUE(glob_match("*", ""));
  EXPECT_TRUE(glob_match("meshes\\*", "meshes\\f\\chair.nif"));
  EXPECT_TRUE(glob_match("*.nif", "meshes\\f\\chair.nif"));
  EXPECT_FALSE(glob_match("*.nif", "meshes\\f\\chair.nif.bak"));
  EXPECT_TRUE(glob_match("meshes\\?\\*", "meshes\\f\\chair.nif"));
  EXPECT_FALSE(glob_match("meshes\\?\\*", "meshes\\ff\\chair.nif"));
  EXPECT_TRUE(glob_match("*chair*", "meshes\\f\\chair.nif"));
  EXPECT_TRUE(glob_match("*a*b*c", "xaxxbxxc"));
  EXPECT_FALSE(glob_match("*a*b*c", "xaxxbxxcx"));
  EXPECT_FALSE(glob_match("", "x"));
  EXPECT_TRUE(glob_match("", ""));
  EXPECT_FALSE(glob_match("a?", "a"));
}

TEST(Glob, CaseAndSeparatorsFold) {
  EXPECT_TRUE(glob_match("Meshes/F/*.NIF", "meshes\\f\\chair.nif"));
  EXPECT_TRUE(glob_match("meshes\\f\\*", "Meshes/F/Chair.nif"));
  EXPECT_TRUE(glob_match("meshes//f/*", "meshes\\f\\x"));
}

TEST(Glob, PathologicalPatternStaysFast) {
  std::string path(2000, 'a');
  EXPECT_FALSE(glob_match("*a*a*a*a*a*a*a*a*a*a*b", path));
}

}  // namespace lx::vfs
