// NIF texture maps as Morrowind (and OpenMW's objects.frag) combine them:
// the dark map multiplies, the detail map modulates by twice its value,
// a decal blends over the base by its alpha, the glow map adds.
#include <gtest/gtest.h>

#include "raster/raster_test_util.h"

namespace lx::raster {
namespace {

struct Maps {
  scene::Scene scene;
  test::MapDecoder dec;

  // One unlit white quad filling the view, its base map grey 200.
  Maps() {
    test::add_instance(scene, test::add_mesh(scene, test::quad(40.0f)), test::add_material(scene, test::unlit(glm::vec3(1.0f))));
    // Names of their own: the shared test context caches textures by name.
    bind(scene::TextureSlot::Base, "maps_base", {200, 200, 200, 255});
  }
  void bind(scene::TextureSlot slot, const std::string& name, glm::u8vec4 c) {
    int t = test::add_texture(scene, "textures\\" + name + ".dds");
    dec.rgba["textures\\" + name + ".dds"] = test::solid_texture(4, 4, c);
    scene.materials[0].slot(slot) = {t, 0, true, true, false, false};
  }
  glm::ivec3 centre() {
    Renderer r(test::context(), scene, dec.fn());
    Image img = r.render(test::top_down(32, 32), test::small(32, 32));
    return test::rgb(img, 16, 16);
  }
};

TEST(TextureMaps, EachMapCombinesAsMorrowindDoes) {
  glm::ivec3 base = Maps().centre();
  EXPECT_LE(test::max_diff(base, {200, 200, 200}), 1) << test::str(base);

  Maps dark;
  dark.bind(scene::TextureSlot::Dark, "maps_dark", {128, 64, 255, 255});
  EXPECT_LE(test::max_diff(dark.centre(), {100, 50, 200}), 2) << test::str(dark.centre());

  Maps detail;
  detail.bind(scene::TextureSlot::Detail, "maps_detail", {64, 128, 96, 255});
  // 200 · 2 · v/255, clamped: 100, 201, 151.
  EXPECT_LE(test::max_diff(detail.centre(), {100, 201, 151}), 2) << test::str(detail.centre());

  Maps decal;
  decal.bind(scene::TextureSlot::Decal0, "maps_decal", {255, 0, 0, 128});
  // Half of the decal's red over the grey.
  EXPECT_LE(test::max_diff(decal.centre(), {228, 100, 100}), 2) << test::str(decal.centre());

  Maps glow;
  glow.bind(scene::TextureSlot::Glow, "maps_glow", {40, 0, 20, 255});
  EXPECT_LE(test::max_diff(glow.centre(), {240, 200, 220}), 2) << test::str(glow.centre());
}

}  // namespace
}  // namespace lx::raster
