#include "trace/light_sum.h"

#include <gtest/gtest.h>

#include <cstring>

#include "trace/sampler.h"

namespace lx::trace {
namespace {

uint32_t bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}

// The block evaluation must give what the scalar loop over light_term gives,
// to the last bit, for every attenuation, list length and light placement:
// in reach and beyond it, above and below the horizon, negative lights, a
// light exactly at the point, radii below the 16-unit minimum.
TEST(LightTable, SumIsTheScalarSumBitForBit) {
  int checked = 0, lit_terms = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    uint64_t h = mix64(static_cast<uint64_t>(trial) * 977 + 1);
    auto f = [&](int k) {  // [0, 1) from a fresh hash per draw
      return static_cast<float>(mix64(h + static_cast<uint64_t>(k)) >> 40) / 16777216.0f;
    };
    std::vector<scene::PointLight> lights(1 + trial % 13);
    glm::vec3 p(f(0) * 2000 - 1000, f(1) * 2000 - 1000, f(2) * 500);
    for (size_t i = 0; i < lights.size(); ++i) {
      scene::PointLight& l = lights[i];
      int k = 10 + static_cast<int>(i) * 8;
      l.radius = f(k) < 0.1f ? 5.0f : 20.0f + 600.0f * f(k + 1);
      l.position = p + glm::vec3(f(k + 2) - 0.5f, f(k + 3) - 0.5f, f(k + 4) - 0.5f) * (4.0f * l.radius);
      if (f(k + 5) < 0.05f) l.position = p;
      l.color = {f(k + 6), f(k + 7), 0.8f};
      l.flags.negative = f(k + 5) > 0.9f;
    }
    glm::vec3 n = glm::normalize(glm::vec3(f(3) - 0.5f, f(4) - 0.5f, f(5) + 0.1f));
    scene::SurfaceColors c{glm::vec3(0.2f), {f(6), f(7), 0.5f}, glm::vec3(0.0f), 1.0f};
    glm::vec3 base(0.1f, 0.05f, 0.02f);
    std::vector<int> list;
    for (size_t i = 0; i < lights.size(); ++i)
      if (f(200 + static_cast<int>(i)) < 0.8f) list.push_back(static_cast<int>(i));
    for (scene::Attenuation a : {scene::Attenuation::Vanilla, scene::Attenuation::OpenMW, scene::Attenuation::Physical,
                                 scene::Attenuation::InverseSquare}) {
      glm::vec3 want = base;
      for (int i : list) {
        glm::vec3 t = scene::light_term(lights[i], a, c, lights[i].position, p, n);
        lit_terms += t.x != 0.0f;
        want += t;
      }
      glm::vec3 got = LightTable(lights, a).sum(base, list, p, n, c.diffuse);
      for (int k = 0; k < 3; ++k)
        ASSERT_EQ(bits(got[k]), bits(want[k])) << "trial " << trial << " mode " << scene::attenuation_name(a)
                                               << " channel " << k << ": " << got[k] << " vs " << want[k];
      ++checked;
    }
  }
  EXPECT_EQ(checked, 12000);  // 3000 trials, four modes
  EXPECT_GT(lit_terms, 10000);  // most draws do light the point
}

