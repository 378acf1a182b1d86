// What a viewer draws over a frame to show a pick: the highlighted
// instance's outline, a highlighted light's ball, the wireframe; and the
// triangle count.
#include <gtest/gtest.h>

#include "raster/camera.h"
#include "raster/raster_test_util.h"

namespace lx::raster {

namespace {

constexpr int W = 160, H = 90;
const glm::ivec3 kYellow(kHighlightRgb[0], kHighlightRgb[1], kHighlightRgb[2]);

// Two grey squares on black, seen from above at one world unit a pixel: 0 left of centre, 1 right.
scene::Scene two_squares() {
  scene::Scene s;
  int m = test::add_material(s, test::unlit(glm::vec3(0.5f)));
  test::add_instance(s, test::add_mesh(s, test::quad(10, 0, false, -40, 0)), m);
  test::add_instance(s, test::add_mesh(s, test::quad(10, 0, false, 40, 0)), m);
  return s;
}

// Pixel (x, y)'s distance outside the square of half size 10 about world (cx, 0), in pixels (0 inside).
float outside(int x, int y, float cx) {
  glm::vec3 p = test::top_down_world(W, H, x, y);
  float dx = std::max(std::abs(p.x - cx) - 10.0f, 0.0f), dy = std::max(std::abs(p.y) - 10.0f, 0.0f);
  return std::hypot(dx, dy);
}

}  // namespace

TEST(Highlight, TheOutlineRingsThePickedInstanceAndNothingElse) {
  scene::Scene s = two_squares();
  Renderer r(test::context(), s, nullptr);
  RasterOptions o = test::small(W, H);
  Image plain = r.render(test::top_down(W, H), o);
  o.highlight_instance = 0;
  Image lit = r.render(test::top_down(W, H), o);
  size_t ring = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      float d = outside(x, y, -40);
      bool yellow = test::rgb(lit, x, y) == kYellow;
      if (d == 0.0f || d > 4.0f) {
        // The square itself, its neighbour and the rest of the frame stay as they were.
        EXPECT_EQ(test::rgb(lit, x, y), test::rgb(plain, x, y)) << x << "," << y;
      } else if (d < 1.6f) {  // pixel centres 0.5 and 1.5 off an edge
        EXPECT_TRUE(yellow) << x << "," << y << ": " << test::str(test::rgb(lit, x, y));
      }
      ring += yellow;
    }
  // A band about two pixels wide around the 20 x 20 square.
  EXPECT_GT(ring, 4u * 20u * 2u);
  EXPECT_LT(ring, 4u * 26u * 3u);
  // Off again (or an index past the scene): the plain frame.
  o.highlight_instance = 7;
  Image none = r.render(test::top_down(W, H), o);
  EXPECT_EQ(none.pixels, plain.pixels);
}

TEST(Highlight, TheOutlineShowsThroughWhatHidesTheInstance) {
  scene::Scene s = two_squares();
  // A black lid over square 0, nearer the camera and larger: the square is hidden, its outline not.
  test::add_instance(s, test::add_mesh(s, test::quad(16, 50, false, -40, 0)),
                     test::add_material(s, test::unlit(glm::vec3(0.0f))));
  Renderer r(test::context(), s, nullptr);
  RasterOptions o = test::small(W, H);
  o.highlight_instance = 0;
  Image img = r.render(test::top_down(W, H), o);
  int x = W / 2 - 40 + 11, y = H / 2;  // just right of the square's right edge (world x = -29.5)
  EXPECT_EQ(test::rgb(img, x, y), kYellow);
  EXPECT_EQ(test::rgb(img, W / 2 - 40, y), glm::ivec3(0));  // the lid over the square's middle
}

TEST(Highlight, WireframeDrawsTheTrianglesAsLinesAndTrianglesAreCounted) {
  scene::Scene s;
  // Edges off the pixel boundaries (a line along one may land on either side of it).
  test::add_instance(s, test::add_mesh(s, test::quad(39.7f)), test::add_material(s, test::unlit(glm::vec3(1.0f))));
  Renderer r(test::context(), s, nullptr);
  RasterOptions o = test::small(W, H);
  Image filled = r.render(test::top_down(W, H), o);
  EXPECT_EQ(r.stats().triangles, 2u);
  EXPECT_EQ(test::rgb(filled, W / 2 + 20, H / 2 + 10), glm::ivec3(255));
  o.wireframe = true;
  Image lines = r.render(test::top_down(W, H), o);
  EXPECT_EQ(r.stats().triangles, 2u);
  size_t white_filled = 0, white_lines = 0;
  for (size_t i = 0; i < filled.pixels.size(); i += 4) {
    white_filled += filled.pixels[i] == 255;
    white_lines += lines.pixels[i] == 255;
  }
  EXPECT_EQ(white_filled, 80u * 80u);
  // The four sides and the diagonal, about a pixel wide: 80 x 4 + 113, not the square's 6400.
  EXPECT_GT(white_lines, 300u);
  EXPECT_LT(white_lines, 700u);
  EXPECT_EQ(test::rgb(lines, W / 2 + 20, H / 2 + 10), glm::ivec3(0));  // inside a triangle: background
  // The diagonal from (-40,-40) to (40,40) crosses the centre.
  int on_diagonal = 0;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) on_diagonal += test::rgb(lines, W / 2 + dx, H / 2 + dy) == glm::ivec3(255);
  EXPECT_GT(on_diagonal, 0);
}

TEST(Highlight, TheHighlightedLightsBallIsLargerAndRingedInTheHighlightColour) {
  scene::Scene s;
  scene::Material m;
  m.diffuse = m.ambient = glm::vec3(0.5f);
  test::add_instance(s, test::add_mesh(s, test::quad(400)), test::add_material(s, m));
  s.environment.ambient = glm::vec3(0.2f);
  for (float x : {-40.0f, 40.0f}) {
    scene::PointLight l;
    l.position = {x, 0, 40};
    l.color = {0.2f, 0.4f, 1.0f};
    l.radius = 60;
    s.lights.push_back(l);
  }
  Renderer r(test::context(), s, nullptr);
  RasterOptions o = test::small(W, H);
  o.debug_lights = true;
  o.debug_radius = 10;
  Image plain = r.render(test::top_down(W, H), o);
  o.highlight_light = 1;
  Image img = r.render(test::top_down(W, H), o);
  int left = W / 2 - 40, right = W / 2 + 40, cy = H / 2;
  glm::ivec3 ball = test::bytes(s.lights[1].color);
  EXPECT_EQ(test::rgb(img, right, cy), ball);                 // the core keeps the light's colour
  EXPECT_EQ(test::rgb(img, right + 12, cy), kYellow);         // 1.25 R: past the plain ball, on the ring
  EXPECT_NE(test::rgb(plain, right + 12, cy), kYellow);
  EXPECT_EQ(test::rgb(img, right + 17, cy), test::rgb(plain, right + 17, cy));  // beyond 1.5 R
  // The other light is drawn as before.
  for (int dx = -14; dx <= 14; ++dx) EXPECT_EQ(test::rgb(img, left + dx, cy), test::rgb(plain, left + dx, cy)) << dx;
  // Without debug lights nothing shows.
  o.debug_lights = false;
  Image off = r.render(test::top_down(W, H), o);
  o.highlight_light = -1;
  EXPECT_EQ(off.pixels, r.render(test::top_down(W, H), o).pixels);
}

}  // namespace lx::raster
