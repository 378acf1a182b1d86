// scene::pixel_ray and scene::pick against what the rasterizer draws: the
// ray through a pixel projects back onto that pixel with the rasterizer's
// own matrices, from its near plane to its far plane, and picking the pixel
// names the instance whose colour the frame shows there.
#include <gtest/gtest.h>

#include "raster/camera.h"
#include "raster/raster_test_util.h"
#include "scene/pick.h"

namespace lx::raster {

namespace {

std::vector<scene::Camera> cameras() {
  std::vector<scene::Camera> out;
  scene::Camera c;
  c.position = {-150, -200, 180};
  c.target = {10, 5, -3};
  out.push_back(c);
  c.fov_degrees = 20, c.near_plane = 10, c.far_plane = 900;
  out.push_back(c);
  c.fov_degrees = 200;  // clamped to 179 by both
  out.push_back(c);
  scene::Camera down;  // straight down with up = +Z: both fall back to the same up
  down.position = {0, 0, 400};
  down.target = {0, 0, 0};
  down.fov_degrees = 70;
  out.push_back(down);
  scene::Camera ortho = test::top_down(200, 120);
  ortho.position = {30, -20, 500};
  ortho.target = {10, 20, 0};
  ortho.up = {0, 0, 1};
  out.push_back(ortho);
  return out;
}

}  // namespace

TEST(PickRaster, ThePixelRayProjectsBackOntoItsPixelBetweenTheNearAndFarPlanes) {
  for (const scene::Camera& c : cameras())
    for (auto [w, h] : {std::pair{320, 180}, std::pair{100, 300}})
      for (auto [x, y] : {std::pair{0.5f, 0.5f}, std::pair{160.5f, 90.5f}, std::pair{99.5f, 170.25f},
                          std::pair{12.0f, 3.0f}}) {
        scene::Ray r = scene::pixel_ray(c, w, h, x, y);
        glm::mat4 vp = projection_matrix(c, float(w) / float(h)) * view_matrix(c);
        for (float f : {0.0f, 0.01f, 0.5f, 1.0f}) {
          float t = r.t_min + (r.t_max - r.t_min) * f;
          glm::vec3 p = r.origin + r.direction * t;
          auto px = project_to_pixel(c, w, h, p);
          ASSERT_TRUE(px);
          // Float rounding of the world point and the matrices: hundredths of a pixel (at 179 degrees,
          // where the frame's edge is almost sideways, tenths); a convention off by anything is a half or more.
          float tol = c.fov_degrees > 90.0f ? 0.25f : 0.02f;
          EXPECT_NEAR(px->x, x, tol) << c.fov_degrees << " " << w << "x" << h << " t " << t;
          EXPECT_NEAR(px->y, y, tol) << c.fov_degrees << " " << w << "x" << h << " t " << t;
          if (f == 0.0f || f == 1.0f) {
            glm::vec4 clip = vp * glm::vec4(p, 1.0f);
            EXPECT_NEAR(clip.z / clip.w, f == 0.0f ? -1.0f : 1.0f, 2e-3f);  // on the near and far planes
          }
        }
      }
}

TEST(PickRaster, PickingAPixelNamesTheInstanceTheFrameShowsThere) {
  // Overlapping squares at three heights, each its own colour, under a slanted perspective camera.
  scene::Scene s;
  const glm::vec3 colours[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  test::add_instance(s, test::add_mesh(s, test::quad(60, 0)), test::add_material(s, test::unlit(colours[0])));
  test::add_instance(s, test::add_mesh(s, test::quad(30, 20, false, 25, 10)),
                     test::add_material(s, test::unlit(colours[1])));
  test::add_instance(s, test::add_mesh(s, test::quad(15, 45, false, -20, -15)),
                     test::add_material(s, test::unlit(colours[2])));
  scene::Camera c;
  c.position = {-90, -160, 140};
  c.target = {0, 0, 10};
  c.fov_degrees = 55;
  Renderer r(test::context(), s, nullptr);
  const int w = 200, h = 150;
  Image img = r.render(c, test::small(w, h));
  size_t mismatched = 0, seen[4] = {};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      auto hit = scene::pick(s, scene::pixel_ray(c, w, h, float(x) + 0.5f, float(y) + 0.5f));
      glm::ivec3 want = hit ? test::bytes(colours[hit->instance]) : glm::ivec3(0);
      ++seen[hit ? hit->instance : 3];
      mismatched += test::rgb(img, x, y) != want;
    }
  for (size_t n : seen) EXPECT_GT(n, 150u);  // each square, and the background
  // Only where an edge passes a pixel centre within float rounding.
  EXPECT_LT(mismatched, size_t(w * h) / 500) << mismatched;
}

}  // namespace lx::raster
