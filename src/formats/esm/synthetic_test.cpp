// The synthetic plugin at 1% scale: counts, consistency, determinism.
#include <gtest/gtest.h>

#include <unordered_set>

#include "core/strings.h"
#include "formats/esm/decode.h"
#include "formats/esm/synthetic.h"

namespace lx::esm {
namespace {

TEST(EsmSynthetic, SmallPluginParsesWithTheExpectedCounts) {
  SyntheticOptions opt{7, 0.01};
  SyntheticCounts want = synthetic_counts(opt);
  EXPECT_EQ(want.records.at("CELL"), 25u);
  EXPECT_EQ(want.records.at("LAND"), 14u);
  EXPECT_EQ(want.references, 2000u);
  std::vector<uint8_t> bytes = generate_synthetic_plugin(opt);
  Plugin p = Plugin::view(bytes, "synthetic.esm");
  EXPECT_EQ(p.size(), want.total_records());
  EXPECT_EQ(p.header().record_count, p.size());
  EXPECT_EQ(p.header().file_type, file_type::kEsm);
  EXPECT_EQ(p.type_counts(), want.records);

  size_t refs = 0, exteriors = 0, interiors = 0, persistent = 0;
  std::unordered_set<uint32_t> ref_numbers;
  for (size_t i = 0; i < p.size(); ++i) {
    RecordView r = p.record(i);
    if (r.type() != Cell::kType) continue;
    Cell c = p.load<Cell>(r);
    (c.interior() ? interiors : exteriors)++;
    for (const CellRef& ref : c.refs) {
      ++refs;
      persistent += ref.persistent;
      EXPECT_TRUE(ref_numbers.insert(ref.ref_num.pack()).second);
      // Every base ID is an object of this plugin.
      ASSERT_TRUE(find_object(p, ref.id)) << ref.id;
    }
    if (c.exterior()) {
      // Its LAND follows it.
      ASSERT_LT(i + 1, p.size());
      Land l = p.load<Land>(p.record(i + 1));
      EXPECT_EQ(l.grid_x, c.grid_x);
      EXPECT_EQ(l.grid_y, c.grid_y);
      EXPECT_TRUE(l.heights_valid() && l.colors_valid() && l.textures_valid());
      for (uint16_t t : *l.textures) ASSERT_LE(t, want.records.at("LTEX"));
    }
  }
  EXPECT_EQ(refs, want.references);
  EXPECT_EQ(exteriors, want.exterior_cells);
  EXPECT_EQ(interiors, want.interior_cells);
  EXPECT_GT(persistent, 0u);
  EXPECT_LT(persistent, refs);
  for (const RecordView& r : p)
    if (has_decoder(r.type())) {
      EXPECT_TRUE(decode(r).has_value());
    }
}

TEST(EsmSynthetic, TerrainIsContinuousAcrossCellEdges) {
  std::vector<uint8_t> bytes = generate_synthetic_plugin({3, 0.01});
  Plugin p = Plugin::view(bytes, "synthetic.esm");
  size_t edges = 0;
  p.for_each("LAND", [&](const RecordView& r) {
    Land a = p.load<Land>(r);
    auto east = find_land(p, a.grid_x + 1, a.grid_y);
    if (!east) return;
    Land b = p.load<Land>(*east);
    auto ha = a.heights->decode(), hb = b.heights->decode();
    for (int y = 0; y < kLandSide; ++y) ASSERT_EQ(ha[y * 65 + 64], hb[y * 65 + 0]) << y;
    ++edges;
  });
  EXPECT_GT(edges, 5u);
}

TEST(EsmSynthetic, SameSeedSameBytes) {
  auto a = generate_synthetic_plugin({42, 0.005});
  auto b = generate_synthetic_plugin({42, 0.005});
  auto c = generate_synthetic_plugin({43, 0.005});
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

}  // namespace
}  // namespace lx::esm
