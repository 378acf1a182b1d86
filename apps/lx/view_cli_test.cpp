// lx view end to end under Xvfb (started here, on a free display): the
// window's screenshot with the panels hidden equals lx render of the same
// camera at two window sizes, one reached by a resize (the 3D view must fill
// the framebuffer whatever its size); a scripted session on the sample hall
// whose debug-light balls, panels and a second cell show in the pixels; a click on the hall's most-lit
// object, whose `state` names it and the lights its draw got and lost to the slot limit as
// scene::select_lights chooses them, with its outline, F and a click on the sky; script errors name
// the file and line.
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <thread>
#include <tuple>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "core/mapped_file.h"
#include "lx/cli_test_support.h"
#include "lx/view_script.h"
#include "lx/world_loader.h"
#include "lx/world_options.h"
#include "lx/xvfb_test_util.h"
#include "raster/camera.h"
#include "raster/golden_test_util.h"
#include "raster/options.h"
#include "scene/lighting.h"
#include "scene/pick.h"
#include "tes3/cell_builder.h"
#include "tes3/models.h"

namespace lx {
namespace {

namespace fs = std::filesystem;

using test::ViewRun;
using test::Xvfb;

class ViewCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { xvfb_ = new Xvfb(); }
  static void TearDownTestSuite() {
    delete xvfb_;
    xvfb_ = nullptr;
  }
  void SetUp() override {
    if (!xvfb_->ready()) GTEST_SKIP() << "no Xvfb (/usr/bin/Xvfb, Debian's xvfb): the viewer needs a display";
  }

  // lx view under the test's display, its stderr kept.
  ViewRun view(const std::string& script, const std::vector<std::string>& extra = {}) {
    return test::run_view(*xvfb_, dir_.path(), script, extra);
  }

