// The poses the model view applies (pose.h): a morphing shape at its base
// shape, an NiUVController's transform at a given time.
#include "formats/nif/pose.h"

#include <gtest/gtest.h>

#include "formats/nif/blocks.h"
#include "formats/nif/builder.h"
#include "formats/nif/file.h"
#include "formats/nif/model.h"

namespace lx::nif {
namespace {

Mesh triangle() {
  Mesh m;
  m.positions = {{0, 0, 0}, {10, 0, 0}, {0, 10, 0}};
  m.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  m.uv_sets = {{{0, 0}, {1, 0}, {0, 1}}};
  m.triangles = {{0, 1, 2}};
  return m;
}

template <class T>
T& block(Builder& b, Ref<T> r) {
  return static_cast<T&>(*b.file().blocks[static_cast<size_t>(r.index)]);
}

void expect_near(Vec3 a, Vec3 b) {
  EXPECT_NEAR(a.x, b.x, 1e-4f);
  EXPECT_NEAR(a.y, b.y, 1e-4f);
  EXPECT_NEAR(a.z, b.z, 1e-4f);
}

TEST(Pose, AMorphingShapeShowsItsBaseShape) {
  Builder b;
  Ref<NiTriShape> shape = b.add_shape(b.root(), "Face", triangle());
  auto md = std::make_unique<NiMorphData>();
  md->num_vertices = 3;
  md->morphs.resize(2);
  md->morphs[0].vectors = {{1, 1, 1}, {11, 1, 1}, {1, 11, 1}};
  md->morphs[1].vectors = {{0, 0, 5}, {0, 0, 5}, {0, 0, 5}};
  Ref<NiMorphData> mref = b.file().add(std::move(md));
  auto c = std::make_unique<NiGeomMorpherController>();
  c->data = mref;
  c->target = Ptr<NiObjectNET>(shape.index);
  block(b, shape).controller = Ref<NiTimeController>(b.file().add(std::move(c)).index);
  Model m = build_model(b.file());
  ASSERT_EQ(m.shapes.size(), 1u);
  expect_near(m.shapes[0].positions[1], {11, 1, 1});

  // A base shape of the wrong length leaves the stored vertices.
  block(b, Ref<NiMorphData>(mref.index)).morphs[0].vectors.pop_back();
  expect_near(build_model(b.file()).shapes[0].positions[1], {10, 0, 0});
}

TEST(Pose, UvControllerOffsetsAndTilesAtTheGivenTime) {
  Builder b;
  Ref<NiTriShape> shape = b.add_shape(b.root(), "Water", triangle());
  auto uv = std::make_unique<NiUVData>();
  auto key = [](float t, float v) {
    Key<float> k;
    k.time = t;
    k.value = v;
    return k;
  };
  uv->groups[0].keys = {key(0, 0), key(2, 1)};  // u offset 0 -> 1 over 2 s
  uv->groups[3].keys = {key(0, 2)};             // v tiling 2
  Ref<NiUVData> uref = b.file().add(std::move(uv));
  auto c = std::make_unique<NiUVController>();
  c->data = uref;
  c->start_time = 0;
  c->stop_time = 2;
  c->target = Ptr<NiObjectNET>(shape.index);
  block(b, shape).controller = Ref<NiTimeController>(b.file().add(std::move(c)).index);

  Model m0 = build_model(b.file(), 0), m1 = build_model(b.file(), 1), m3 = build_model(b.file(), 3);
  const auto& at0 = m0.shapes[0].uv_sets[0];
  EXPECT_FLOAT_EQ(at0[1].u, 1.0f);
  EXPECT_FLOAT_EQ(at0[2].v, 2.0f);
  const auto& at1 = m1.shapes[0].uv_sets[0];
  EXPECT_FLOAT_EQ(at1[0].u, 0.5f);
  EXPECT_FLOAT_EQ(at1[1].u, 1.5f);
  // Past the stop time the controller cycles (flags 0): 3 s is 1 s again.
  EXPECT_FLOAT_EQ(m3.shapes[0].uv_sets[0][0].u, 0.5f);
}

}  // namespace
}  // namespace lx::nif
