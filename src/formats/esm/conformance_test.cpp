// The index against EXPECTED_records.json, which an independent reader wrote
// for every real plugin in realdata/esm.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>

#include "core/encoding.h"
#include "core/test_support.h"
#include "formats/esm/esm_test_util.h"
#include "formats/esm/plugin.h"

namespace lx::esm {
namespace {

// The expected file writes SKIL and MGEF IDs as "INDX=n", a missing ID as
// null, and for INFO the NAME (the response text) where the index keys INFO
// by INAM, its real ID.
nlohmann::json expected_style_id(const RecordView& r) {
  if (r.type() == FourCC("INFO")) {
    auto name = r.find("NAME");
    return name ? nlohmann::json(to_utf8(name->str())) : nlohmann::json(nullptr);
  }
  if (r.type() == FourCC("SKIL") || r.type() == FourCC("MGEF")) {
    auto i = r.index_id();
    return i ? nlohmann::json("INDX=" + std::to_string(*i)) : nlohmann::json(nullptr);
  }
  if (!r.has_id()) return nullptr;
  return to_utf8(r.id(), CodePage::Win1252);
}

// Python's hex(): the form the expected file's flag histogram uses.
std::string fmt_flags(uint32_t f) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%x", f);
  return b;
}

std::string tags_of(const RecordView& r) {
  std::string s;
  for (const Subrecord& sub : r.subrecords()) s += sub.tag.str();
  return s;
}

void check_record(const RecordView& r, const nlohmann::json& want, bool full) {
  SCOPED_TRACE(r.label());
  EXPECT_EQ(r.type().str(), want["type"].get<std::string>());
  EXPECT_EQ(expected_style_id(r), want["id"]);
  EXPECT_EQ(r.offset(), want["offset"].get<uint64_t>());
  EXPECT_EQ(r.size(), want["size"].get<uint32_t>());
  if (!full) return;
  EXPECT_EQ(r.flags(), want["flags"].get<uint32_t>());
  std::string subs = want["subs"].get<std::string>();
  // Long records are summarised as "240 subrecords".
  if (subs.ends_with(" subrecords"))
    EXPECT_EQ(std::to_string(r.subrecord_count()) + " subrecords", subs);
  else
    EXPECT_EQ(tags_of(r), subs);
  uint32_t walked = 0;
  for (const Subrecord& s : r.subrecords()) walked += s.tag.value != 0;
  EXPECT_EQ(r.subrecord_count(), walked);
}

TEST(EsmConformance, EveryRealPluginIsInTheExpectedFile) {
  LX_REQUIRE_REALDATA(root);
  nlohmann::json expected = test::expected_records(root);
  auto files = test::tes3_files(root);
  ASSERT_GE(files.size(), 13u);
  for (const auto& f : files) EXPECT_TRUE(expected.contains(test::expected_key(root, f))) << f;
  EXPECT_EQ(files.size(), expected.size());
}

TEST(EsmConformance, MatchesExpectedRecords) {
  LX_REQUIRE_REALDATA(root);
  nlohmann::json expected = test::expected_records(root);
  for (const auto& f : test::tes3_files(root)) {
    std::string key = test::expected_key(root, f);
    SCOPED_TRACE(key);
    const nlohmann::json& want = expected[key];
    Plugin p = Plugin::open(f);
    EXPECT_EQ(p.bytes().size(), want["size"].get<size_t>());

    const Header& h = p.header();
    const auto& wh = want["header"];
    EXPECT_FLOAT_EQ(h.version, wh["version"].get<float>());
    EXPECT_EQ(h.file_type, wh["file_type"].get<uint32_t>());
    EXPECT_EQ(to_utf8(h.author), wh["author"].get<std::string>());
    EXPECT_EQ(to_utf8(h.description), wh["description"].get<std::string>());
    EXPECT_EQ(h.record_count, wh["num_records_field"].get<uint32_t>());

    ASSERT_EQ(h.masters.size(), want["masters"].size());
    for (size_t i = 0; i < h.masters.size(); ++i) {
      EXPECT_EQ(h.masters[i].name, want["masters"][i]["name"].get<std::string>());
      EXPECT_EQ(h.masters[i].size, want["masters"][i]["size"].get<uint64_t>());
    }
    std::vector<std::string> header_tags;
    for (const Subrecord& s : p.header_record().subrecords()) header_tags.push_back(s.tag.str());
    EXPECT_EQ(header_tags, want["header_subrecords"].get<std::vector<std::string>>());
    EXPECT_EQ(p.header_record().header1(), want["header_hdr1"].get<uint32_t>());
    EXPECT_EQ(p.header_record().flags(), want["header_flags"].get<uint32_t>());

    EXPECT_EQ(p.size(), want["num_records_actual"].get<size_t>());
    std::map<std::string, size_t> types;
    for (auto& [t, n] : p.type_counts()) types[t.str()] = n;
    EXPECT_EQ(types, (want["record_types"].get<std::map<std::string, size_t>>()));

    std::map<std::string, size_t> flags;
    size_t total_subs = 0;
    for (const RecordView& r : p) {
      ++flags[fmt_flags(r.flags())];
      total_subs += r.subrecord_count();
    }
    EXPECT_EQ(flags, (want["record_flags"].get<std::map<std::string, size_t>>()));
    EXPECT_EQ(total_subs, want["total_subrecords"].get<size_t>());

    if (want.contains("records")) {
      ASSERT_EQ(want["records"].size(), p.size());
      for (size_t i = 0; i < p.size(); ++i) check_record(p.record(i), want["records"][i], true);
    }
    if (want.contains("first_records")) {
      ASSERT_LE(want["first_records"].size(), p.size());
      for (size_t i = 0; i < want["first_records"].size(); ++i)
        check_record(p.record(i), want["first_records"][i], false);
    }
    if (want.contains("last_record")) {
      ASSERT_FALSE(p.empty());
      check_record(p.record(p.size() - 1), want["last_record"], false);
    }
  }
}

TEST(EsmConformance, HedrCountIsNotTrusted) {
  LX_REQUIRE_REALDATA(root);
  Plugin p = Plugin::open(root / "esm/openmw_example_suite/template.omwgame");
  EXPECT_EQ(p.header().record_count, 1824u);
  EXPECT_EQ(p.size(), 1852u);
}

TEST(EsmConformance, Cp1252DescriptionBecomesUtf8) {
  LX_REQUIRE_REALDATA(root);
  Plugin p = Plugin::open(root / "esm/ortham_testing_plugins/Blank.esp");
  EXPECT_EQ(p.header().description, "\x80\x83\x8A");  // the bytes as stored
  EXPECT_EQ(to_utf8(p.header().description, CodePage::Win1252), "\u20AC\u0192\u0160");
  Plugin esm = Plugin::open(root / "esm/ortham_testing_plugins/Blank.esm");
  EXPECT_EQ(esm.header().description, "v5.0");
}

TEST(EsmConformance, OblivionPluginIsRefused) {
  LX_REQUIRE_REALDATA(root);
  auto path = root / "esm/not_tes3/pyffi_tes4_oblivion.esp";
  try {
    Plugin::open(path);
    FAIL() << "a TES4 file was accepted";
  } catch (const FormatError& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("pyffi_tes4_oblivion.esp"), std::string::npos) << m;
    EXPECT_NE(m.find("not a TES3 plugin"), std::string::npos) << m;
    EXPECT_NE(m.find("'TES4'"), std::string::npos) << m;
    EXPECT_NE(m.find("Oblivion"), std::string::npos) << m;
  }
}

TEST(EsmConformance, FindsRecordsById) {
  LX_REQUIRE_REALDATA(root);
  Plugin p = Plugin::open(root / "esm/greatness7_tes3/all_types.esp");
  auto r = p.find("STAT", "TEST_STATIC_P");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->id(), "test_static_p");
  EXPECT_EQ(r->offset(), 3384u);
  EXPECT_FALSE(p.find("DOOR", "test_static_p"));
  auto cell = p.find("CELL", "dagoth ur, facility cavern");
  ASSERT_TRUE(cell);
  EXPECT_EQ(cell->offset(), 42728u);
  auto script = p.find("SCPT", "test_script");
  ASSERT_TRUE(script);
  EXPECT_EQ(script->offset(), 2241u);
  EXPECT_LE(p.index_heap_bytes(), 64 * p.size());
}

}  // namespace
}  // namespace lx::esm
