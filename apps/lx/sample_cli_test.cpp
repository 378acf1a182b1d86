#include <gtest/gtest.h>

#include <fstream>

#include "core/mapped_file.h"
#include "core/test_support.h"
#include "lx/cli_test_support.h"
#include "sample/sample.h"

namespace lx {
namespace {

namespace fs = std::filesystem;

TEST(SampleCli, WritesTheFolderAndPrintsTheManifest) {
  test::TempDir dir;
  fs::path out = dir / "data";
  auto r = test::run_lx({"sample", out.string(), "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  nlohmann::json j = r.json();
  ASSERT_EQ(j["files"].size(), 4u);
  for (const auto& f : j["files"]) {
    fs::path p = out / f["name"].get<std::string>();
    ASSERT_TRUE(fs::is_regular_file(p)) << p;
    EXPECT_EQ(fs::file_size(p), f["size"].get<uint64_t>());
  }
  bool hall = false;
  for (const auto& c : j["cells"])
    if (c["name"] == sample::kHallName) {
      hall = true;
      EXPECT_EQ(c["lights"], sample::kHallLights);
      EXPECT_EQ(c["refs"], sample::kHallRefs);
      EXPECT_EQ(c["lights_after_patch"], sample::kHallLights);
    }
  EXPECT_TRUE(hall);
  EXPECT_EQ(j["esm_records"]["CELL"], 2 + sample::kExteriorCells);
  EXPECT_EQ(j["esm_records"]["LAND"], sample::kExteriorCells);
  EXPECT_FALSE(j["models"].empty());
  EXPECT_FALSE(j["patch"]["deleted_refs"].empty());
  EXPECT_EQ(j["patch"]["deleted_refs"][0]["master"], 1);

  std::vector<uint8_t> cfg = read_file(out / std::string(sample::kConfigName));
  EXPECT_EQ(std::string(cfg.begin(), cfg.end()), sample::openmw_cfg(out));
}

TEST(SampleCli, TextOutputNamesEveryFileAndTheHall) {
  test::TempDir dir;
  auto r = test::run_lx({"sample", dir.path().string()});
  ASSERT_EQ(r.code, 0) << r.err;
  for (std::string_view name : {sample::kEsmName, sample::kPatchName, sample::kBsaName, sample::kConfigName})
    EXPECT_NE(r.out.find("wrote " + std::string(name)), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("'Lx Sample Hall'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(std::to_string(sample::kHallLights) + " lights"), std::string::npos) << r.out;
}

TEST(SampleCli, RefusesForeignFilesUnlessForced) {
  test::TempDir dir;
  std::ofstream(dir / "openmw.cfg") << "data=\"/somewhere/else\"\n";
  auto r = test::run_lx({"sample", dir.path().string()});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / std::string(sample::kEsmName)));

  r = test::run_lx({"sample", dir.path().string(), "--force"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / std::string(sample::kEsmName)));
  // Its own files again: no --force needed.
  r = test::run_lx({"sample", dir.path().string()});
  EXPECT_EQ(r.code, 0) << r.err;
}

TEST(SampleCli, NeedsAnOutputFolder) {
  auto r = test::run_lx({"sample"});
  EXPECT_EQ(r.code, 2);
}

}  // namespace
}  // namespace lx
