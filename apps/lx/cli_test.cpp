#include <gtest/gtest.h>

#include "core/mapped_file.h"
#include "core/test_support.h"
#include "lx/cli_test_support.h"
#include "lx/info.h"

namespace lx {

TEST(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(test::run_lx({}).code, 2);
  EXPECT_EQ(test::run_lx({"no-such-command"}).code, 2);
  EXPECT_EQ(test::run_lx({"info"}).code, 2);
}

TEST(Cli, HelpExitsZero) { EXPECT_EQ(test::run_lx({"--help"}).code, 0); }

TEST(Cli, InfoOnUnknownBytesIsBadInput) {
  test::TempDir dir;
  std::vector<uint8_t> junk = {'h', 'e', 'l', 'l', 'o'};
  write_file(dir / "junk.esm", junk);
  auto r = test::run_lx({"info", (dir / "junk.esm").string()});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("junk.esm"), std::string::npos);
  EXPECT_NE(r.err.find("unknown format"), std::string::npos);
}

TEST(Cli, DetectsFormatsFromBytes) {
  auto b = [](std::string_view s) { return Bytes(reinterpret_cast<const uint8_t*>(s.data()), s.size()); };
  EXPECT_EQ(cli::detect_format(b("TES3\x10\x00")), "esm");
  EXPECT_EQ(cli::detect_format(b(std::string_view("\x00\x01\x00\x00\x00", 5))), "bsa");
  EXPECT_EQ(cli::detect_format(b("NetImmerse File Format, Version 4.0.0.2\n")), "nif");
  EXPECT_EQ(cli::detect_format(b("DDS |")), "dds");
  EXPECT_EQ(cli::detect_format(b("nothing")), "");
}

}  // namespace lx
