// ModelLibrary is shared by the threads that build scenes: many asking for
// the same and for different models at once get one parse of each, and
// the same object (run under ThreadSanitizer by `make test-tsan`).
#include <gtest/gtest.h>

#include <thread>

#include "core/mapped_file.h"
#include "core/test_support.h"
#include "formats/nif/builder.h"
#include "tes3/models.h"
#include "vfs/vfs.h"

namespace lx::tes3 {
namespace {

TEST(ModelLibraryConcurrency, ManyThreadsOneParseEach) {
  test::TempDir dir;
  std::filesystem::create_directories(dir.path() / "meshes");
  constexpr int kModels = 16, kThreads = 8;
  for (int m = 0; m < kModels; ++m) {
    nif::Builder b;
    b.add_shape(b.root(), "Body", nif::make_cylinder(4.0f + m, 10.0f, 8 + m));
    write_file(dir.path() / ("meshes/m" + std::to_string(m) + ".nif"), b.write());
  }
  vfs::Config cfg;
  cfg.data_dirs = {dir.path()};
  vfs::Vfs v(cfg);
  ModelLibrary lib(v);
  std::vector<std::vector<const ParsedModel*>> seen(kThreads, std::vector<const ParsedModel*>(kModels));
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      for (int k = 0; k < kModels * 4; ++k) {
        int m = (k * 7 + t * 3) % kModels;
        auto model = lib.get("meshes\\m" + std::to_string(m) + ".nif");
        if (model->ok()) seen[t][m] = model.get();
      }
    });
  for (auto& th : threads) th.join();
  EXPECT_EQ(lib.parsed(), size_t(kModels));
  for (int m = 0; m < kModels; ++m) {
    ASSERT_NE(seen[0][m], nullptr) << m;
    for (int t = 1; t < kThreads; ++t) EXPECT_EQ(seen[t][m], seen[0][m]) << "thread " << t << ", model " << m;
  }
}

}  // namespace
}  // namespace lx::tes3
