// BuildOptions::progress on the sample hall: called from the building thread with a rising count of the
// references gone through, ending at the total, which is every reference of the hall (as the sample's
// manifest counts them with its patch loaded); a callback that throws abandons the build.
#include <gtest/gtest.h>

#include <thread>

#include "core/test_support.h"
#include "sample/sample.h"
#include "tes3/cell_builder.h"
#include "vfs/config.h"
#include "vfs/vfs.h"

namespace lx::tes3 {
namespace {

struct SampleHall : ::testing::Test {
  test::TempDir dir;
  sample::Manifest manifest = sample::write_sample(dir.path());
  vfs::Vfs vfs{vfs::read_openmw_cfg(dir.path() / std::string(sample::kConfigName))};
  World world = World::load(vfs);
};

TEST_F(SampleHall, ProgressRisesToTheTotalWhichIsEveryReferenceOfTheHall) {
  const sample::CellManifest* hall = manifest.cell(sample::kHallName);
  ASSERT_NE(hall, nullptr);
  std::vector<std::pair<size_t, size_t>> calls;
  std::thread::id caller;
  BuildOptions options;
  options.progress = [&](size_t done, size_t total) {
    calls.emplace_back(done, total);
    caller = std::this_thread::get_id();
  };
  ModelLibrary library(vfs);
  BuildReport report;
  std::thread builder([&] {
    build_cell(world, vfs, library, CellSpec::parse(std::string(sample::kHallName)), options, report);
  });
  std::thread::id builder_id = builder.get_id();
  builder.join();
  EXPECT_EQ(caller, builder_id);
  ASSERT_FALSE(calls.empty());
  const size_t total = calls.front().second;
  EXPECT_EQ(total, hall->refs_after_patch);
  EXPECT_EQ(calls.front().first, 0u);
  ASSERT_EQ(calls.size(), total + 1);  // (0, total), then one a reference
  for (size_t i = 0; i < calls.size(); ++i) {
    EXPECT_EQ(calls[i].first, i);
    EXPECT_EQ(calls[i].second, total);
  }
  EXPECT_EQ(calls.back().first, total);
  // Every reference gone through was placed or skipped.
  EXPECT_EQ(report.references + report.skipped, total);
}

TEST_F(SampleHall, AProgressCallbackThatThrowsAbandonsTheBuild) {
  struct Stop {};
  size_t last = 0;
  BuildOptions options;
  options.progress = [&](size_t done, size_t) {
    last = done;
    if (done == 10) throw Stop{};
  };
  ModelLibrary library(vfs);
  BuildReport report;
  EXPECT_THROW(build_cell(world, vfs, library, CellSpec::parse(std::string(sample::kHallName)), options, report),
               Stop);
  EXPECT_EQ(last, 10u);
  // The library is still good for a whole build afterwards.
  BuildReport again;
  scene::Scene s = build_cell(world, vfs, library, CellSpec::parse(std::string(sample::kHallName)), {}, again);
  EXPECT_EQ(again.references + again.skipped, manifest.cell(sample::kHallName)->refs_after_patch);
  EXPECT_FALSE(s.instances.empty());
}

}  // namespace
}  // namespace lx::tes3
