#include <gtest/gtest.h>

#include "core/mapped_file.h"
#include "core/test_support.h"
#include "lx/cli_test_support.h"
#include "lx/info.h"

#include <sstream>

namespace lx {

TEST(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(test::run_lx({}).code, 2);
  EXPECT_EQ(test::run_lx({"no-such-command"}).code, 2);
  EXPECT_EQ(test::run_lx({"info"}).code, 2);
}

TEST(Cli, HelpExitsZero) { EXPECT_EQ(test::run_lx({"--help"}).code, 0); }

TEST(Cli, VersionNamesTheProjectVersion) {
  test::CliResult r = test::run_lx({"--version"});
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out.rfind("lx (lxengine) " LX_VERSION_FOR_TEST, 0), 0u) << r.out;
}

// Every subcommand's --help ends with an example of it.
TEST(Cli, EveryCommandsHelpHasAnExample) {
  std::ostringstream o, e;
  cli::Context ctx{o, e};
  CLI::App app{"lx", "lx"};
  cli::add_commands(app, ctx);
  std::vector<std::string> leaves = cli::leaf_commands(app);
  EXPECT_GE(leaves.size(), 20u);
  for (const std::string& name : leaves) {
    std::vector<std::string> args;
    std::istringstream words(name);
    for (std::string w; words >> w;) args.push_back(w);
    args.push_back("--help");
    test::CliResult r = test::run_lx(args);
    EXPECT_EQ(r.code, 0) << name;
    EXPECT_NE(r.out.find("Example"), std::string::npos) << "lx " << name << " --help has no example";
    EXPECT_NE(r.out.find("lx " + args[0]), std::string::npos) << name;
  }
}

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
