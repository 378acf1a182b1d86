// write_sample: the Data Files folder on disk, and what it refuses.
#include <gtest/gtest.h>

#include <fstream>

#include "core/error.h"
#include "core/mapped_file.h"
#include "core/test_support.h"
#include "sample/sample.h"
#include "sample/sample_test_util.h"

namespace lx::sample {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& p) {
  std::vector<uint8_t> b = read_file(p);
  return std::string(b.begin(), b.end());
}

void write_text(const fs::path& p, std::string_view text) {
  std::ofstream(p, std::ios::binary) << text;
}

TEST(SampleOutput, WritesTheFourFilesAsGenerated) {
  lx::test::TempDir dir;
  fs::path out = dir / "Data Files";
  Manifest m = write_sample(out);
  ASSERT_EQ(m.files.size(), 4u);
  for (const FileManifest& f : m.files) {
    ASSERT_TRUE(fs::is_regular_file(out / f.name)) << f.name;
    EXPECT_EQ(fs::file_size(out / f.name), f.size) << f.name;
  }
  for (const GeneratedFile& g : test::shared().files) EXPECT_TRUE(read_file(out / g.name) == g.bytes) << g.name;
  EXPECT_EQ(read_text(out / std::string(kConfigName)), openmw_cfg(out));
  // Nothing else in the folder.
  size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(out)) ++entries;
  EXPECT_EQ(entries, 4u);
}

TEST(SampleOutput, ConfigNamesTheFolderArchiveAndContentInLoadOrder) {
  std::string cfg = openmw_cfg("/data/lx sample");
  EXPECT_TRUE(cfg.starts_with(kConfigMarker));
  EXPECT_NE(cfg.find("\ndata=\"/data/lx sample\"\n"), std::string::npos) << cfg;
  EXPECT_NE(cfg.find("\nfallback-archive=lxsample.bsa\n"), std::string::npos);
  size_t esm = cfg.find("\ncontent=lxsample.esm\n"), esp = cfg.find("\ncontent=lxsample_patch.esp\n");
  ASSERT_NE(esm, std::string::npos);
  ASSERT_NE(esp, std::string::npos);
  EXPECT_LT(esm, esp);
  // OpenMW's quoting: & escapes the next character.
  EXPECT_NE(openmw_cfg("/a&b\"c").find("data=\"/a&&b&\"c\"\n"), std::string::npos);
}

TEST(SampleOutput, RewritesItsOwnFilesButNotOthers) {
  lx::test::TempDir dir;
  write_generated(test::shared(), dir.path());
  EXPECT_NO_THROW(write_generated(test::shared(), dir.path()));  // its own files are recognised

  for (std::string_view name : {kEsmName, kPatchName, kBsaName, kConfigName}) {
    SCOPED_TRACE(name);
    lx::test::TempDir other;
    write_text(other / std::string(name), "someone else's file");
    try {
      write_generated(test::shared(), other.path());
      ADD_FAILURE() << "overwrote a foreign " << name;
    } catch (const RefusedError& e) {
      EXPECT_NE(std::string(e.what()).find("--force"), std::string::npos) << e.what();
      EXPECT_EQ(e.file(), (other / std::string(name)).string());
    }
    // Refused before anything was written.
    EXPECT_EQ(read_text(other / std::string(name)), "someone else's file");
    size_t entries = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(other.path())) ++entries;
    EXPECT_EQ(entries, 1u);

    WriteOptions force;
    force.force = true;
    write_generated(test::shared(), other.path(), force);
    EXPECT_NE(read_text(other / std::string(name)), "someone else's file");
  }
}

TEST(SampleOutput, EnsureWritesOnlyWhatIsMissingOrStale) {
  lx::test::TempDir dir;
  fs::path out = dir / "sample";
  Manifest first = ensure_sample(out);
  EXPECT_EQ(first.files.size(), 4u);
  fs::path esm = out / std::string(kEsmName);
  ASSERT_TRUE(fs::is_regular_file(esm));
  // Up to date: nothing is rewritten (the file's time stays).
  fs::file_time_type old = fs::file_time_type::clock::now() - std::chrono::hours(1);
  fs::last_write_time(esm, old);
  ensure_sample(out);
  EXPECT_EQ(fs::last_write_time(esm), old);
  // A stale or missing file brings the folder up to date.
  std::vector<uint8_t> bytes = read_file(esm);
  bytes.back() ^= 1;
  write_file(esm, bytes);
  fs::remove(out / std::string(kBsaName));
  ensure_sample(out);
  EXPECT_TRUE(read_file(esm) == test::shared().file(kEsmName)->bytes);
  EXPECT_TRUE(read_file(out / std::string(kBsaName)) == test::shared().file(kBsaName)->bytes);
  // Foreign files are still refused.
  write_text(out / std::string(kPatchName), "not ours");
  EXPECT_THROW(ensure_sample(out), RefusedError);
}

TEST(SampleOutput, RefusesAFolderInPlaceOfAFileEvenWithForce) {
  lx::test::TempDir dir;
  fs::create_directory(dir / std::string(kConfigName));
  WriteOptions force;
  force.force = true;
  EXPECT_THROW(write_generated(test::shared(), dir.path(), force), RefusedError);
  EXPECT_FALSE(fs::exists(dir / std::string(kEsmName)));
}

TEST(SampleOutput, RefusesAPathThatIsAFile) {
  lx::test::TempDir dir;
  write_text(dir / "plain", "x");
  EXPECT_THROW(write_generated(test::shared(), dir / "plain"), IoError);
}

}  // namespace
}  // namespace lx::sample
