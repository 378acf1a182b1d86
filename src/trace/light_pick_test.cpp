// TraceOptions::light_pick One (direct.cpp's pick_lights): a few shadow rays
// to lights drawn by their unshadowed light, against Every light's rays.
#include <gtest/gtest.h>

#include <cmath>

#include "trace/test_scenes.h"
#include "trace/trace.h"

namespace lx::trace {
namespace {

using namespace testing;

TraceOptions options(Shadows sh, AreaMode mode, LightPick pick, int light_samples) {
  TraceOptions o = small(48, 27);
  o.shadows = sh;
  o.area_mode = mode;
  o.light_pick = pick;
  o.light_samples = light_samples;
  o.clamp_lighting = false;  // a clamped noisy estimate would not have the same mean
  o.threads = 2;
  return o;
}

struct Stats {
  double mean = 0, rmse = 0, max_rel = 0;
};

Stats against(const TraceResult& got, const TraceResult& want) {
  Stats s;
  double sum = 0, sq = 0, ref = 0;
  size_t n = 0;
  for (size_t i = 0; i < want.color.rgba.size(); i += 4)
    for (int c = 0; c < 3; ++c) {
      double a = got.color.rgba[i + c], b = want.color.rgba[i + c];
      sum += a;
      ref += b;
      sq += (a - b) * (a - b);
      s.max_rel = std::max(s.max_rel, std::abs(a - b) / std::max(b, 1e-3));
      ++n;
    }
  s.mean = sum / ref;
  s.rmse = std::sqrt(sq / n) / (ref / n);
  return s;
}

// The room with blobs under four lights: shadows, penumbrae, and points that
// some lights reach and others do not. One converges to Every's picture in
// each estimator, with a quarter of the rays per light sample.
TEST(LightPick, OneHasEveryLightsMean) {
  scene::Scene s = room_scene(3, 16, 4);
  Tracer t(s, {});
  for (auto [sh, mode] : {std::pair{Shadows::Soft, AreaMode::SoftShadow}, std::pair{Shadows::Soft, AreaMode::Area},
                          std::pair{Shadows::Hard, AreaMode::SoftShadow}}) {
    SCOPED_TRACE(std::string(shadows_name(sh)) + " " + std::string(area_mode_name(mode)));
    TraceResult every = t.render(s.camera, options(sh, mode, LightPick::Every, 256));
    TraceResult one = t.render(s.camera, options(sh, mode, LightPick::One, 1024));
    Stats st = against(one, every);
    EXPECT_NEAR(st.mean, 1.0, 0.005);
    EXPECT_LT(st.rmse, 0.03);
    // One casts at most light_samples rays a shading point, Every up to that for each light.
    TraceResult one1 = t.render(s.camera, options(sh, mode, LightPick::One, 1));
    TraceResult every1 = t.render(s.camera, options(sh, mode, LightPick::Every, 1));
    EXPECT_LE(one1.stats.shadow_rays, one1.stats.primary_rays);
    EXPECT_GT(every1.stats.shadow_rays, 2 * one1.stats.shadow_rays);
    // And few samples are noisy but unbiased: the image mean holds.
    EXPECT_NEAR(against(one1, every).mean, 1.0, 0.05);
  }
}

// Where nothing stands between a point and any light, SoftShadow and Hard
// give Every's sum exactly at one ray a sample: the lights have one colour,
// so each light's term over its probability is the sum of all terms.
TEST(LightPick, UnshadowedPointsGetTheSumWithoutNoise) {
  scene::Scene s = room_scene(0, 8, 4);
  Tracer t(s, {});
  for (Shadows sh : {Shadows::Soft, Shadows::Hard}) {
    SCOPED_TRACE(shadows_name(sh));
    TraceResult every = t.render(s.camera, options(sh, AreaMode::SoftShadow, LightPick::Every, 1));
    TraceResult one = t.render(s.camera, options(sh, AreaMode::SoftShadow, LightPick::One, 1));
    Stats st = against(one, every);
    EXPECT_LT(st.max_rel, 1e-4);
    EXPECT_LT(one.stats.shadow_rays, every.stats.shadow_rays);
  }
}

}  // namespace
}  // namespace lx::trace
