// Renderers decode textures from worker threads (the tracer's cache, one
// task per texture): handles over one VFS, DDS inside a BSA and loose
// files, decoded from eight threads at once give what one thread gets (run
// under ThreadSanitizer by `make test-tsan`).
#include <gtest/gtest.h>

#include <thread>

#include "core/mapped_file.h"
#include "core/test_support.h"
#include "formats/bsa/writer.h"
#include "formats/image/dds_writer.h"
#include "tes3/textures.h"
#include "vfs/vfs.h"

namespace lx::tes3 {
namespace {

image::Image pattern(uint32_t size, uint8_t seed) {
  image::Image img(size, size);
  for (uint32_t y = 0; y < size; ++y)
    for (uint32_t x = 0; x < size; ++x) {
      uint8_t* p = img.at(x, y);
      p[0] = uint8_t(x * 4 + seed), p[1] = uint8_t(y * 4), p[2] = uint8_t((x ^ y) + seed), p[3] = 255;
    }
  return img;
}

TEST(TextureConcurrency, EightThreadsDecodeWhatOneDoes) {
  test::TempDir dir;
  constexpr int kTextures = 8, kThreads = 8;
  std::vector<std::vector<uint8_t>> files;
  std::vector<bsa::PackEntry> entries;
  for (int t = 0; t < kTextures; ++t) {
    image::DdsWriteOptions o;
    o.format = t % 2 ? image::DdsWriteFormat::Dxt1 : image::DdsWriteFormat::Dxt5;
    files.push_back(image::write_dds(pattern(32, uint8_t(t * 17)), o, true));
  }
  for (int t = 0; t < kTextures / 2; ++t)
    entries.push_back({"textures\\a" + std::to_string(t) + ".dds", files[t]});
  write_file(dir.path() / "tex.bsa", bsa::pack(entries));
  std::filesystem::create_directories(dir.path() / "textures");
  for (int t = kTextures / 2; t < kTextures; ++t)
    write_file(dir.path() / ("textures/a" + std::to_string(t) + ".dds"), files[t]);
  vfs::Config cfg;
  cfg.data_dirs = {dir.path()};
  vfs::Vfs v(cfg);
  ASSERT_TRUE(v.errors().empty()) << v.errors()[0];

  std::vector<scene::TextureHandle> handles;
  std::vector<scene::TextureData> expected;
  for (int t = 0; t < kTextures; ++t) {
    handles.push_back(vfs_texture(v, "textures\\a" + std::to_string(t) + ".dds"));
    expected.push_back(decode_texture(handles.back(), t % 3 == 0));
  }
  std::vector<int> mismatches(kThreads, 0);
  std::vector<std::thread> threads;
  for (int th = 0; th < kThreads; ++th)
    threads.emplace_back([&, th] {
      for (int k = 0; k < kTextures * 2; ++k) {
        int t = (k * 5 + th) % kTextures;
        scene::TextureData d = decode_texture(handles[t], t % 3 == 0);
        bool same = d.format == expected[t].format && d.levels.size() == expected[t].levels.size();
        for (size_t l = 0; same && l < d.levels.size(); ++l) same = d.levels[l].bytes == expected[t].levels[l].bytes;
        mismatches[th] += !same;
      }
    });
  for (auto& th : threads) th.join();
  for (int th = 0; th < kThreads; ++th) EXPECT_EQ(mismatches[th], 0) << "thread " << th;
}

}  // namespace
}  // namespace lx::tes3
