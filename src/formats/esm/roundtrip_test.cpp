// Every real plugin written back byte for byte, and cut short at 200 places.
#include <gtest/gtest.h>

#include <set>

#include "core/mapped_file.h"
#include "core/test_support.h"
#include "formats/esm/esm_test_util.h"
#include "formats/esm/decode.h"
#include "formats/esm/plugin.h"
#include "formats/esm/plugin_writer.h"

namespace lx::esm {
namespace {

TEST(EsmRoundTrip, EveryRealPluginIsWrittenBackByteForByte) {
  LX_REQUIRE_REALDATA(root);
  auto files = test::tes3_files(root);
  ASSERT_FALSE(files.empty());
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    Plugin p = Plugin::open(f);
    std::vector<uint8_t> out = write_plugin(p);
    ASSERT_EQ(out.size(), p.bytes().size());
    EXPECT_TRUE(std::equal(out.begin(), out.end(), p.bytes().begin()));

    // The same through PluginWriter, the way a merger would copy records.
    PluginWriter w = PluginWriter::with_raw_header(p.header_record());
    for (const RecordView& r : p) w.add_raw(r);
    EXPECT_EQ(w.record_count(), p.size());
    std::vector<uint8_t> again = w.finish();
    EXPECT_EQ(again, out);
  }
}

TEST(EsmRoundTrip, TruncationSweepGivesLxErrors) {
  LX_REQUIRE_REALDATA(root);
  for (const auto& f : test::tes3_files(root)) {
    SCOPED_TRACE(f.string());
    std::vector<uint8_t> bytes = read_file(f);
    Plugin full = Plugin::view(bytes, f.filename().string());
    // Cutting exactly where a record ends leaves a valid, shorter plugin.
    std::map<size_t, size_t> boundary_records;
    size_t end = full.header_record().raw().size();
    boundary_records[end] = 0;
    for (size_t i = 0; i < full.size(); ++i) {
      end = full.record(i).offset() + full.record(i).raw().size();
      boundary_records[end] = i + 1;
    }
    std::set<size_t> cuts;
    for (size_t k = 0; k < 200; ++k) cuts.insert(k * bytes.size() / 200);
    size_t errors = 0;
    for (size_t cut : cuts) {
      SCOPED_TRACE(cut);
      Bytes prefix(bytes.data(), cut);
      auto b = boundary_records.find(cut);
      try {
        Plugin p = Plugin::view(prefix, "cut.esp");
        ASSERT_NE(b, boundary_records.end()) << "a cut inside a record was accepted";
        EXPECT_EQ(p.size(), b->second);
      } catch (const Error& e) {
        EXPECT_EQ(b, boundary_records.end()) << "a cut between records failed: " << e.what();
        EXPECT_NE(std::string(e.what()).find("cut.esp"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find(cut == 0 ? "empty file" : "remain"), std::string::npos) << e.what();
        ++errors;
      } catch (const std::exception& e) {
        FAIL() << "not an lx::Error: " << e.what();
      }
    }
    EXPECT_GT(errors, cuts.size() / 2);
  }
}

// Indexes bytes and decodes the typed records that hold byte `at` (the
// others are the same bytes as before); any failure must be an lx::Error.
void parse_around(Bytes bytes, size_t at) {
  Plugin p = Plugin::view(bytes, "bad.esp");
  if (at < p.header_record().raw().size()) decode(p.header_record());
  for (const RecordView& r : p)
    if (at >= r.offset() && at < r.offset() + r.raw().size()) decode(r);
}

TEST(EsmRoundTrip, CorruptionSweepGivesLxErrorsOnly) {
  LX_REQUIRE_REALDATA(root);
  for (const auto& f : test::tes3_files(root)) {
    SCOPED_TRACE(f.string());
    const std::vector<uint8_t> original = read_file(f);
    std::vector<uint8_t> bytes = original;
    // 100 places, two values each: 200 damaged copies per file.
    for (size_t k = 0; k < 100; ++k) {
      size_t at = k * original.size() / 100;
      // Alternate between a huge byte (sizes that claim too much) and zero
      // (sizes that claim too little, so fields come up short).
      for (uint8_t v : {uint8_t{0xFF}, uint8_t{0x00}}) {
        bytes[at] = v;
        try {
          parse_around(bytes, at);
        } catch (const Error&) {
        } catch (const std::exception& e) {
          FAIL() << "byte " << at << " = " << int(v) << ": not an lx::Error: " << e.what();
        }
        bytes[at] = original[at];
      }
    }
  }
}

}  // namespace
}  // namespace lx::esm
