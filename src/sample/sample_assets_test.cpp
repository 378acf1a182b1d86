// The archive and everything in it, read back with lxengine's own readers:
// the same structural checks the real game files get.
#include <gtest/gtest.h>

#include <set>

#include "core/strings.h"
#include "formats/bsa/archive.h"
#include "formats/bsa/hash.h"
#include "formats/image/dds_reader.h"
#include "formats/nif/blocks.h"
#include "formats/nif/file.h"
#include "formats/nif/model.h"
#include "sample/models.h"
#include "sample/sample_test_util.h"
#include "sample/textures.h"

namespace lx::sample {
namespace {

using test::file_bytes;
using test::shared;

bsa::Archive archive() { return bsa::Archive::view(file_bytes(kBsaName), std::string(kBsaName)); }

TEST(SampleArchive, HashesAndNamesMatchTheManifest) {
  bsa::Archive a = archive();
  EXPECT_TRUE(a.warnings().empty());
  std::set<std::string> names;
  for (const bsa::Entry& e : a.entries()) {
    EXPECT_EQ(e.hash, bsa::hash_path(e.name)) << e.name;
    EXPECT_EQ(e.name, normalize_path(e.name));
    EXPECT_GT(e.size, 0u);
    names.insert(e.name);
  }
  std::set<std::string> expected(shared().manifest.models.begin(), shared().manifest.models.end());
  expected.insert(shared().manifest.textures.begin(), shared().manifest.textures.end());
  EXPECT_EQ(names, expected);
  EXPECT_EQ(shared().manifest.models.size(), kModelCount);
  EXPECT_EQ(shared().manifest.textures.size(), kTextureCount);
  // Small enough to generate and ship with the tests.
  EXPECT_LT(a.file_size(), 4u << 20);
}

TEST(SampleArchive, EveryNifReadsWritesBackAndHasTexturedTriangles) {
  bsa::Archive a = archive();
  for (const std::string& path : shared().manifest.models) {
    SCOPED_TRACE(path);
    const bsa::Entry* e = a.find(path);
    ASSERT_NE(e, nullptr);
    Bytes bytes = a.bytes(*e);
    nif::File f = nif::File::read(bytes);
    std::vector<uint8_t> again = f.write();
    EXPECT_TRUE(std::equal(again.begin(), again.end(), bytes.begin(), bytes.end())) << "not written back byte for byte";
    nif::Model m = nif::build_model(f);
    ASSERT_FALSE(m.shapes.empty());
    EXPECT_EQ(m.dropped_triangles, 0u);
    for (const nif::Shape& s : m.shapes) {
      EXPECT_GT(s.triangle_count(), 0u) << s.name;
      EXPECT_EQ(s.normals.size(), s.positions.size()) << s.name;
      ASSERT_EQ(s.uv_sets.size(), 1u) << s.name;
      ASSERT_TRUE(s.state.texturing.present) << s.name;
      for (const nif::TextureMap& t : s.state.texturing.maps) {
        if (!t.present) continue;
        EXPECT_TRUE(a.contains(test::resolve_texture(t.file))) << s.name << ": " << t.file;
      }
      EXPECT_TRUE(s.state.material.present) << s.name;
    }
  }
}

const nif::NiNode* find_node(const nif::File& f, std::string_view name) {
  for (const nif::NiNode* n : f.all<nif::NiNode>())
    if (n->name == name) return n;
  return nullptr;
}

nif::File read_model(const bsa::Archive& a, Model m) { return nif::File::read(a.bytes(*a.find(model_archive_path(m)))); }

TEST(SampleArchive, LightModelsHaveAnEmissiveFlameAtAttachLight) {
  bsa::Archive a = archive();
  for (Model model : {Model::Candle, Model::WallTorch}) {
    SCOPED_TRACE(model_stem(model));
    nif::File f = read_model(a, model);
    const nif::NiNode* attach = find_node(f, "AttachLight");
    ASSERT_NE(attach, nullptr);
    EXPECT_GT(attach->translation.z, 0);
    ASSERT_FALSE(attach->children.empty());
    const auto* flame = dynamic_cast<const nif::NiTriShape*>(f.block(attach->children[0].index));
    ASSERT_NE(flame, nullptr);
    nif::Model m = nif::build_model(f);
    bool found = false;
    for (const nif::Shape& s : m.shapes) {
      if (s.block != attach->children[0].index) continue;
      found = true;
      EXPECT_GT(s.state.material.emissive.r, 0.5f);
      EXPECT_TRUE(s.state.texturing.glow().present);
      EXPECT_EQ(test::resolve_texture(s.state.texturing.glow().file), texture_archive_path(Tex::FlameGlow));
      // The shape sits at the node: its model-space origin is the flame's.
      EXPECT_FLOAT_EQ(s.world.translation.z, attach->translation.z);
    }
    EXPECT_TRUE(found);
  }
}

TEST(SampleArchive, RugIsAlphaTestedAndBannerBlended) {
  bsa::Archive a = archive();
  nif::Model rug = nif::build_model(read_model(a, Model::Rug));
  ASSERT_EQ(rug.shapes.size(), 1u);
  const nif::AlphaState& ra = rug.shapes[0].state.alpha;
  EXPECT_TRUE(ra.present);
  EXPECT_TRUE(ra.test);
  EXPECT_FALSE(ra.blend);
  EXPECT_EQ(ra.threshold, 128);

  nif::Model banner = nif::build_model(read_model(a, Model::Banner));
  bool blended = false;
  for (const nif::Shape& s : banner.shapes)
    if (s.state.alpha.present) {
      blended = true;
      EXPECT_TRUE(s.state.alpha.blend);
      EXPECT_FALSE(s.state.alpha.test);
      EXPECT_TRUE(s.state.two_sided());
      EXPECT_EQ(test::resolve_texture(s.state.texturing.base().file), texture_archive_path(Tex::Banner));
    }
  EXPECT_TRUE(blended);
}

TEST(SampleArchive, ModelsFaceOutwards) {
  // For closed shapes, the triangles' signed volume is positive when their
  // counter-clockwise side faces out.
  bsa::Archive a = archive();
  for (Model model : {Model::Wall, Model::Pillar, Model::Barrel, Model::Crate, Model::Statue, Model::Rock}) {
    nif::Model m = nif::build_model(read_model(a, model));
    for (const nif::Shape& s : m.shapes) {
      double volume = 0;
      for (size_t t = 0; t + 2 < s.indices.size(); t += 3) {
        nif::Vec3 p = s.positions[s.indices[t]], q = s.positions[s.indices[t + 1]], r = s.positions[s.indices[t + 2]];
        volume += nif::dot(p, nif::cross(q, r)) / 6.0;
      }
      EXPECT_GT(volume, 0) << model_stem(model) << ": " << s.name;
    }
  }
}

TEST(SampleArchive, EveryDdsDecodesWithAFullMipChain) {
  bsa::Archive a = archive();
  for (size_t i = 0; i < kTextureCount; ++i) {
    Tex t = static_cast<Tex>(i);
    SCOPED_TRACE(texture_archive_path(t));
    const bsa::Entry* e = a.find(texture_archive_path(t));
    ASSERT_NE(e, nullptr);
    image::DdsFile dds = image::parse_dds(a.bytes(*e));
    EXPECT_TRUE(dds.warnings.empty());
    EXPECT_GE(dds.width(), 64u);
    EXPECT_LE(dds.width(), 256u);
    EXPECT_EQ(dds.level_count(), image::full_chain_length(dds.width(), dds.height()));
    EXPECT_EQ(dds.layout.name, texture_has_alpha(t) ? "DXT5" : "DXT1");
    image::MipChain chain = image::decode_face(dds, 0);
    ASSERT_EQ(chain.size(), dds.level_count());
    EXPECT_EQ(chain.levels.back().width, 1u);
    EXPECT_EQ(chain.levels.back().height, 1u);
    if (!texture_has_alpha(t)) {
      EXPECT_FALSE(chain.top().has_alpha());
    }
  }
}

TEST(SampleArchive, RugFringeIsCutOutAndBannerAlphaIsSmooth) {
  bsa::Archive a = archive();
  auto top = [&](Tex t) { return image::read_dds(a.bytes(*a.find(texture_archive_path(t)))).levels.front(); };
  image::Image rug = top(Tex::Rug);
  size_t clear = 0, solid = 0, between = 0;
  for (uint32_t y = 0; y < rug.height; ++y)
    for (uint32_t x = 0; x < rug.width; ++x) {
      uint8_t alpha = rug.at(x, y)[3];
      bool fringe = y < 16 || y >= rug.height - 16;
      if (!fringe) {
        ASSERT_EQ(alpha, 255) << x << "," << y;
        continue;
      }
      (alpha == 0 ? clear : alpha == 255 ? solid : between) += 1;
    }
  EXPECT_GT(clear, 0u);
  EXPECT_GT(solid, 0u);
  EXPECT_EQ(between, 0u);

  image::Image banner = top(Tex::Banner);
  std::set<uint8_t> levels;
  for (uint32_t y = 0; y < banner.height; ++y)
    for (uint32_t x = 0; x < banner.width; ++x) levels.insert(banner.at(x, y)[3]);
  EXPECT_TRUE(levels.count(0));
  EXPECT_GT(levels.size(), 8u) << "a smooth ramp, not a cut-out";
}

TEST(SampleTextures, RepeatingTexturesTileAcrossTheirEdges) {
  // The step across the wrap (last column to first, last row to first) is
  // no bigger than the biggest step between neighbouring lines inside, so
  // no seam shows where the texture repeats.
  for (Tex t : {Tex::Stone, Tex::Plaster, Tex::Wood, Tex::Metal, Tex::Floor, Tex::Grass, Tex::Dirt, Tex::Rock,
                Tex::Sand, Tex::Leaves, Tex::Marble}) {
    image::Image img = paint_texture(t);
    auto column_step = [&](uint32_t a, uint32_t b) {
      double d = 0;
      for (uint32_t y = 0; y < img.height; ++y)
        for (int c = 0; c < 3; ++c) d += std::abs(img.at(a, y)[c] - img.at(b, y)[c]);
      return d / img.height;
    };
    auto row_step = [&](uint32_t a, uint32_t b) {
      double d = 0;
      for (uint32_t x = 0; x < img.width; ++x)
        for (int c = 0; c < 3; ++c) d += std::abs(img.at(x, a)[c] - img.at(x, b)[c]);
      return d / img.width;
    };
    double max_col = 0, max_row = 0;
    for (uint32_t x = 1; x < img.width; ++x) max_col = std::max(max_col, column_step(x - 1, x));
    for (uint32_t y = 1; y < img.height; ++y) max_row = std::max(max_row, row_step(y - 1, y));
    EXPECT_LE(column_step(img.width - 1, 0), 1.25 * max_col + 2) << texture_stem(t);
    EXPECT_LE(row_step(img.height - 1, 0), 1.25 * max_row + 2) << texture_stem(t);
  }
}

}  // namespace
}  // namespace lx::sample
