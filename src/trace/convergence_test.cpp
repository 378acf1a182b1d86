// Convergence on the penumbra scene (a soft shadow edge, the case where
// sampling patterns matter most): errors against a high-sample reference.
#include <gtest/gtest.h>

#include <cmath>

#include "trace/test_scenes.h"
#include "trace/trace.h"

namespace lx::trace {
namespace {

using namespace testing;

// 64 x 8 pixels over 32 units: the 16-unit penumbra of an r = 8 light fills
// half the image.
struct Penumbra {
  scene::Scene scene = penumbra_scene(8);
  scene::Camera camera;
  std::unique_ptr<Tracer> tracer;
  std::vector<float> reference;

  Penumbra() {
    camera = scene.camera;
    camera.ortho_height = 32.0f * 8 / 64;
    tracer = std::make_unique<Tracer>(scene, scene::TextureDecoder{});
    reference = render(LightSampling::Cone, SampleSequence::Sobol, 1024, 12345);
  }
  std::vector<float> render(LightSampling m, SampleSequence q, int n, uint64_t seed) const {
    TraceOptions o;
    o.width = 64;
    o.height = 8;
    o.spp = 1;
    o.light_samples = n;
    o.light_sampling = m;
    o.sequence = q;
    o.seed = seed;
    return tracer->render(camera, o).color.rgba;
  }
  double rmse(LightSampling m, SampleSequence q, int n, uint64_t seed = 1) const {
    std::vector<float> img = render(m, q, n, seed);
    double e = 0;
    for (size_t i = 0; i < img.size(); i += 4) e += (img[i] - reference[i]) * (img[i] - reference[i]);
    return std::sqrt(e / (img.size() / 4));
  }
};

const Penumbra& penumbra() {
  static Penumbra p;
  return p;
}

TEST(Convergence, RandomErrorHalvesWhenSamplesQuadruple) {
  const Penumbra& p = penumbra();
  double e4 = p.rmse(LightSampling::Cone, SampleSequence::Random, 4);
  double e16 = p.rmse(LightSampling::Cone, SampleSequence::Random, 16);
  double e64 = p.rmse(LightSampling::Cone, SampleSequence::Random, 64);
  EXPECT_GT(e4, 0.0);
  EXPECT_NEAR(e4 / e16, 2.0, 0.4);
  EXPECT_NEAR(e16 / e64, 2.0, 0.4);
}

TEST(Convergence, SobolConvergesFasterThanRandom) {
  const Penumbra& p = penumbra();
  double s4 = p.rmse(LightSampling::Cone, SampleSequence::Sobol, 4);
  double s64 = p.rmse(LightSampling::Cone, SampleSequence::Sobol, 64);
  double r64 = p.rmse(LightSampling::Cone, SampleSequence::Random, 64);
  // Near N^-0.75 over an edge: 16x the samples cut the error by 8, where
  // random samples manage 4.
  EXPECT_GT(s4 / s64, 5.0);
  EXPECT_LT(s64, 0.6 * r64);
  double o4 = p.rmse(LightSampling::Cone, SampleSequence::SobolOwen, 4);
  double o64 = p.rmse(LightSampling::Cone, SampleSequence::SobolOwen, 64);
  EXPECT_GT(o4 / o64, 5.0);
  EXPECT_LT(o64, 0.6 * r64);
}

TEST(Convergence, ConeSobolAt16BeatsUniformAreaRandomAt64) {
  const Penumbra& p = penumbra();
  double cone = p.rmse(LightSampling::Cone, SampleSequence::Sobol, 16);
  double area = p.rmse(LightSampling::UniformArea, SampleSequence::Random, 64);
  EXPECT_LT(cone, area);
  EXPECT_LT(cone, 0.4 * area);  // by far: uniform area wastes its samples
  // And uniform area converges to the same image.
  double area_many = p.rmse(LightSampling::UniformArea, SampleSequence::Sobol, 1024);
  EXPECT_LT(area_many, 0.5 * area);
}

}  // namespace
}  // namespace lx::trace