  raster::Image png(const std::string& name) { return raster::test::load_png(dir_ / name); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  static Xvfb* xvfb_;
  test::TempDir dir_;
};

Xvfb* ViewCli::xvfb_ = nullptr;

std::string read_text(const std::string& path) {
  std::vector<uint8_t> b = read_file(path);
  return std::string(b.begin(), b.end());
}

// Pixels in [x0, x1) x [y0, y1) where any channel differs by more than 8.
size_t differing(const raster::Image& a, const raster::Image& b, uint32_t x0, uint32_t y0, uint32_t x1, uint32_t y1) {
  size_t n = 0;
  for (uint32_t y = y0; y < y1; ++y)
    for (uint32_t x = x0; x < x1; ++x)
      for (int c = 0; c < 3; ++c)
        if (std::abs(int(a.pixels[(size_t(y) * a.width + x) * 4 + c]) -
                     int(b.pixels[(size_t(y) * b.width + x) * 4 + c])) > 8) {
          ++n;
          break;
        }
  return n;
}

TEST_F(ViewCli, PanelsHiddenScreenshotEqualsLxRenderAtTwoSizesOneAfterResize) {
  // The camera --view auto picks at 800x450, given to both explicitly so that the resize keeps it.
  test::CliResult probe = test::run_lx({"render", "--width", "800", "--height", "450", "--out", path("probe.png"),
                                        "--json"});
  ASSERT_EQ(probe.code, 0) << probe.err;
  auto pos = probe.json()["camera"]["position"], tgt = probe.json()["camera"]["target"];
  auto point = [](const nlohmann::json& p) {
    return fmt::format("{:.9g},{:.9g},{:.9g}", p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
  };
  std::string eye = point(pos), at = point(tgt);
  ViewRun r = view(fmt::format("camera {} {}\nset panels off\nwait 2\nscreenshot {}\nresize 512 384\nwait 2\n"
                               "screenshot {}\nquit\n",
                               eye, at, path("big.png"), path("small.png")),
                   {"--width", "800", "--height", "450"});
  ASSERT_EQ(r.code, 0) << r.err;
  for (auto [w, h, name] : {std::tuple{800, 450, "big"}, std::tuple{512, 384, "small"}}) {
    std::string ref = path(fmt::format("{}_render.png", name));
    test::CliResult c = test::run_lx({"render", "--width", std::to_string(w), "--height", std::to_string(h),
                                      "--camera", eye, "--look-at", at, "--out", ref});
    ASSERT_EQ(c.code, 0) << c.err;
    raster::Image shot = png(fmt::format("{}.png", name));
    ASSERT_EQ(shot.width, uint32_t(w));
    ASSERT_EQ(shot.height, uint32_t(h));
    // The render goldens' gate (raster::DiffOptions' defaults).
    raster::DiffResult d = raster::diff_images(shot, raster::test::load_png(ref));
    EXPECT_TRUE(d.passed) << name << ": " << d.summary();
  }
}

TEST_F(ViewCli, ScriptedHallSessionShowsDebugBallsAndPanels) {
  ViewRun r = view(fmt::format("set light-mode per-object\nset max-lights 8\nset debug-radius 30\n"
                               "set panels off\nwait 2\nscreenshot {}\n"
                               "key F1\nwait 2\nscreenshot {}\nset panels on\nwait 3\nscreenshot {}\n"
                               "set panels off\nset debug-lights off\nset lights off\nwait 2\nscreenshot {}\n"
                               "cell lx sample cellar\nwait 2\nscreenshot {}\nquit\n",
                               path("plain.png"), path("balls.png"), path("panels.png"), path("dark.png"),
                               path("cellar.png")),
                   {"--width", "800", "--height", "450"});
  ASSERT_EQ(r.code, 0) << r.err;
  raster::Image plain = png("plain.png"), balls = png("balls.png"), panels = png("panels.png");
  ASSERT_EQ(plain.width, 800u);
  ASSERT_EQ(panels.height, 450u);
  // The balls (F1 = debug lights, radius 30): many pixels change.
  EXPECT_GT(differing(plain, balls, 0, 0, 800, 450), 1200u);
  // The Cells panel covers the top left; the bottom right corner stays the 3D view.
  EXPECT_GT(differing(balls, panels, 16, 16, 256, 300), 240u * 284u / 2);
  EXPECT_LT(differing(balls, panels, 600, 380, 800, 450), 10u);
  // Every light switched off (as the Lights panel's boxes do): the hall by its ambient light alone, darker.
  raster::Image dark = png("dark.png");
  auto sum = [](const raster::Image& im) {
    double t = 0;
    for (size_t i = 0; i < im.pixels.size(); i += 4) t += im.pixels[i] + im.pixels[i + 1] + im.pixels[i + 2];
    return t;
  };
  EXPECT_LT(sum(dark), sum(plain) * 0.9);
  // Another cell, loaded and framed in the same window: a different picture.
  EXPECT_GT(differing(balls, png("cellar.png"), 0, 0, 800, 450), 800u * 450u / 4);
}

TEST_F(ViewCli, ScriptErrorsNameFileAndLine) {
  // Found when the script is read, before any window opens.
  ViewRun bad = view("set panels off\nfrobnicate 3\nquit\n");
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.err.find("script.txt:2: unknown command 'frobnicate'"), std::string::npos) << bad.err;
  // Found while it runs.
  ViewRun value = view("wait 1\n\nset light-mode sideways\nquit\n");
  EXPECT_EQ(value.code, 1);
  EXPECT_NE(value.err.find("script.txt:3: set light-mode: 'sideways'"), std::string::npos) << value.err;
}

// One model in the window (lx view --model, and lx render --window --model, which opens the same window):
// framed from the front and lit from the camera as lx render --model draws it headless.
TEST_F(ViewCli, AModelInTheWindowEqualsLxRenderOfTheModel) {
  test::Sample s;
  std::string model = "meshes\\lx\\barrel.nif";
  ViewRun r = view(fmt::format("set panels off\nwait 2\nscreenshot {}\nquit\n", path("model.png")),
                   {"--openmw-cfg", s.cfg, "--model", model, "--width", "320", "--height", "240"});
  ASSERT_EQ(r.code, 0) << r.err;
  test::CliResult c = test::run_lx({"render", "--quiet", "--openmw-cfg", s.cfg, "--model", model, "--width", "320",
                                    "--height", "240", "--out", path("model_render.png")});
  ASSERT_EQ(c.code, 0) << c.err;
  raster::Image shot = png("model.png"), ref = png("model_render.png");
  ASSERT_EQ(shot.width, 320u);
  raster::DiffResult d = raster::diff_images(shot, ref);
  EXPECT_TRUE(d.passed) << d.summary();
  // Not an empty frame that happens to match an empty render: the model covers the middle.
  raster::Image background(shot.width, shot.height);
  for (size_t i = 0; i < background.pixels.size(); ++i) background.pixels[i] = shot.pixels[i % 4];
  EXPECT_GT(differing(shot, background, 120, 80, 200, 160), 80u * 80u / 2);
  // A model view has no cells to switch to; saying so is an error with the script's line.
  ViewRun cell = view("cell lx sample cellar\nquit\n", {"--openmw-cfg", s.cfg, "--model", model});
  EXPECT_EQ(cell.code, 1);
  EXPECT_NE(cell.err.find("script.txt:1: a model is shown on its own"), std::string::npos) << cell.err;
}

// The sample hall as lx view builds it (the same data, the same builder; the viewer appends its baked
// particles after these instances), for what the tests compute on their own: which instance the most
// lights reach, and where it is on the screen.
struct Hall {
  test::Sample sample;
  scene::Scene scene;
  Hall() {
    std::ostringstream out, err;
    cli::Context ctx{out, err};
    cli::DataOptions opts;
    opts.openmw_cfg = sample.cfg;
    cli::LoadedWorld lw = cli::load_world(opts, ctx);
    tes3::ModelLibrary library(*lw.vfs);
    tes3::BuildReport report;
    scene = tes3::build_cell(*lw.world, *lw.vfs, library, tes3::CellSpec::parse(std::string(sample::kHallName)), {},
                             report);
  }
};

glm::vec3 point_of(const nlohmann::json& p) { return {p[0].get<float>(), p[1].get<float>(), p[2].get<float>()}; }

scene::Camera camera_of(const nlohmann::json& state) {
  const nlohmann::json& c = state["camera"];
  scene::Camera cam;
  cam.position = point_of(c["position"]), cam.target = point_of(c["target"]), cam.up = point_of(c["up"]);
  cam.fov_degrees = c["fov"].get<float>();
  cam.near_plane = c["near"].get<float>(), cam.far_plane = c["far"].get<float>();
  cam.orthographic = c["orthographic"].get<bool>();
  return cam;
}

// The pixel box a world box projects to, clipped to the frame; empty when a corner is behind the eye.
struct PixelBox {
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
  bool empty() const { return x1 < x0 || y1 < y0; }
  bool contains(int x, int y, int margin) const {
    return x >= x0 - margin && x <= x1 + margin && y >= y0 - margin && y <= y1 + margin;
  }
};
PixelBox project_box(const scene::Camera& cam, int w, int h, const scene::Bounds& b) {
  glm::vec2 lo(1e9f), hi(-1e9f);
  for (int i = 0; i < 8; ++i) {
    auto p = raster::project_to_pixel(
        cam, w, h, {(i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y, (i & 4) ? b.max.z : b.min.z});
    if (!p) return {};
    lo = glm::min(lo, *p), hi = glm::max(hi, *p);
  }
  return {std::max(int(lo.x), 0), std::max(int(lo.y), 0), std::min(int(hi.x), w - 1), std::min(int(hi.y), h - 1)};
}

size_t count_colour(const raster::Image& im, glm::ivec3 c, const std::function<bool(int, int)>& where) {
  size_t n = 0;
  for (uint32_t y = 0; y < im.height; ++y)
    for (uint32_t x = 0; x < im.width; ++x) {
      const uint8_t* p = im.at(x, y);
      if (p[0] == c.r && p[1] == c.g && p[2] == c.b && where(int(x), int(y))) ++n;
    }
  return n;
}

TEST_F(ViewCli, ClickingTheHallsMostLitObjectShowsTheLightsItGotAndThoseTheSlotLimitDropped) {
  const int W = 800, H = 450;
  Hall hall;
  std::vector<std::string> args{"--openmw-cfg", hall.sample.cfg, "--cell", std::string(sample::kHallName),
                                "--width",      std::to_string(W), "--height", std::to_string(H)};
  // First the camera the window opens with, to find the object on the screen.
  ViewRun first = view(fmt::format("set light-mode per-object\nset max-lights 8\nset panels off\nwait 2\n"
                                   "state {}\nquit\n", path("opening.json")), args);
  ASSERT_EQ(first.code, 0) << first.err;
  nlohmann::json opening = nlohmann::json::parse(read_text(path("opening.json")));
  ASSERT_EQ(opening["framebuffer"], (nlohmann::json{W, H}));
  EXPECT_EQ(opening["options"]["light_mode"], "per-object");
  EXPECT_EQ(opening["options"]["max_lights"], 8);
  EXPECT_TRUE(opening["picked"].is_null());
  ASSERT_EQ(opening["lights"].size(), hall.scene.lights.size());
  EXPECT_GT(opening["frames"].get<int>(), 0);
  EXPECT_GT(opening["frame_ms"].get<double>(), 0.0);
  scene::Camera cam = camera_of(opening);
  scene::Attenuation att = *raster::parse_attenuation(opening["options"]["attenuation"].get<std::string>());

  // The most lights reaching an instance's bounds (select_lights with no limit); of the instances that many
  // reach, the one whose box fits the frame best and that can be clicked: a pixel where a pick meets it.
  const scene::Scene& s = hall.scene;
  std::vector<size_t> reach(s.instances.size(), 0);
  size_t most = 0;
  for (size_t i = 0; i < s.instances.size(); ++i) {
    if (!scene::pickable(s, s.instances[i])) continue;
    reach[i] = scene::select_lights(s, scene::LightMode::PerObject, att, scene::instance_bounds(s, s.instances[i]),
                                    cam.position, s.lights.size()).size();
    most = std::max(most, reach[i]);
  }
  ASSERT_GT(most, 8u) << "the hall should have an object that more lights reach than a draw takes";
  int target = -1, px = -1, py = -1;
  size_t best_area = SIZE_MAX;
  for (size_t i = 0; i < s.instances.size(); ++i) {
    if (reach[i] != most) continue;
    PixelBox box = project_box(cam, W, H, scene::instance_bounds(s, s.instances[i]));
    if (box.empty()) continue;
    size_t area = size_t(box.x1 - box.x0 + 1) * size_t(box.y1 - box.y0 + 1);
    if (area >= best_area) continue;
    // The pixel nearest the box's middle whose pick is this instance.
    glm::vec2 mid((box.x0 + box.x1) * 0.5f, (box.y0 + box.y1) * 0.5f);
    float nearest = 1e9f;
    for (int y = box.y0; y <= box.y1; y += 2)
      for (int x = box.x0; x <= box.x1; x += 2) {
        auto hit = scene::pick(s, scene::pixel_ray(cam, W, H, float(x) + 0.5f, float(y) + 0.5f));
        float d = glm::distance(glm::vec2(x, y), mid);
        if (hit && hit->instance == int(i) && d < nearest) nearest = d, px = x, py = y, target = int(i);
      }
    if (target == int(i)) best_area = area;
  }
  ASSERT_GE(target, 0) << "none of the instances " << most << " lights reach is on the screen";
  const scene::Instance& inst = s.instances[target];
  std::vector<int> ranked = scene::select_lights(s, scene::LightMode::PerObject, att,
                                                 scene::instance_bounds(s, inst), cam.position, s.lights.size());

  // Then the session: a click on it, the outline, its lights, the debug balls, F, and a click on the sky.
  scene::Bounds all = s.bounds();
  glm::vec3 above(all.center().x, all.center().y, all.max.z + 500.0f);
  ViewRun r = view(
      fmt::format("set light-mode per-object\nset max-lights 8\nset panels off\nwait 2\nscreenshot {}\n"
                  "click {} {}\nwait 2\nstate {}\nscreenshot {}\n"
                  "set light-mode nearest-camera\nwait 1\nstate {}\nset light-mode per-object\n"
                  "key F1\nwait 2\nscreenshot {}\nset wireframe on\nwait 2\nscreenshot {}\nset wireframe off\n"
                  "key F\nwait 2\nstate {}\n"
                  "camera {},{},{} {},{},{}\nwait 1\nclick {} {}\nwait 1\nstate {}\nquit\n",
                  path("plain.png"), px, py, path("picked.json"), path("picked.png"), path("nearest.json"),
                  path("balls.png"), path("wire.png"), path("framed.json"), above.x, above.y, above.z, above.x + 1.0f,
                  above.y, above.z + 1000.0f, W / 2, H / 2, path("sky.json")),
      args);
  ASSERT_EQ(r.code, 0) << r.err;
  nlohmann::json picked = nlohmann::json::parse(read_text(path("picked.json")));
  const nlohmann::json& p = picked["picked"];
  ASSERT_FALSE(p.is_null()) << "nothing picked at " << px << "," << py;
  EXPECT_EQ(p["instance"], target);
  EXPECT_EQ(p["source"], inst.source);
  EXPECT_EQ(p["placeholder"], inst.placeholder);
  ASSERT_GE(inst.object, 0);
  EXPECT_EQ(p["object"]["name"], s.objects[inst.object].name);
  for (const auto& [k, v] : s.objects[inst.object].tags)
    EXPECT_EQ(p["object"]["tags"].value(k, std::string("(missing)")), v) << k;
  EXPECT_EQ(p["object"]["tags"]["type"].get<std::string>().size(), 4u);  // a record type, e.g. STAT
  const scene::Material& mat = s.materials[inst.material];
  std::vector<std::string> want_textures, got_textures;
  for (const scene::TextureBinding& b : mat.textures)
    if (b.texture >= 0) want_textures.push_back(s.textures[b.texture].name);
  for (const auto& t : p["textures"]) got_textures.push_back(t["name"]);
  EXPECT_EQ(got_textures, want_textures);
  // 8 slots, filled in the order select_lights ranks the lights; the rest of the ranking dropped.
  std::vector<int> got, dropped;
  for (const auto& l : p["lights"]["got"]) got.push_back(l["index"]);
  for (const auto& l : p["lights"]["dropped"]) dropped.push_back(l["index"]);
  ASSERT_EQ(got.size(), 8u);
  EXPECT_EQ(got, std::vector<int>(ranked.begin(), ranked.begin() + 8));
  EXPECT_EQ(dropped, std::vector<int>(ranked.begin() + 8, ranked.end()));
  EXPECT_EQ(got.size() + dropped.size(), most);
  for (const auto& l : p["lights"]["got"]) {
    int i = l["index"];
    EXPECT_EQ(l["name"], s.lights[i].name);
    EXPECT_FLOAT_EQ(l["radius"].get<float>(), s.lights[i].radius);
    EXPECT_TRUE(l["reaches"].get<bool>());
  }
  EXPECT_GT(picked["counts"]["draws"].get<int>(), 0);
  EXPECT_GT(picked["counts"]["triangles"].get<size_t>(), 0u);

  // Nearest the camera: every draw gets the 8 lights nearest the eye; those that reach it and are not among
  // them are the dropped ones, in select_lights' rank.
  nlohmann::json nearest = nlohmann::json::parse(read_text(path("nearest.json")));
  std::vector<int> nearest_want = scene::select_lights(s, scene::LightMode::NearestCamera, att, {}, cam.position, 8);
  std::vector<int> nearest_got, nearest_dropped, nearest_dropped_want;
  for (const auto& l : nearest["picked"]["lights"]["got"]) nearest_got.push_back(l["index"]);
  for (const auto& l : nearest["picked"]["lights"]["dropped"]) nearest_dropped.push_back(l["index"]);
  for (int i : ranked)
    if (std::find(nearest_want.begin(), nearest_want.end(), i) == nearest_want.end()) nearest_dropped_want.push_back(i);
  EXPECT_EQ(nearest["options"]["light_mode"], "nearest-camera");
  EXPECT_EQ(nearest_got, nearest_want);
  EXPECT_EQ(nearest_dropped, nearest_dropped_want);

  // The outline: highlight-coloured pixels that were not there before, all about the instance's box, none in
  // the frame's corner furthest from it.
  raster::Image plain = png("plain.png"), lit = png("picked.png");
  glm::ivec3 yellow(raster::kHighlightRgb[0], raster::kHighlightRgb[1], raster::kHighlightRgb[2]);
  PixelBox box = project_box(cam, W, H, scene::instance_bounds(s, inst));
  size_t before = count_colour(plain, yellow, [](int, int) { return true; });
  size_t near_box = count_colour(lit, yellow, [&](int x, int y) { return box.contains(x, y, 4); });
  size_t elsewhere = count_colour(lit, yellow, [&](int x, int y) { return !box.contains(x, y, 4); });
  EXPECT_GT(near_box, before + 40) << "box " << box.x0 << "," << box.y0 << " " << box.x1 << "," << box.y1;
  EXPECT_LE(elsewhere, before);
  int cx = px < W / 2 ? W - 60 : 0, cy = py < H / 2 ? H - 60 : 0;  // the far corner, 60 x 60
  auto corner = [&](int x, int y) { return x >= cx && x < cx + 60 && y >= cy && y < cy + 60; };
  EXPECT_EQ(count_colour(lit, yellow, corner), count_colour(plain, yellow, corner));

  // The debug balls: pixels change about the lights in view (not hidden by what is in front of them) and
  // nowhere far from every light.
  raster::Image balls = png("balls.png");
  std::vector<glm::vec2> shown;
  for (const scene::PointLight& l : s.lights) {
    auto at = raster::project_to_pixel(cam, W, H, l.position);
    if (!at || at->x < 8 || at->y < 8 || at->x > W - 8 || at->y > H - 8) continue;
    scene::Ray ray = scene::pixel_ray(cam, W, H, at->x, at->y);
    auto hit = scene::pick(s, ray);
    if (hit && hit->distance < glm::distance(ray.origin, l.position) - 20.0f) continue;
    shown.push_back(*at);
  }
  ASSERT_GE(shown.size(), 3u);
  size_t with_ball = 0;
  for (glm::vec2 at : shown)
    with_ball += differing(lit, balls, uint32_t(at.x) - 4, uint32_t(at.y) - 4, uint32_t(at.x) + 4,
                           uint32_t(at.y) + 4) >= 20;
  EXPECT_GE(with_ball * 4, shown.size() * 3) << with_ball << " of " << shown.size();
  // Wireframe: the same view as lines, most of the frame changed.
  EXPECT_GT(differing(balls, png("wire.png"), 0, 0, W, H), size_t(W * H) / 3);

  // F: the camera looks at the middle of the object's box, close enough for it to fill much of the view.
  nlohmann::json framed = nlohmann::json::parse(read_text(path("framed.json")));
  scene::Camera fcam = camera_of(framed);
  const nlohmann::json& ob = p["object_bounds"];
  glm::vec3 centre = (point_of(ob["min"]) + point_of(ob["max"])) * 0.5f;
  EXPECT_LT(glm::distance(fcam.target, centre), 1e-2f);
  EXPECT_GT(glm::distance(fcam.position, cam.position), 1.0f);
  PixelBox fbox = project_box(fcam, W, H, {point_of(ob["min"]), point_of(ob["max"])});
  ASSERT_FALSE(fbox.empty());
  EXPECT_GT(std::max(float(fbox.x1 - fbox.x0) / W, float(fbox.y1 - fbox.y0) / H), 0.4f);
  EXPECT_EQ(framed["picked"]["instance"], target);  // still picked

  // Above the hall looking up there is only sky: a click there picks nothing (and drops the pick).
  nlohmann::json sky = nlohmann::json::parse(read_text(path("sky.json")));
  EXPECT_TRUE(sky["picked"].is_null()) << sky["picked"].dump();
}

TEST_F(ViewCli, HoveringALightsRowOrSetHighlightLightRingsItsBall) {
  // set highlight-light stands for the hover here: the ball of the light nearest the middle of the view
  // gets the highlight colour's ring, and state says which light.
  const int W = 640, H = 360;
  Hall hall;
  std::vector<std::string> args{"--openmw-cfg", hall.sample.cfg, "--cell", std::string(sample::kHallName),
                                "--width",      std::to_string(W), "--height", std::to_string(H)};
  ViewRun first = view(fmt::format("set panels off\nwait 1\nstate {}\nquit\n", path("opening.json")), args);
  ASSERT_EQ(first.code, 0) << first.err;
  nlohmann::json opening = nlohmann::json::parse(read_text(path("opening.json")));
  scene::Camera cam = camera_of(opening);
  int light = -1;
  glm::vec2 at_light(0.0f);
  float best = 1e9f;
  for (size_t i = 0; i < hall.scene.lights.size(); ++i) {
    auto at = raster::project_to_pixel(cam, W, H, hall.scene.lights[i].position);
    if (!at || at->x < 30 || at->y < 30 || at->x > W - 30 || at->y > H - 30) continue;
    scene::Ray ray = scene::pixel_ray(cam, W, H, at->x, at->y);
    auto hit = scene::pick(hall.scene, ray);
    if (hit && hit->distance < glm::distance(ray.origin, hall.scene.lights[i].position) - 20.0f) continue;
    float d = glm::distance(*at, glm::vec2(W / 2, H / 2));
    if (d < best) best = d, light = int(i), at_light = *at;
  }
  ASSERT_GE(light, 0);
  ViewRun r = view(fmt::format("set panels off\nset debug-lights on\nset debug-radius 20\nwait 2\nscreenshot {}\n"
                               "set highlight-light {}\nwait 2\nscreenshot {}\nstate {}\nquit\n",
                               path("balls.png"), light, path("ringed.png"), path("ringed.json")),
                   args);
  ASSERT_EQ(r.code, 0) << r.err;
  nlohmann::json st = nlohmann::json::parse(read_text(path("ringed.json")));
  EXPECT_EQ(st["options"]["highlight_light"], light);
  EXPECT_TRUE(st["options"]["debug_lights"].get<bool>());
  glm::ivec3 yellow(raster::kHighlightRgb[0], raster::kHighlightRgb[1], raster::kHighlightRgb[2]);
  auto near_light = [&](int x, int y) { return glm::distance(glm::vec2(x, y), at_light) < 60.0f; };
  size_t before = count_colour(png("balls.png"), yellow, near_light);
  size_t after = count_colour(png("ringed.png"), yellow, near_light);
  EXPECT_GT(after, before + 30) << before << " -> " << after;
  EXPECT_EQ(count_colour(png("ringed.png"), yellow, [&](int x, int y) { return !near_light(x, y); }),
            count_colour(png("balls.png"), yellow, [&](int x, int y) { return !near_light(x, y); }));
  // The lights are listed with their flags (the hall's have none set, or some: a list either way).
  for (const auto& l : st["lights"]) EXPECT_TRUE(l["flags"].is_array());
}

// A cell loads on a worker while the window draws frames under the progress bar (LX_VIEW_LOAD_DELAY_MS, the
// test hook, makes the sample's small hall take a while); the script's next command still sees it shown: a
// screenshot at once is lx render of the new cell, and `state` reports the load, done at its total. A cell
// that does not exist fails the script at its line and leaves the window as it was.
TEST_F(ViewCli, ACellLoadsOnAWorkerWhileFramesAreDrawnAndTheNextCommandSeesItShown) {
  test::Sample s;
  const int W = 640, H = 360;
  std::vector<std::string> args{"--openmw-cfg", s.cfg, "--cell", std::string(sample::kCellarName),
                                "--width",      std::to_string(W), "--height", std::to_string(H)};
  const int delay_ms = 5;
  setenv("LX_VIEW_LOAD_DELAY_MS", std::to_string(delay_ms).c_str(), 1);
  ViewRun r = view(fmt::format("set panels off\nwait 1\nstate {}\ncell {}\nscreenshot {}\nstate {}\nquit\n",
                               path("cellar.json"), sample::kHallName, path("hall.png"), path("hall.json")),
                   args);
  unsetenv("LX_VIEW_LOAD_DELAY_MS");
  ASSERT_EQ(r.code, 0) << r.err;
  const size_t hall_refs = s.manifest.cell(sample::kHallName)->refs_after_patch;
  // The first cell, loaded before the window's loop: no frames drawn meanwhile, and no delay.
  nlohmann::json cellar = nlohmann::json::parse(read_text(path("cellar.json")));
  EXPECT_EQ(cellar["load"]["cell"], std::string(sample::kCellarName));
  EXPECT_EQ(cellar["load"]["frames_while_loading"], 0);
  EXPECT_EQ(cellar["load"]["done"], cellar["load"]["total"]);
  EXPECT_EQ(cellar["load"]["total"], s.manifest.cell(sample::kCellarName)->refs_after_patch);
  // The hall, from the script: frames drawn while it was built, every reference done, the hook's sleeps in
  // its time, and the window showing it.
  nlohmann::json hall = nlohmann::json::parse(read_text(path("hall.json")));
  const nlohmann::json& load = hall["load"];
  EXPECT_EQ(load["cell"], std::string(sample::kHallName));
  EXPECT_EQ(load["total"], hall_refs);
  EXPECT_EQ(load["done"], load["total"]);
  EXPECT_GE(load["frames_while_loading"].get<int>(), 1) << load.dump();
  EXPECT_GE(load["ms"].get<double>(), double(hall_refs * delay_ms));
  EXPECT_EQ(load["error"], "");
  EXPECT_EQ(hall["cell"], std::string(sample::kHallName));
  // The screenshot right after `cell`: the hall as lx render frames it (no bar left over it).
  test::CliResult c = test::run_lx({"render", "--quiet", "--openmw-cfg", s.cfg, "--cell", std::string(sample::kHallName),
                                    "--width", std::to_string(W), "--height", std::to_string(H), "--out",
                                    path("hall_render.png")});
  ASSERT_EQ(c.code, 0) << c.err;
  raster::DiffResult d = raster::diff_images(png("hall.png"), png("hall_render.png"));
  EXPECT_TRUE(d.passed) << d.summary();

  // An unknown cell: the build fails on the worker, the script with FILE:LINE.
  ViewRun bad = view("wait 1\ncell No Such Place\nquit\n", args);
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.err.find("script.txt:2: no interior cell named 'No Such Place'"), std::string::npos) << bad.err;
}

TEST(ViewScript, ClickAndStateTakeTheirArguments) {
  cli::Script s = cli::parse_script("click 10 20\nstate out/a.json\n", "s.txt");
  ASSERT_EQ(s.lines.size(), 2u);
  EXPECT_EQ(s.lines[0].args, (std::vector<std::string>{"10", "20"}));
  EXPECT_EQ(s.lines[1].args, std::vector<std::string>{"out/a.json"});
  EXPECT_THROW(cli::parse_script("click 10\n", "s.txt"), Error);
  EXPECT_THROW(cli::parse_script("state\n", "s.txt"), Error);
}

// The parser alone, no window: a cell name keeps its spaces, comments and blank lines are skipped, and a
// wrong argument count names the line.
TEST(ViewScript, ParsesLinesAndNamesTheLineOfAnError) {
  cli::Script s = cli::parse_script("# hall\ncell  Lx Sample Hall \n\nresize 640 360\nquit\n", "s.txt");
  ASSERT_EQ(s.lines.size(), 3u);
  EXPECT_EQ(s.lines[0].line, 2);
  EXPECT_EQ(s.lines[0].args, std::vector<std::string>{"Lx Sample Hall"});
  EXPECT_EQ(s.lines[1].args, (std::vector<std::string>{"640", "360"}));
  EXPECT_EQ(s.where(s.lines[2]), "s.txt:5");
  try {
    cli::parse_script("wait 1\nresize 640\n", "s.txt");
    FAIL() << "resize with one argument was taken";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("s.txt:2: resize takes 2 arguments, got 1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace lx
