// The model view: transforms down the tree, inherited properties, what is
// skipped, strips, and a textured box written from scratch that reads back
// the same.
#include <gtest/gtest.h>

#include <cmath>

#include "formats/nif/builder.h"
#include "formats/nif/model.h"
#include "formats/nif/nif_test_util.h"

namespace lx::nif {
namespace {

void expect_vec(Vec3 got, Vec3 want, float tol = 1e-4f) {
  EXPECT_NEAR(got.x, want.x, tol);
  EXPECT_NEAR(got.y, want.y, tol);
  EXPECT_NEAR(got.z, want.z, tol);
}

Transform make_transform(Vec3 t, Quat r, float s) { return {to_matrix(r), t, s}; }

// Written, then read back: what a renderer would get from the file.
Model round_trip(const Builder& b, File* keep = nullptr) {
  std::vector<uint8_t> bytes = b.write();
  File f = File::read(bytes);
  EXPECT_EQ(f.write(), bytes);
  Model m = build_model(f);
  if (keep) *keep = std::move(f);
  return m;
}

TEST(NifModel, TexturedBoxFromScratchReadsBack) {
  Builder b;
  Transform node_t = make_transform({10, 0, 0}, axis_angle({0, 0, 1}, 1.5707964f), 2);
  auto crate = b.add_node(b.root(), "Crate", node_t);
  Mesh mesh = make_box({1, 2, 3});
  auto box = b.add_shape(crate, "Box", mesh);
  b.add_texturing(box, TexturingSpec{}
                           .base({"tx_crate.dds", TexDesc::kClampWrap, TexDesc::kBilinear, 0})
                           .glow({"tx_crate_glow.dds"}));
  MaterialSpec mat;
  mat.diffuse = {0.5f, 0.25f, 1};
  mat.emissive = {0.1f, 0.2f, 0.3f};
  mat.alpha = 0.75f;
  b.add_material(box, mat);
  AlphaSpec alpha;
  alpha.test = true;
  alpha.threshold = 128;
  b.add_alpha(box, alpha);

  File f;
  Model m = round_trip(b, &f);
  ASSERT_EQ(m.shapes.size(), 1u);
  const Shape& s = m.shapes[0];
  EXPECT_EQ(s.name, "Box");
  EXPECT_EQ(s.type, "NiTriShape");
  ASSERT_EQ(s.positions.size(), 24u);
  for (size_t i = 0; i < 24; ++i) expect_vec(s.positions[i], mesh.positions[i], 0);
  ASSERT_EQ(s.normals.size(), 24u);
  ASSERT_EQ(s.uv_sets.size(), 1u);
  ASSERT_EQ(s.triangle_count(), 12u);
  for (size_t t = 0; t < 12; ++t) {
    EXPECT_EQ(s.indices[3 * t], mesh.triangles[t].a);
    EXPECT_EQ(s.indices[3 * t + 1], mesh.triangles[t].b);
    EXPECT_EQ(s.indices[3 * t + 2], mesh.triangles[t].c);
  }
  // Every face's winding agrees with its stored normal (outward, CCW).
  for (size_t t = 0; t < 12; ++t) {
    Vec3 a = s.positions[s.indices[3 * t]], b2 = s.positions[s.indices[3 * t + 1]], c = s.positions[s.indices[3 * t + 2]];
    EXPECT_GT(dot(cross(b2 - a, c - a), s.normals[s.indices[3 * t]]), 0);
  }
  // The corner (1, 2, 3) turned 90° about Z, doubled, moved 10 along X.
  expect_vec(s.world.apply({1, 2, 3}), {10 - 4, 2, 6});

  const auto& tex = s.state.texturing;
  ASSERT_TRUE(tex.present);
  EXPECT_EQ(tex.base().file, "tx_crate.dds");
  EXPECT_EQ(tex.base().clamp_mode, TexDesc::kClampWrap);
  EXPECT_FALSE(tex.base().wrap_s());
  EXPECT_TRUE(tex.base().wrap_t());
  EXPECT_EQ(tex.base().filter_mode, TexDesc::kBilinear);
  EXPECT_EQ(tex.glow().file, "tx_crate_glow.dds");
  EXPECT_FALSE(tex.maps[Texturing::kDark].present);

  ASSERT_TRUE(s.state.material.present);
  EXPECT_FLOAT_EQ(s.state.material.diffuse.g, 0.25f);
  EXPECT_FLOAT_EQ(s.state.material.emissive.b, 0.3f);
  EXPECT_FLOAT_EQ(s.state.material.alpha, 0.75f);

  ASSERT_TRUE(s.state.alpha.present);
  EXPECT_TRUE(s.state.alpha.blend);
  EXPECT_EQ(s.state.alpha.source_factor, NiAlphaProperty::kSrcAlpha);
  EXPECT_EQ(s.state.alpha.destination_factor, NiAlphaProperty::kInvSrcAlpha);
  EXPECT_TRUE(s.state.alpha.test);
  EXPECT_EQ(s.state.alpha.test_function, NiAlphaProperty::kGreater);
  EXPECT_EQ(s.state.alpha.threshold, 128);
  EXPECT_FALSE(s.state.alpha.no_sort);

  // The file itself: a root, a node, shape + data, 3 properties, 2 sources.
  EXPECT_EQ(f.size(), 9u);
  EXPECT_EQ(f.roots, std::vector<int32_t>{0});
  auto* data = f.get<NiTriShapeData>(Ref<NiTriShapeData>(f.get(box)->data.index));
  ASSERT_NE(data, nullptr);
  EXPECT_EQ(data->num_triangle_points, 36u);
  EXPECT_GT(data->bound.radius, 3.7f);
}

TEST(NifModel, TransformsAccumulateDownTheTree) {
  Builder b("Bip01");  // a root named Bip01 keeps its transform
  b.file().get_mut(b.root())->translation = {0, 0, 100};
  Transform t1 = make_transform({1, 2, 3}, axis_angle({0, 0, 1}, 0.5f), 1.5f);
  Transform t2 = make_transform({-4, 0, 2}, axis_angle({1, 0, 0}, -1.0f), 0.5f);
  Transform t3 = make_transform({0, 7, 0}, axis_angle({0, 1, 0}, 2.0f), 3);
  auto n1 = b.add_node(b.root(), "a", t1);
  auto n2 = b.add_node(n1, "b", t2);
  b.add_shape(n2, "deep", make_box({1, 1, 1}), t3);
  Model m = round_trip(b);
  ASSERT_EQ(m.shapes.size(), 1u);
  Vec3 p{0.3f, -0.7f, 1.1f};
  // p' = T + s·(R·p) applied from the shape up to the root.
  Vec3 want = t3.translation + t3.scale * (t3.rotation * p);
  want = t2.translation + t2.scale * (t2.rotation * want);
  want = t1.translation + t1.scale * (t1.rotation * want);
  want = want + Vec3{0, 0, 100};
  expect_vec(m.shapes[0].world.apply(p), want);
}

TEST(NifModel, RootTransformIsResetUnlessBip01) {
  Builder b("Scene Root");
  b.file().get_mut(b.root())->translation = {0, 0, 100};
  b.file().get_mut(b.root())->scale = 4;
  b.add_shape(b.root(), "s", make_box({1, 1, 1}));
  Model m = round_trip(b);
  ASSERT_EQ(m.shapes.size(), 1u);
  expect_vec(m.shapes[0].world.apply({1, 1, 1}), {1, 1, 1});
}

TEST(NifModel, PropertiesInheritAndLowerOnesOverride) {
  Builder b;
  MaterialSpec red, blue;
  red.diffuse = {1, 0, 0};
  blue.diffuse = {0, 0, 1};
  b.add_material(b.root(), red);
  b.add_texture(b.root(), "tx_root.dds");
  auto inner = b.add_node(b.root(), "inner");
  b.add_material(inner, blue);
  b.add_two_sided(inner);
  b.add_shape(inner, "under inner", make_box({1, 1, 1}));
  b.add_shape(b.root(), "under root", make_box({1, 1, 1}));
  Model m = round_trip(b);
  ASSERT_EQ(m.shapes.size(), 2u);
  const Shape& a = m.shapes[0];
  const Shape& r = m.shapes[1];
  EXPECT_EQ(a.name, "under inner");
  EXPECT_FLOAT_EQ(a.state.material.diffuse.b, 1);
  EXPECT_TRUE(a.state.two_sided());
  EXPECT_EQ(a.state.texturing.base().file, "tx_root.dds");
  EXPECT_FLOAT_EQ(r.state.material.diffuse.r, 1);
  EXPECT_FALSE(r.state.two_sided());
  EXPECT_EQ(r.state.texturing.base().file, "tx_root.dds");
}

TEST(NifModel, HiddenCollisionShadowAndMarkersAreLeftOut) {
  Builder b;
  b.add_string(b.root(), "MRK");
  auto hidden = b.add_node(b.root(), "hidden");
  b.file().get_mut(hidden)->flags = NiAVObject::kHidden;
  b.add_shape(hidden, "in hidden", make_box({1, 1, 1}));
  b.add_shape(b.root(), "Shadow blob", make_box({1, 1, 1}));
  b.add_shape(b.root(), "Tri Shadow 01", make_box({1, 1, 1}));
  b.add_shape(b.root(), "Tri EditorMarker", make_box({1, 1, 1}));
  b.add_shape(b.root(), "kept", make_box({1, 1, 1}));
  // A RootCollisionNode in place of a plain node.
  auto coll = std::make_unique<RootCollisionNode>();
  coll->name = "collision";
  Ref<RootCollisionNode> cref = b.file().add(std::move(coll));
  b.file().get_mut(b.root())->children.push_back(cref);
  b.add_shape(Ref<NiNode>(cref.index), "in collision", make_box({1, 1, 1}));
  Model m = round_trip(b);
  ASSERT_EQ(m.shapes.size(), 1u);
  EXPECT_EQ(m.shapes[0].name, "kept");
  EXPECT_TRUE(m.editor_markers_hidden);

  // Without MRK the editor marker is drawn.
  Builder c;
  c.add_shape(c.root(), "Tri EditorMarker", make_box({1, 1, 1}));
  EXPECT_EQ(round_trip(c).shapes.size(), 1u);
}

TEST(NifModel, SwitchNodeShowsItsActiveChildOnly) {
  Builder b;
  auto sw = std::make_unique<NiSwitchNode>();
  sw->index = 1;
  Ref<NiSwitchNode> sref = b.file().add(std::move(sw));
  b.file().get_mut(b.root())->children.push_back(sref);
  Ref<NiNode> s(sref.index);
  b.add_shape(s, "off", make_box({1, 1, 1}));
  b.add_shape(s, "on", make_box({1, 1, 1}));
  Model m = round_trip(b);
  ASSERT_EQ(m.shapes.size(), 1u);
  EXPECT_EQ(m.shapes[0].name, "on");
}

TEST(NifModel, StripsBecomeTrianglesWithAlternatingWinding) {
  NiTriStripsData d;
  d.strips = {{0, 1, 2, 3, 3, 4}, {5, 6}};
  auto t = d.triangulate();
  ASSERT_EQ(t.size(), 2u);  // (2,3,3) and (3,4,3) are degenerate; a 2-index strip has none
  EXPECT_EQ(t[0].a, 0);
  EXPECT_EQ(t[0].b, 1);
  EXPECT_EQ(t[0].c, 2);
  EXPECT_EQ(t[1].a, 1);
  EXPECT_EQ(t[1].b, 3);
  EXPECT_EQ(t[1].c, 2);
}

// Every triangle faces the way its vertices' normals point.
void expect_outward(const Mesh& m) {
  for (const Triangle& t : m.triangles) {
    Vec3 a = m.positions[t.a], b = m.positions[t.b], c = m.positions[t.c];
    Vec3 n = m.normals[t.a] + m.normals[t.b] + m.normals[t.c];
    EXPECT_GT(dot(cross(b - a, c - a), n), 0) << t.a << " " << t.b << " " << t.c;
  }
}

TEST(NifModel, GeneratedMeshesFaceOutwards) {
  Mesh box = make_box({2, 3, 4});
  EXPECT_EQ(box.positions.size(), 24u);
  EXPECT_EQ(box.triangles.size(), 12u);
  expect_outward(box);
  Mesh cyl = make_cylinder(5, 20, 12);
  EXPECT_EQ(cyl.positions.size(), 2u * 13 + 2 * 14);
  EXPECT_EQ(cyl.triangles.size(), 4u * 12);
  expect_outward(cyl);
  for (const Vec3& p : cyl.positions) {
    EXPECT_LE(std::hypot(p.x, p.y), 5.0001f);
    EXPECT_TRUE(p.z == 0 || p.z == 20);
  }
  EXPECT_THROW(make_cylinder(1, 1, 2), FormatError);
}

TEST(NifModel, BuilderRefusesInconsistentMeshes) {
  Builder b;
  Mesh m = make_box({1, 1, 1});
  m.normals.pop_back();
  EXPECT_THROW(b.add_shape(b.root(), "bad", m), FormatError);
  Mesh t = make_box({1, 1, 1});
  t.triangles.push_back({0, 1, 99});
  EXPECT_THROW(b.add_shape(b.root(), "bad", t), FormatError);
}

// Blocks below a hidden object or a RootCollisionNode, found by a plain
// recursive walk independent of the model view's.
void collect_excluded(const File& f, int32_t index, bool excluded, std::vector<bool>& out) {
  const auto* o = dynamic_cast<const NiAVObject*>(f.block(index));
  if (!o) return;
  excluded = excluded || o->hidden() || dynamic_cast<const RootCollisionNode*>(o);
  if (excluded) out[static_cast<size_t>(index)] = true;
  if (const auto* n = dynamic_cast<const NiNode*>(o))
    for (const auto& c : n->children) collect_excluded(f, c.index, excluded, out);
}

TEST(NifModel, RealdataModelsHaveConsistentShapes) {
  LX_REQUIRE_REALDATA(rd);
  size_t shapes = 0, with_texture = 0, strips = 0;
  for (const auto& rel : lx::nif::test::realdata_nifs(rd)) {
    SCOPED_TRACE(rel);
    MappedFile mf = MappedFile::open(rd / "nif" / rel);
    File f = File::read(mf.bytes());
    Model m = build_model(f);
    EXPECT_EQ(m.dropped_triangles, 0u);
    std::vector<bool> excluded(f.size(), false);
    for (int32_t r : f.roots) collect_excluded(f, r, false, excluded);
    for (const Shape& s : m.shapes) {
      EXPECT_FALSE(excluded[static_cast<size_t>(s.block)]) << s.name;
      ++shapes;
      if (s.type == "NiTriStrips") ++strips;
      if (!s.state.texturing.base().file.empty()) ++with_texture;
      for (uint32_t i : s.indices) ASSERT_LT(i, s.positions.size());
      if (!s.normals.empty()) {
        EXPECT_EQ(s.normals.size(), s.positions.size());
      }
      for (const auto& uv : s.uv_sets) EXPECT_EQ(uv.size(), s.positions.size());
      const auto* data = dynamic_cast<const NiTriBasedGeomData*>(f.block(s.data_block));
      ASSERT_NE(data, nullptr);
      EXPECT_EQ(s.positions.size(), data->num_vertices);
      if (auto* ts = dynamic_cast<const NiTriShapeData*>(data)) {
        EXPECT_EQ(s.triangle_count(), ts->num_triangles);
      }
    }
  }
  EXPECT_GT(shapes, 20u);
  EXPECT_GT(with_texture, 0u);
  EXPECT_EQ(strips, 1u);  // all_types.nif's "strips"
}

}  // namespace
}  // namespace lx::nif
