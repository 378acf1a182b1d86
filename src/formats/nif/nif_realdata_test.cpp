// Conformance on real third-party NIFs: every block's type, name, start and
// end offsets (and vertex/triangle counts and texture names) as an
// independent reader found them, byte-exact write-back, refusal of other
// versions, and no crash on truncated files.
#include <gtest/gtest.h>

#include <cstring>
#include <cctype>

#include <fmt/format.h>

#include "core/error.h"
#include "formats/nif/blocks.h"
#include "formats/nif/file.h"
#include "formats/nif/nif_test_util.h"

namespace lx::nif {
namespace {

using lx::nif::test::load_json;
using lx::nif::test::nif_dir;
using lx::nif::test::realdata_nifs;

TEST(NifRealdata, EveryFileMatchesExpectedBlocks) {
  LX_REQUIRE_REALDATA(rd);
  auto expected = load_json(nif_dir(rd) / "EXPECTED_blocks.json");
  auto files = realdata_nifs(rd);
  ASSERT_GE(files.size(), 20u);
  for (const auto& rel : files) {
    SCOPED_TRACE(rel);
    ASSERT_TRUE(expected.contains(rel)) << "no expected values for " << rel;
    const auto& ex = expected[rel];
    MappedFile mf = MappedFile::open(nif_dir(rd) / rel);
    File f;
    try {
      f = File::read(mf.bytes());
    } catch (const Error& e) {
      FAIL() << e.what();
    }
    ASSERT_EQ(f.size(), ex["num_blocks"].get<size_t>());
    EXPECT_EQ(f.roots, ex["roots"].get<std::vector<int32_t>>());
    EXPECT_EQ(ex["bytes_consumed"].get<size_t>(), mf.size());
    EXPECT_TRUE(f.trailing.empty());
    ASSERT_EQ(f.spans.size(), f.size());
    for (const auto& eb : ex["blocks"]) {
      size_t i = eb["i"].get<size_t>();
      SCOPED_TRACE("block " + std::to_string(i));
      const Block* b = f.blocks[i].get();
      EXPECT_EQ(b->type(), eb["type"].get<std::string>());
      EXPECT_EQ(f.spans[i].offset, eb["offset"].get<uint64_t>());
      EXPECT_EQ(f.spans[i].end, eb["end"].get<uint64_t>());
      if (auto* net = dynamic_cast<const NiObjectNET*>(b)) {
        EXPECT_EQ(net->name, eb.value("name", std::string()));
      }
      if (auto* gd = dynamic_cast<const NiGeometryData*>(b)) {
        ASSERT_TRUE(eb.contains("num_vertices"));
        EXPECT_EQ(gd->num_vertices, eb["num_vertices"].get<int>());
      }
      if (auto* sp = dynamic_cast<const NiScreenPolygon*>(b)) {
        EXPECT_EQ(sp->vertices.size(), eb["num_vertices"].get<size_t>());
      }
      if (eb.contains("num_triangles")) {
        auto* td = dynamic_cast<const NiTriShapeData*>(b);
        ASSERT_NE(td, nullptr);
        EXPECT_EQ(td->num_triangles, eb["num_triangles"].get<int>());
        EXPECT_EQ(td->triangles.size(), eb["num_triangles"].get<size_t>());
      }
      if (auto* st = dynamic_cast<const NiSourceTexture*>(b)) {
        if (st->use_external) {
          EXPECT_EQ(st->file_name, eb["filename"].get<std::string>());
        } else {
          EXPECT_FALSE(eb.contains("filename"));
        }
      }
    }
  }
}

}  // namespace
}  // namespace lx::nif

namespace lx::nif {
namespace {

// "10.1.0.0" out of "gamebryo_10.1.0.0_lodtest.nif"; empty when absent.
std::string dotted_version_in(const std::string& name) {
  for (size_t i = 0; i < name.size(); ++i) {
    size_t j = i, parts = 0;
    while (parts < 4) {
      size_t k = j;
      while (k < name.size() && std::isdigit(static_cast<unsigned char>(name[k]))) ++k;
      if (k == j) break;
      ++parts;
      j = k;
      if (parts < 4) {
        if (j >= name.size() || name[j] != '.') break;
        ++j;
      }
    }
    if (parts == 4) return name.substr(i, j - i);
  }
  return {};
}

TEST(NifRealdata, EveryFileWritesBackByteForByte) {
  LX_REQUIRE_REALDATA(rd);
  for (const auto& rel : realdata_nifs(rd)) {
    SCOPED_TRACE(rel);
    MappedFile mf = MappedFile::open(nif_dir(rd) / rel);
    File f = File::read(mf.bytes());
    std::vector<uint8_t> out = f.write();
    ASSERT_EQ(out.size(), mf.size());
    EXPECT_TRUE(std::equal(out.begin(), out.end(), mf.bytes().begin()));
    // And what was written reads back to the same blocks.
    File again = File::read(out);
    ASSERT_EQ(again.size(), f.size());
    for (size_t i = 0; i < f.size(); ++i) EXPECT_EQ(again.spans[i].offset, f.spans[i].offset);
  }
}

TEST(NifRealdata, OtherVersionsAreRefusedNamingTheirVersion) {
  LX_REQUIRE_REALDATA(rd);
  auto dir = nif_dir(rd) / "not_4.0.0.2";
  size_t seen = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    std::string name = e.path().filename().string();
    SCOPED_TRACE(name);
    MappedFile mf = MappedFile::open(e.path());
    // The version the file claims: in its name for the Gamebryo and
    // NetImmerse files, else the u32 after the header line.
    std::string version = dotted_version_in(name);
    if (version.empty()) {
      Bytes b = mf.bytes();
      size_t nl = 0;
      while (nl < b.size() && b[nl] != '\n') ++nl;
      ASSERT_LE(nl + 5, b.size());
      uint32_t v;
      std::memcpy(&v, b.data() + nl + 1, 4);
      version = fmt::format("0x{:08X}", v);
    }
    try {
      File::read(mf.bytes());
      ADD_FAILURE() << "read a file that is not 4.0.0.2";
    } catch (const FormatError& err) {
      EXPECT_NE(std::string(err.what()).find(version), std::string::npos) << err.what();
    }
    ++seen;
  }
  EXPECT_GE(seen, 5u);
}

TEST(NifRealdata, TruncatedFilesFailCleanly) {
  LX_REQUIRE_REALDATA(rd);
  for (const auto& rel : realdata_nifs(rd)) {
    SCOPED_TRACE(rel);
    MappedFile mf = MappedFile::open(nif_dir(rd) / rel);
    Bytes all = mf.bytes();
    size_t cuts = std::min<size_t>(200, all.size());
    // Each prefix is copied to the very end of one heap buffer, so that a
    // read past its last byte runs into ASan's redzone, without a fresh
    // allocation per cut.
    std::vector<uint8_t> buf(all.size());
    for (size_t k = 0; k < cuts; ++k) {
      size_t len = all.size() * k / cuts;
      uint8_t* start = buf.data() + buf.size() - len;
      std::memcpy(start, all.data(), len);
      EXPECT_THROW(File::read(Bytes(start, len)), Error) << "cut at " << len;
    }
  }
}

}  // namespace
}  // namespace lx::nif
