#include <gtest/gtest.h>

#include "raster/program_cache.h"
#include "raster/raster_test_util.h"
#include "raster/resources.h"
#include "raster/shader_builder.h"

namespace lx::raster {

TEST(ShaderCache, OneProgramPerDistinctFeatureKey) {
  auto ctx = Context::headless();  // an empty cache
  scene::Scene s;
  int mesh = test::add_mesh(s, test::quad(50));
  int tex = test::add_texture(s, "textures\\a.dds");
  scene::Material lit;
  scene::Material lit_again = lit;
  lit_again.diffuse = {0.2f, 0.3f, 0.4f};  // colours are uniforms: same key
  scene::Material textured = lit;
  textured.slot(scene::TextureSlot::Base).texture = tex;
  scene::Material unlit = test::unlit({1, 1, 1});
  for (const scene::Material& m : {lit, lit_again, textured, unlit, lit}) test::add_instance(s, mesh, test::add_material(s, m));
  test::MapDecoder dec;
  dec.rgba["textures\\a.dds"] = test::solid_texture(4, 4, {9, 9, 9, 255});
  Renderer r(*ctx, s, dec.fn());
  RasterOptions o = test::small(32, 32);
  r.render(test::top_down(32, 32), o);
  EXPECT_EQ(r.stats().programs_built, 3u);  // lit, lit + base texture, unlit
  EXPECT_EQ(r.stats().programs_cached, 3u);
  r.render(test::top_down(32, 32), o);
  EXPECT_EQ(r.stats().programs_built, 3u);  // all cached
  o.debug_lights = true;                    // a frame feature: three new keys
  r.render(test::top_down(32, 32), o);
  EXPECT_EQ(r.stats().programs_built, 6u);
  o.attenuation = scene::Attenuation::OpenMW;  // the lit ones only: unlit ones use no curve
  r.render(test::top_down(32, 32), o);
  EXPECT_EQ(r.stats().programs_built, 8u);
  // A second renderer on the context builds nothing new.
  Renderer again(*ctx, s, dec.fn());
  again.render(test::top_down(32, 32), o);
  EXPECT_EQ(again.stats().programs_built, 0u);
}

TEST(ShaderCache, KeysPackCanonically) {
  FeatureKey a, b;
  a.textures = b.textures = 1;
  b.uv[3] = 2;  // the UV set of a slot that is not sampled does not count
  EXPECT_EQ(a.bits(), b.bits());
  a.lit = b.lit = false;
  b.attenuation = scene::Attenuation::Physical;  // nor the curve when no light is used
  EXPECT_EQ(a.bits(), b.bits());
  b.uv[0] = 1;
  EXPECT_NE(a.bits(), b.bits());
  EXPECT_EQ(b.describe(), "base:uv1 unlit");
}

// Every piece compiles and links, alone and all together.
TEST(ShaderCache, EveryFeatureCompiles) {
  test::context().make_current();
  ProgramCache& cache = test::context().resources().programs;
  std::vector<FeatureKey> keys;
  FeatureKey plain;
  keys.push_back(plain);
  for (int s = 0; s < kShaderSlots; ++s) {
    FeatureKey k;
    k.textures = uint8_t(1u << s);
    k.uv[s] = uint8_t(s % kMaxUvSets);
    keys.push_back(k);
  }
  for (auto vc : {VertexColors::Emissive, VertexColors::AmbientDiffuse}) {
    FeatureKey k;
    k.vertex_colors = vc;
    keys.push_back(k);
  }
  for (int f = 1; f <= 7; ++f) {
    FeatureKey k;
    k.alpha_test = true;
    k.alpha_func = static_cast<scene::CompareFunc>(f);
    keys.push_back(k);
  }
  for (auto att : {scene::Attenuation::Vanilla, scene::Attenuation::OpenMW, scene::Attenuation::Physical,
                   scene::Attenuation::InverseSquare})
    for (auto loop : {LightLoop::All, LightLoop::List}) {
      FeatureKey k;
      k.attenuation = att;
      k.light_loop = loop;
      keys.push_back(k);
    }
  FeatureKey everything;
  everything.textures = 0xFF;
  everything.uv = {0, 1, 2, 3, 0, 1, 2, 3};
  everything.vertex_colors = VertexColors::AmbientDiffuse;
  everything.alpha_test = true;
  everything.alpha_func = scene::CompareFunc::GreaterEqual;
  everything.fog = everything.glow = everything.debug_lights = everything.debug_dropped = true;
  everything.orthographic = true;
  everything.light_loop = LightLoop::List;
  keys.push_back(everything);
  FeatureKey unlit_debug;
  unlit_debug.lit = false;
  unlit_debug.debug_lights = unlit_debug.glow = unlit_debug.fog = true;
  keys.push_back(unlit_debug);
  for (const FeatureKey& k : keys) {
    SCOPED_TRACE(k.describe());
    EXPECT_NO_THROW(cache.get(k)) << compose_shader(k, cache.limits()).fragment;
  }
}

TEST(Options, NamesParseBack) {
  EXPECT_EQ(parse_attenuation("OpenMW"), scene::Attenuation::OpenMW);
  EXPECT_EQ(parse_attenuation("vanilla"), scene::Attenuation::Vanilla);
  EXPECT_EQ(parse_attenuation("physical"), scene::Attenuation::Physical);
  EXPECT_EQ(parse_attenuation("inverse-square"), scene::Attenuation::InverseSquare);
  EXPECT_FALSE(parse_attenuation("linear"));
  EXPECT_EQ(parse_light_mode("per-object"), scene::LightMode::PerObject);
  EXPECT_EQ(parse_light_mode("nearest-camera"), scene::LightMode::NearestCamera);
  EXPECT_EQ(parse_light_mode("ALL"), scene::LightMode::All);
  EXPECT_FALSE(parse_light_mode("per_object"));
}

}  // namespace lx::raster
