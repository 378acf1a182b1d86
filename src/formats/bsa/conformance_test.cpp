// The real third-party archives in ../shared/realdata/bsa against
// EXPECTED_bsa.json, which an independent reader wrote.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/mapped_file.h"
#include "core/test_support.h"
#include "formats/bsa/archive.h"
#include "formats/bsa/sha256_for_tests.h"
#include "formats/bsa/writer.h"

namespace lx::bsa {

namespace {

namespace fs = std::filesystem;

nlohmann::json expected(const fs::path& root) {
  std::ifstream in(root / "bsa" / "EXPECTED_bsa.json");
  return nlohmann::json::parse(in);
}

uint32_t hex32(const nlohmann::json& j) { return static_cast<uint32_t>(std::stoul(j.get<std::string>(), nullptr, 16)); }

std::string to_hex(std::string_view s) {
  static constexpr char digits[] = "0123456789abcdef";
  std::string out;
  for (unsigned char c : s) out += {digits[c >> 4], digits[c & 15]};
  return out;
}

std::string error_of(const fs::path& p) {
  try {
    Archive::load(p);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

Bytes as_bytes(const std::vector<uint8_t>& v) { return {v.data(), v.size()}; }

}  // namespace

TEST(BsaRealData, EveryEntryMatchesTheIndependentReader) {
  LX_REQUIRE_REALDATA(root);
  nlohmann::json exp = expected(root);
  ASSERT_EQ(exp["archives"].size(), 2u);
  for (auto& [rel, a] : exp["archives"].items()) {
    SCOPED_TRACE(rel);
    Archive ar = Archive::load(root / "bsa" / rel);
    EXPECT_EQ(ar.file_size(), a["size"].get<uint64_t>());
    EXPECT_EQ(test::sha256_hex(ar.file_bytes()), a["sha256"].get<std::string>());
    EXPECT_EQ(ar.hash_offset(), a["hash_offset"].get<uint32_t>());
    EXPECT_EQ(ar.data_start(), a["data_start"].get<uint64_t>());
    EXPECT_TRUE(ar.warnings().empty());
    ASSERT_EQ(ar.size(), a["num_files"].get<size_t>());
    ASSERT_EQ(ar.size(), a["files"].size());
    for (size_t i = 0; i < ar.size(); ++i) {
      const nlohmann::json& f = a["files"][i];
      const Entry& e = ar.entries()[i];
      SCOPED_TRACE(e.name);
      EXPECT_EQ(to_hex(e.name), f["name_hex"].get<std::string>());
      EXPECT_EQ(e.size, f["size"].get<uint32_t>());
      EXPECT_EQ(e.offset, f["offset_rel_data"].get<uint32_t>());
      EXPECT_EQ(ar.file_offset(e), f["abs_offset"].get<uint64_t>());
      EXPECT_EQ(e.hash.lo, hex32(f["hash_lo"]));
      EXPECT_EQ(e.hash.hi, hex32(f["hash_hi"]));
      EXPECT_EQ(test::sha256_hex(ar.bytes(e)), f["sha256"].get<std::string>());
      EXPECT_EQ(ar.find(f["name_cp1252"].get<std::string>()), &e);
      if (f.contains("expected_content")) {
        Bytes b = ar.bytes(e);
        EXPECT_EQ(std::string(b.begin(), b.end()), f["expected_content"].get<std::string>());
      }
    }
  }
}

TEST(BsaRealData, HashVectorsFromMorrowindPaths) {
  LX_REQUIRE_REALDATA(root);
  nlohmann::json exp = expected(root)["hash_vectors"];
  ASSERT_EQ(exp["vectors"].size(), 10u);
  for (auto& [path, v] : exp["vectors"].items()) {
    Hash h = hash_path(path);
    EXPECT_EQ(h.lo, hex32(v["lo"])) << path;
    EXPECT_EQ(h.hi, hex32(v["hi"])) << path;
    EXPECT_EQ("0x" + hash_hex(h), v["expected"].get<std::string>()) << path;
  }
  ASSERT_EQ(exp["write_test_expected"].size(), 6u);
  for (auto& [path, v] : exp["write_test_expected"].items()) {
    EXPECT_EQ(hash_path(path), (Hash{hex32(v[0]), hex32(v[1])})) << path;
  }
}

TEST(BsaRealData, InvalidArchivesFailWithClearMessages) {
  LX_REQUIRE_REALDATA(root);
  fs::path dir = root / "bsa/bsa_rs/tes3_invalid_test";
  std::string m = error_of(dir / "invalid_magic.bsa");
  EXPECT_NE(m.find("invalid_magic.bsa: at 0x0: version field is 0x00000200, expected 0x00000100"), std::string::npos) << m;
  m = error_of(dir / "invalid_exhausted.bsa");
  EXPECT_NE(m.find("invalid_exhausted.bsa: at 0x4: hash table offset 0xCCCCCCCC"), std::string::npos) << m;
  EXPECT_NE(m.find("past the end of the 61-byte file"), std::string::npos) << m;
}

TEST(BsaRealData, OtherGamesArchivesAreNamed) {
  LX_REQUIRE_REALDATA(root);
  fs::path dir = root / "bsa/not_tes3";
  for (const char* f : {"pyffi_oblivion_v103.bsa", "ortham_oblivion_blank.bsa", "bsa_rs_tes4_guess.bsa"}) {
    std::string m = error_of(dir / f);
    EXPECT_NE(m.find(std::string(f) + ": at 0x0: magic 'BSA\\0' with version 0x67: an Oblivion archive, not a Morrowind BSA"),
              std::string::npos)
        << m;
  }
  std::string m = error_of(dir / "bsa_rs_fo4_guess.ba2");
  EXPECT_NE(m.find("magic 'BTDX': a Fallout 4"), std::string::npos) << m;
}

TEST(BsaRealData, LooseCopiesEqualTheEntries) {
  LX_REQUIRE_REALDATA(root);
  fs::path dir = root / "bsa/bsa_rs/tes3_read_test";
  Archive a = Archive::load(dir / "test.bsa");
  for (const char* rel : {"share/License.txt", "characters/character_0000.png"}) {
    std::vector<uint8_t> loose = read_file(dir / rel);
    const Entry* e = a.find(rel);
    ASSERT_NE(e, nullptr) << rel;
    Bytes b = a.bytes(*e);
    EXPECT_EQ(std::vector<uint8_t>(b.begin(), b.end()), loose) << rel;
    // And through the stream.
    auto s = a.open(rel);
    std::vector<uint8_t> via(loose.size() + 1);
    s->read(reinterpret_cast<char*>(via.data()), static_cast<std::streamsize>(via.size()));
    EXPECT_EQ(static_cast<size_t>(s->gcount()), loose.size());
    via.resize(loose.size());
    EXPECT_EQ(via, loose);
  }
}

TEST(BsaRealData, ByteExactRoundTrip) {
  LX_REQUIRE_REALDATA(root);
  for (const char* rel : {"bsa_rs/tes3_read_test/test.bsa", "bsa_rs/common_guess_test/tes3.bsa"}) {
    Archive a = Archive::load(root / "bsa" / rel);
    std::vector<uint8_t> out = rewrite(a);
    Bytes orig = a.file_bytes();
    EXPECT_TRUE(std::equal(out.begin(), out.end(), orig.begin(), orig.end())) << rel;
  }
}

TEST(BsaRealData, PackingTheLooseFilesFromScratchGivesTheSameArchive) {
  // Both archives were written by another packer from these files: the
  // from-scratch path (hash order, data in name order) must land on the
  // same bytes.
  LX_REQUIRE_REALDATA(root);
  fs::path dir = root / "bsa/bsa_rs/tes3_read_test";
  std::vector<uint8_t> lic = read_file(dir / "share/License.txt"), png = read_file(dir / "characters/character_0000.png");
  std::vector<PackEntry> in = {{"share/License.txt", as_bytes(lic)}, {"characters/character_0000.png", as_bytes(png)}};
  EXPECT_EQ(pack(in), read_file(dir / "test.bsa"));

  std::string hello = "hello world!\r\n";
  std::vector<PackEntry> one = {{"misc/example.txt", {reinterpret_cast<const uint8_t*>(hello.data()), hello.size()}}};
  EXPECT_EQ(pack(one), read_file(root / "bsa/bsa_rs/common_guess_test/tes3.bsa"));
}

TEST(BsaRealData, TruncationSweepNeverCrashes) {
  LX_REQUIRE_REALDATA(root);
  size_t files = 0;
  for (const auto& de : fs::recursive_directory_iterator(root / "bsa")) {
    if (!de.is_regular_file()) continue;
    std::string ext = de.path().extension().string();
    if (ext != ".bsa" && ext != ".ba2") continue;
    ++files;
    std::vector<uint8_t> all = read_file(de.path());
    const size_t cuts = std::min<size_t>(200, all.size());
    for (size_t k = 0; k < cuts; ++k) {
      size_t len = all.size() * k / cuts;  // 0 .. size-1, spread evenly
      std::vector<uint8_t> cut(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(len));
      EXPECT_THROW(Archive::from_bytes(std::move(cut), de.path().filename().string()), Error)
          << de.path() << " cut at " << len;
    }
  }
  EXPECT_EQ(files, 8u);  // 2 TES3, 2 invalid, 4 from other games
}

}  // namespace lx::bsa