// Eight points over one list, four (SSE) and eight (AVX, where the CPU has
// it) at a time, each lane against the scalar sum at its point; and the
// same eight in the array form.
TEST(LightTable, LaneSumsAreTheScalarSumBitForBit) {
  int lit_lanes = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    uint64_t h = mix64(static_cast<uint64_t>(trial) * 31 + 5);
    auto f = [&](int k) { return static_cast<float>(mix64(h + static_cast<uint64_t>(k)) >> 40) / 16777216.0f; };
    std::vector<scene::PointLight> lights(1 + trial % 9);
    for (size_t i = 0; i < lights.size(); ++i) {
      scene::PointLight& l = lights[i];
      int k = 100 + static_cast<int>(i) * 8;
      l.radius = f(k) < 0.1f ? 3.0f : 20.0f + 400.0f * f(k + 1);
      l.position = glm::vec3(f(k + 2) - 0.5f, f(k + 3) - 0.5f, f(k + 4)) * 1500.0f;
      l.color = {f(k + 5), f(k + 6), 1.0f};
      l.flags.negative = f(k + 7) > 0.85f;
    }
    std::vector<int> list;
    for (size_t i = 0; i < lights.size(); ++i)
      if (f(300 + static_cast<int>(i)) < 0.75f) list.push_back(static_cast<int>(i));
    constexpr int kLanes = LightTable::kMaxLanes;
    glm::vec3 p[kLanes], n[kLanes], dif[kLanes], base[kLanes], lit[kLanes];
    LightTable::Lanes q;
    for (int j = 0; j < kLanes; ++j) {
      int k = 10 * j;
      // Spread out, or all close together (so that the lanes' sphere is small).
      p[j] = glm::vec3(f(k) - 0.5f, f(k + 1) - 0.5f, f(k + 2) * 0.3f) * (trial % 2 ? 1500.0f : 40.0f);
      if (j == 3 && !lights.empty() && f(k + 3) < 0.2f) p[j] = lights[0].position;  // a light at the point
      n[j] = glm::normalize(glm::vec3(f(k + 4) - 0.5f, f(k + 5) - 0.5f, f(k + 6)));
      dif[j] = {f(k + 7), f(k + 8), 0.5f};
      base[j] = glm::vec3(0.05f * j);
      q.p[j] = &p[j];
      q.n[j] = &n[j];
      q.diffuse[j] = &dif[j];
      q.lit[j] = &lit[j];
    }
    for (int width : {4, 8})
    for (scene::Attenuation a : {scene::Attenuation::Vanilla, scene::Attenuation::OpenMW, scene::Attenuation::Physical,
                                 scene::Attenuation::InverseSquare}) {
      for (int j = 0; j < kLanes; ++j) lit[j] = base[j];
      LightTable(lights, a).sum_lanes(q, list, width);  // the first `width` lanes
      for (int j = 0; j < width; ++j) {
        scene::SurfaceColors sc{glm::vec3(0.0f), dif[j], glm::vec3(0.0f), 1.0f};
        glm::vec3 want = base[j];
        for (int i : list) want += scene::light_term(lights[i], a, sc, lights[i].position, p[j], n[j]);
        lit_lanes += want.x != base[j].x;
        for (int c = 0; c < 3; ++c)
          ASSERT_EQ(bits(lit[j][c]), bits(want[c]))
              << "trial " << trial << " width " << width << " lane " << j << " channel " << c;
      }
      if (width != kLanes) continue;
      // The array form, all eight lanes: the same bits as the lane sums just checked.
      float P[3][kLanes], N[3][kLanes], K[3][kLanes], L[3][kLanes];
      for (int j = 0; j < kLanes; ++j)
        for (int c = 0; c < 3; ++c) {
          P[c][j] = p[j][c];
          N[c][j] = n[j][c];
          K[c][j] = dif[j][c];
          L[c][j] = base[j][c];
        }
      LightTable::Arrays qa{P[0], P[1], P[2], N[0], N[1], N[2], K[0], K[1], K[2], L[0], L[1], L[2]};
      LightTable(lights, a).sum_arrays(qa, list);
      for (int j = 0; j < kLanes; ++j)
        for (int c = 0; c < 3; ++c)
          ASSERT_EQ(bits(L[c][j]), bits(lit[j][c])) << "trial " << trial << " arrays, lane " << j << " channel " << c;
    }
  }
  EXPECT_GT(lit_lanes, 6000);  // the draws do light a good share of the 48,000 lanes checked
  RecordProperty("lane_width", LightTable::lane_width());
}

TEST(LightTable, BlackSurfacesAndEmptyListsAddNothing) {
  std::vector<scene::PointLight> lights(3);
  for (auto& l : lights) {
    l.radius = 500.0f;
    l.color = glm::vec3(1.0f);
  }
  lights[1].position = {0, 0, 100};
  LightTable t(lights, scene::Attenuation::Vanilla);
  glm::vec3 base(0.25f);
  std::vector<int> all = {0, 1, 2};
  EXPECT_EQ(t.sum(base, {}, {0, 0, 0}, {0, 0, 1}, glm::vec3(1.0f)), base);
  EXPECT_EQ(t.sum(base, all, {0, 0, 0}, {0, 0, 1}, glm::vec3(0.0f)), base);
  EXPECT_GT(t.sum(base, all, {0, 0, 0}, {0, 0, 1}, glm::vec3(1.0f)).x, base.x);
}

}  // namespace
}  // namespace lx::trace
