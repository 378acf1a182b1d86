// Keyframe evaluation against the eval_* reference files: in each, the
// second NiKeyframeData is the first with a key inserted at t = 2, so the
// first evaluated at 2 must give that key (and the values the realdata
// README lists).
#include <gtest/gtest.h>

#include <cmath>

#include "formats/nif/blocks.h"
#include "formats/nif/file.h"
#include "formats/nif/keyframe_eval.h"
#include "formats/nif/nif_test_util.h"

namespace lx::nif {
namespace {

Key<float> key(float time, float value) {
  Key<float> k;
  k.time = time;
  k.value = value;
  return k;
}

struct EvalFiles {
  File file;
  const NiKeyframeData* first = nullptr;
  const NiKeyframeData* second = nullptr;
};

EvalFiles load_eval(const std::filesystem::path& rd, const std::string& name) {
  EvalFiles e;
  MappedFile mf = MappedFile::open(rd / "nif" / "greatness7_tes3" / name);
  e.file = File::read(mf.bytes());
  auto data = e.file.all<NiKeyframeData>();
  EXPECT_EQ(data.size(), 2u);
  if (data.size() >= 2) {
    e.first = data[0];
    e.second = data[1];
  }
  return e;
}

template <class K>
const K& key_at(const std::vector<K>& keys, float t) {
  for (const K& k : keys)
    if (k.time == t) return k;
  ADD_FAILURE() << "no key at " << t;
  return keys.front();
}

void expect_vec(Vec3 got, Vec3 want, float tol) {
  EXPECT_NEAR(got.x, want.x, tol);
  EXPECT_NEAR(got.y, want.y, tol);
  EXPECT_NEAR(got.z, want.z, tol);
}
void expect_quat(Quat got, Quat want, float tol) {
  EXPECT_NEAR(got.w, want.w, tol);
  EXPECT_NEAR(got.x, want.x, tol);
  EXPECT_NEAR(got.y, want.y, tol);
  EXPECT_NEAR(got.z, want.z, tol);
}

struct PosCase {
  const char* file;
  uint32_t type;
  Vec3 want;
};
class NifKeyframePosition : public ::testing::TestWithParam<PosCase> {};
TEST_P(NifKeyframePosition, InsertedKeyMatches) {
  LX_REQUIRE_REALDATA(rd);
  auto e = load_eval(rd, GetParam().file);
  ASSERT_NE(e.first, nullptr);
  EXPECT_EQ(e.first->translations.type, GetParam().type);
  auto v = evaluate(e.first->translations, 2.0f);
  ASSERT_TRUE(v.has_value());
  expect_vec(*v, GetParam().want, 1e-4f);
  expect_vec(*v, key_at(e.second->translations.keys, 2.0f).value, 1e-4f);
  // Keys themselves come back exactly, and the ends clamp.
  for (const auto& k : e.first->translations.keys) expect_vec(*evaluate(e.first->translations, k.time), k.value, 1e-5f);
  expect_vec(*evaluate(e.first->translations, -5.0f), e.first->translations.keys.front().value, 0);
  expect_vec(*evaluate(e.first->translations, 99.0f), e.first->translations.keys.back().value, 0);
}
INSTANTIATE_TEST_SUITE_P(Eval, NifKeyframePosition,
                         ::testing::Values(PosCase{"eval_pos_lin.nif", kLinearKey, {5, 40, 40}},
                                           PosCase{"eval_pos_bez.nif", kQuadraticKey, {4.625f, 39.625f, 39.625f}},
                                           PosCase{"eval_pos_tcb.nif", kTcbKey, {5.6533f, 45.2267f, 45.2267f}}));

struct ScaleCase {
  const char* file;
  uint32_t type;
  float want;
};
class NifKeyframeScale : public ::testing::TestWithParam<ScaleCase> {};
TEST_P(NifKeyframeScale, InsertedKeyMatches) {
  LX_REQUIRE_REALDATA(rd);
  auto e = load_eval(rd, GetParam().file);
  ASSERT_NE(e.first, nullptr);
  EXPECT_EQ(e.first->scales.type, GetParam().type);
  auto v = evaluate(e.first->scales, 2.0f);
  ASSERT_TRUE(v.has_value());
  EXPECT_NEAR(*v, GetParam().want, 1e-4f);
  EXPECT_NEAR(*v, key_at(e.second->scales.keys, 2.0f).value, 1e-5f);
}
INSTANTIATE_TEST_SUITE_P(Eval, NifKeyframeScale,
                         ::testing::Values(ScaleCase{"eval_sca_lin.nif", kLinearKey, 1.075f},
                                           ScaleCase{"eval_sca_bez.nif", kQuadraticKey, 1.075f},
                                           ScaleCase{"eval_sca_tcb.nif", kTcbKey, 1.0875f}));

struct RotCase {
  const char* file;
  uint32_t type;
  Quat want;
};
class NifKeyframeRotation : public ::testing::TestWithParam<RotCase> {};
TEST_P(NifKeyframeRotation, InsertedKeyMatches) {
  LX_REQUIRE_REALDATA(rd);
  auto e = load_eval(rd, GetParam().file);
  ASSERT_NE(e.first, nullptr);
  EXPECT_EQ(e.first->rotation_type, GetParam().type);
  auto q = evaluate_rotation(*e.first, 2.0f);
  ASSERT_TRUE(q.has_value());
  expect_quat(*q, GetParam().want, 1e-5f);
  expect_quat(*q, key_at(e.second->rotation_keys, 2.0f).value, 1e-5f);
  // The whole pose: only rotation keys in these files.
  Pose p = evaluate(*e.first, 2.0f);
  EXPECT_TRUE(p.rotation.has_value());
  EXPECT_FALSE(p.translation.has_value());
  EXPECT_FALSE(p.scale.has_value());
}
INSTANTIATE_TEST_SUITE_P(
    Eval, NifKeyframeRotation,
    ::testing::Values(RotCase{"eval_rot_lin.nif", kLinearKey, {0.32790f, -0.75071f, -0.12828f, 0.55841f}},
                      RotCase{"eval_rot_bez.nif", kQuadraticKey, {0.32531f, -0.76654f, -0.15549f, 0.53086f}},
                      RotCase{"eval_rot_tcb.nif", kTcbKey, {0.13376f, -0.02040f, 0.99049f, -0.02040f}}));

TEST(NifKeyframe, FastSlerpStaysCloseToExactSlerp) {
  Quat a = axis_angle({0, 0, 1}, 0.0f), b = axis_angle({0, 0, 1}, 1.5f);
  for (float t = 0; t <= 1.0f; t += 0.125f) {
    Quat f = slerp(a, b, t), x = slerp_exact(a, b, t);
    EXPECT_NEAR(f.w, x.w, 2e-3f);
    EXPECT_NEAR(f.z, x.z, 2e-3f);
  }
  Quat end = slerp(a, b, 1.0f);
  EXPECT_NEAR(end.w, b.w, 1e-3f);
  EXPECT_NEAR(end.z, b.z, 1e-3f);
}

TEST(NifKeyframe, XyzRotationComposesAxesInOrder) {
  NiKeyframeData d;
  d.rotation_type = kXyzRotationKey;
  d.xyz_count = 1;
  float half_pi = 1.5707964f;
  d.xyz_rotations[0].keys = {key(0, half_pi)};  // X by 90°
  d.xyz_rotations[2].keys = {key(0, half_pi)};  // then Z by 90°
  auto q = evaluate_rotation(d, 0.0f);
  ASSERT_TRUE(q.has_value());
  // y -> (X) z -> (Z) z;   z -> (X) -y -> (Z) x
  Vec3 y = to_matrix(*q) * Vec3{0, 1, 0};
  Vec3 z = to_matrix(*q) * Vec3{0, 0, 1};
  expect_vec(y, {0, 0, 1}, 1e-5f);
  expect_vec(z, {1, 0, 0}, 1e-5f);
}

TEST(NifKeyframe, ConstantKeysStep) {
  KeyGroup<float> g;
  g.type = kConstantKey;
  g.keys = {key(0, 1), key(1, 5)};
  EXPECT_EQ(*evaluate(g, 0.5f), 1.0f);
  EXPECT_EQ(*evaluate(g, 1.0f), 5.0f);
  EXPECT_FALSE(evaluate(KeyGroup<float>{}, 0.0f).has_value());
}

}  // namespace
}  // namespace lx::nif
