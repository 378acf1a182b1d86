#include "core/encoding.h"

#include <gtest/gtest.h>

namespace lx {

TEST(Encoding, Win1252ToUtf8AndBack) {
  std::string cp = "caf\xE9 \x80";  // é, €
  std::string u = to_utf8(cp);
  EXPECT_EQ(u, "caf\xC3\xA9 \xE2\x82\xAC");
  EXPECT_EQ(from_utf8(u), cp);
}

TEST(Encoding, Win1251Cyrillic) {
  EXPECT_EQ(to_utf8("\xC0", CodePage::Win1251), "\xD0\x90");  // А
  EXPECT_EQ(to_utf8("\xB9", CodePage::Win1250), "\xC4\x85");  // ą
}

TEST(Encoding, UndefinedByteBecomesReplacement) {
  EXPECT_EQ(to_utf8("\x81", CodePage::Win1252), "\xEF\xBF\xBD");
}

TEST(Encoding, ParsesNames) {
  EXPECT_EQ(parse_code_page("win1250"), CodePage::Win1250);
  EXPECT_EQ(parse_code_page("Windows-1251"), CodePage::Win1251);
  EXPECT_EQ(parse_code_page("cp1252"), CodePage::Win1252);
  EXPECT_FALSE(parse_code_page("utf8"));
}

}  // namespace lx
