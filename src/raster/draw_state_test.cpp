// Material state: MSAA, alpha test, blending and its order, culling, depth.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "raster/raster_test_util.h"

namespace lx::raster {

namespace {

constexpr int W = 96, H = 64;

int partial_pixels(const Image& img) {
  int n = 0;
  for (size_t i = 0; i < img.pixels.size(); i += 4)
    for (int c = 0; c < 3; ++c)
      if (img.pixels[i + c] != 0 && img.pixels[i + c] != 255) {
        ++n;
        break;
      }
  return n;
}

scene::Scene one_quad(scene::Material m, float half = 20.0f, float z = 0.0f) {
  scene::Scene s;
  test::add_instance(s, test::add_mesh(s, test::quad(half, z)), test::add_material(s, std::move(m)));
  return s;
}

}  // namespace

TEST(DrawState, MsaaBlendsEdgesThatSingleSamplingLeavesHard) {
  scene::Scene s = one_quad(test::unlit(glm::vec3(1.0f)));
  s.instances[0].transform = glm::rotate(glm::mat4(1.0f), 0.4f, {0, 0, 1});  // slanted edges
  Renderer r(test::context(), s, nullptr);
  RasterOptions o = test::small(W, H);
  Image single = r.render(test::top_down(W, H), o);
  EXPECT_EQ(r.stats().msaa_samples, 1);
  o.msaa = 4;
  Image msaa = r.render(test::top_down(W, H), o);
  EXPECT_EQ(r.stats().msaa_samples, 4);
  EXPECT_EQ(partial_pixels(single), 0);
  EXPECT_GT(partial_pixels(msaa), 40);  // along ~4 x 40 pixels of edge
  EXPECT_TRUE(r.warnings().empty());
  // Inside and outside agree.
  EXPECT_EQ(test::pixel(msaa, W / 2, H / 2), test::pixel(single, W / 2, H / 2));
  EXPECT_EQ(test::pixel(msaa, 0, 0), test::pixel(single, 0, 0));
}

TEST(DrawState, MsaaAboveTheDriversLimitIsClampedWithAWarning) {
  scene::Scene s = one_quad(test::unlit(glm::vec3(1.0f)));
  Renderer r(test::context(), s, nullptr);
  RasterOptions o = test::small(W, H);
  o.msaa = 64;
  r.render(test::top_down(W, H), o);
  int max = test::context().caps().max_samples;
  EXPECT_EQ(r.stats().msaa_samples, max);
  ASSERT_EQ(r.warnings().size(), 1u);
  EXPECT_NE(r.warnings()[0].find("MSAA 64"), std::string::npos) << r.warnings()[0];
  r.render(test::top_down(W, H), o);
  EXPECT_EQ(r.warnings().size(), 1u);  // once
}

TEST(DrawState, AlphaTestCutsOutTexels) {
  scene::Scene s;
  int tex = test::add_texture(s, "textures\\cut.dds");
  test::MapDecoder dec;
  // Left half alpha 0, right half alpha 255, two middle columns at 127 and 128.
  scene::TextureData d = test::solid_texture(8, 1, {255, 0, 0, 255});
  for (int x = 0; x < 4; ++x) d.levels[0].bytes[x * 4 + 3] = 0;
  d.levels[0].bytes[3 * 4 + 3] = 127;
  d.levels[0].bytes[4 * 4 + 3] = 128;
  dec.rgba["textures\\cut.dds"] = d;
  scene::Material m = test::unlit(glm::vec3(1.0f));
  m.slot(scene::TextureSlot::Base) = {tex, 0, true, true, false, false};
  m.alpha_mode = scene::AlphaMode::Test;
  m.alpha_test = scene::CompareFunc::GreaterEqual;
  m.alpha_threshold = 128.0f / 255.0f;
  scene::Scene scn = one_quad(m, 32.0f);
  scn.textures = s.textures;
  RasterOptions o = test::small(64, 64);
  o.background = glm::vec3(0, 0, 1);
  auto column = [](const Image& img, int texel) { return test::rgb(img, texel * 8 + 4, 32); };
  const glm::ivec3 red(255, 0, 0), blue(0, 0, 255);
  {
    Renderer r(test::context(), scn, dec.fn());
    Image img = r.render(test::top_down(64, 64), o);
    EXPECT_EQ(column(img, 0), blue);
    EXPECT_EQ(column(img, 3), blue);  // 127 < 128
    EXPECT_EQ(column(img, 4), red);   // 128 >= 128: the threshold byte passes
    EXPECT_EQ(column(img, 7), red);
  }
  scn.materials[0].alpha_test = scene::CompareFunc::Greater;
  {
    Renderer r(test::context(), scn, dec.fn());
    Image img = r.render(test::top_down(64, 64), o);
    EXPECT_EQ(column(img, 4), blue);  // 128 > 128 fails
    EXPECT_EQ(column(img, 5), red);
  }
  scn.materials[0].alpha_mode = scene::AlphaMode::Opaque;
  {
    Renderer r(test::context(), scn, dec.fn());
    Image img = r.render(test::top_down(64, 64), o);
    EXPECT_EQ(column(img, 0), red);  // alpha ignored
    EXPECT_EQ(test::pixel(img, 4, 32).a, 255);
  }
}

TEST(DrawState, BlendedQuadsAreDrawnBackToFrontUnlessTheyOptOut) {
  scene::Scene s;
  scene::Material near_red = test::unlit({1, 0, 0});
  near_red.alpha = 0.5f;
  near_red.alpha_mode = scene::AlphaMode::Blend;
  near_red.depth_write = false;  // as blended meshes usually are: the order alone decides
  scene::Material far_green = near_red;
  far_green.emissive = {0, 1, 0};
  test::add_instance(s, test::add_mesh(s, test::quad(30, 20)), test::add_material(s, near_red));  // listed first
  test::add_instance(s, test::add_mesh(s, test::quad(30, 10)), test::add_material(s, far_green));
  RasterOptions o = test::small(W, H);
  o.background = glm::vec3(0, 0, 1);
  {
    Renderer r(test::context(), s, nullptr);
    Image img = r.render(test::top_down(W, H), o);
    // far first: green over blue, then red over that
    EXPECT_LE(test::max_diff(test::rgb(img, W / 2, H / 2), test::bytes({0.5f, 0.25f, 0.25f})), 1);
    EXPECT_EQ(test::pixel(img, W / 2, H / 2).a, 255);  // the frame stays opaque
  }
  s.materials[0].sort = s.materials[1].sort = false;
  {
    Renderer r(test::context(), s, nullptr);
    Image img = r.render(test::top_down(W, H), o);
    // scene order: red first, then green
    EXPECT_LE(test::max_diff(test::rgb(img, W / 2, H / 2), test::bytes({0.25f, 0.5f, 0.25f})), 1);
  }
}

TEST(DrawState, BlendFactorsComeFromTheMaterial) {
  scene::Material add = test::unlit({0.25f, 0.5f, 0.0f});
  add.alpha_mode = scene::AlphaMode::Blend;
  add.src_blend = scene::BlendFactor::One;
  add.dst_blend = scene::BlendFactor::One;
  scene::Scene s = one_quad(add);
  Renderer r(test::context(), s, nullptr);
  RasterOptions o = test::small(W, H);
  o.background = glm::vec3(0.5f, 0.25f, 0.5f);
  Image img = r.render(test::top_down(W, H), o);
  EXPECT_LE(test::max_diff(test::rgb(img, W / 2, H / 2), test::bytes({0.75f, 0.75f, 0.5f})), 1);
}

TEST(DrawState, BackFacesAreCulledUnlessTwoSided) {
  scene::Material m = test::unlit({1, 1, 0});
  scene::Scene s;
  test::add_instance(s, test::add_mesh(s, test::quad(20, 0, true)), test::add_material(s, m));  // faces down
  RasterOptions o = test::small(W, H);
  {
    Renderer r(test::context(), s, nullptr);
    EXPECT_EQ(test::rgb(r.render(test::top_down(W, H), o), W / 2, H / 2), glm::ivec3(0));
  }
  s.materials[0].two_sided = true;
  Renderer r(test::context(), s, nullptr);
  EXPECT_EQ(test::rgb(r.render(test::top_down(W, H), o), W / 2, H / 2), glm::ivec3(255, 255, 0));
}

TEST(DrawState, DepthTestAndWriteFollowTheMaterial) {
  scene::Scene s;
  int near_mat = test::add_material(s, test::unlit({1, 0, 0}));
  int far_mat = test::add_material(s, test::unlit({0, 1, 0}));
  test::add_instance(s, test::add_mesh(s, test::quad(20, 20)), near_mat);
  test::add_instance(s, test::add_mesh(s, test::quad(20, 10)), far_mat);
  RasterOptions o = test::small(W, H);
  {
    Renderer r(test::context(), s, nullptr);
    EXPECT_EQ(test::rgb(r.render(test::top_down(W, H), o), W / 2, H / 2), glm::ivec3(255, 0, 0));
  }
  s.materials[far_mat].depth_test = false;  // drawn over whatever is there
  {
    Renderer r(test::context(), s, nullptr);
    EXPECT_EQ(test::rgb(r.render(test::top_down(W, H), o), W / 2, H / 2), glm::ivec3(0, 255, 0));
  }
  s.materials[far_mat].depth_test = true;
  s.materials[near_mat].depth_write = false;  // leaves no depth behind
  Renderer r(test::context(), s, nullptr);
  EXPECT_EQ(test::rgb(r.render(test::top_down(W, H), o), W / 2, H / 2), glm::ivec3(0, 255, 0));
}

// Terrain layers are coplanar overlays drawn by other programs than their
// base: the LEQUAL test must let each cover it completely. (llvmpipe puts
// the vertex at the same depth in every program even without `invariant
// gl_Position`; drivers that reorder the arithmetic need it, so the shaders
// declare it.)
TEST(DrawState, CoplanarOverlayCoversItsBaseEverywhere) {
  scene::Scene s;
  scene::Mesh base = test::quad(60, 0);
  // Tilted, so that depth varies across the quad.
  glm::mat4 tilt = glm::rotate(glm::mat4(1.0f), 0.6f, glm::vec3(1, 0.3f, 0));
  scene::Mesh over = base;
  over.colors.assign(over.positions.size(), glm::vec4(0, 1, 0, 1));  // emissive green, alpha 1
  scene::Material lit;  // lit and untextured: another program than the overlay's
  lit.diffuse = {1, 0, 0};
  scene::Material layer = test::unlit({0, 1, 0});
  layer.vertex_colors = scene::VertexColorMode::Emissive;
  layer.alpha_mode = scene::AlphaMode::Blend;
  layer.depth_write = false;
  layer.sort = false;
  test::add_instance(s, test::add_mesh(s, base), test::add_material(s, lit), tilt);
  test::add_instance(s, test::add_mesh(s, over), test::add_material(s, layer), tilt);
  s.instances[1].overlay_of = 0;
  Renderer r(test::context(), s, nullptr);
  Image img = r.render(test::top_down(W, H), test::small(W, H));
  int green = 0, red = 0;
  for (size_t i = 0; i < img.pixels.size(); i += 4) {
    green += img.pixels[i + 1] > 200 && img.pixels[i] < 50;
    red += img.pixels[i] > 20 && img.pixels[i + 1] < 200;
  }
  EXPECT_GT(green, W * H / 8);
  EXPECT_EQ(red, 0) << "the base showed through the overlay";
}

TEST(DrawState, WireframeDrawsOnlyEdges) {
  scene::Material m = test::unlit({1, 1, 1});
  m.wireframe = true;
  scene::Scene s = one_quad(m);
  Renderer r(test::context(), s, nullptr);
  Image img = r.render(test::top_down(W, H), test::small(W, H));
  EXPECT_EQ(test::rgb(img, W / 2 + 10, H / 2 - 5), glm::ivec3(0));  // inside a triangle
  int lit = 0;
  for (size_t i = 0; i < img.pixels.size(); i += 4) lit += img.pixels[i] == 255;
  EXPECT_GT(lit, 100);  // four sides and the diagonal, ~200 pixels
  EXPECT_LT(lit, 400);  // far from the filled 1600
}

TEST(DrawState, BadIndicesAreReportedAndTheRestIsDrawn) {
  scene::Scene s = one_quad(test::unlit({1, 1, 1}));
  scene::Mesh bad = test::quad(5);
  bad.name = "broken";
  bad.indices.push_back(99);
  bad.indices.push_back(0);
  bad.indices.push_back(1);
  test::add_instance(s, test::add_mesh(s, bad), 0);
  test::add_instance(s, 7, 0);  // no such mesh
  Renderer r(test::context(), s, nullptr);
  ASSERT_EQ(r.warnings().size(), 2u);
  EXPECT_NE(r.warnings()[0].find("mesh 'broken': index 99"), std::string::npos) << r.warnings()[0];
  EXPECT_NE(r.warnings()[1].find("mesh 7 is not in the scene"), std::string::npos) << r.warnings()[1];
  Image img = r.render(test::top_down(W, H), test::small(W, H));
  EXPECT_EQ(test::rgb(img, W / 2, H / 2), glm::ivec3(255));
  EXPECT_EQ(r.stats().draw_calls, 1u);
}

TEST(DrawState, InstancesOutsideTheViewAreCulled) {
  scene::Scene s = one_quad(test::unlit({1, 1, 1}));
  test::add_instance(s, 0, 0, glm::translate(glm::mat4(1.0f), {1000, 0, 0}));
  Renderer r(test::context(), s, nullptr);
  r.render(test::top_down(W, H), test::small(W, H));
  EXPECT_EQ(r.stats().draw_calls, 1u);
  EXPECT_EQ(r.stats().instances_culled, 1u);
}

}  // namespace lx::raster
