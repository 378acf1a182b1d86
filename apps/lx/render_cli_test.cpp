// lx render on the sample hall, headless (llvmpipe under CI): golden images
// for the rasterizer, checks that hold without goldens, the ray tracer
// against the rasterizer, and the errors a user meets.
#include <gtest/gtest.h>

#include <fstream>
#include <iostream>
#include <sstream>

#include "core/mapped_file.h"
#include "core/test_support.h"
#include "formats/image/raster_reader.h"
#include "lx/cli_test_support.h"
#include "raster/image_diff.h"
#include "sample/sample.h"

namespace lx {
namespace {

namespace fs = std::filesystem;

const fs::path kGoldens = fs::path(LX_SOURCE_DIR) / "apps/lx/testdata/goldens";

struct Hall {
  test::TempDir dir;
  sample::Manifest manifest = sample::write_sample(dir / "data");
  std::string cfg = (dir / "data" / std::string(sample::kConfigName)).string();

  // Renders into the temp folder; returns the decoded PNG.
  raster::Image render(const std::string& name, std::vector<std::string> args, test::CliResult* result = nullptr) {
    fs::path out = dir / (name + ".png");
    std::vector<std::string> all = {"render", "--openmw-cfg", cfg, "--cell", std::string(sample::kHallName),
                                    "--quiet", "--out", out.string()};
    all.insert(all.end(), args.begin(), args.end());
    test::CliResult r = test::run_lx(all);
    if (result) *result = r;
    EXPECT_EQ(r.code, 0) << r.err;
    if (r.code != 0) return {};
    return load(out);
  }

  static raster::Image load(const fs::path& p) {
    auto bytes = read_file(p);
    image::Image d = image::decode_png(bytes, p.string());
    raster::Image img(d.width, d.height);
    img.pixels = d.pixels;
    return img;
  }
};

double mean_luma(const raster::Image& img) {
  double sum = 0;
  for (size_t i = 0; i + 3 < img.pixels.size(); i += 4)
    sum += 0.2126 * img.pixels[i] + 0.7152 * img.pixels[i + 1] + 0.0722 * img.pixels[i + 2];
  return img.pixels.empty() ? 0.0 : sum / double(img.pixels.size() / 4);
}

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> w;
  for (std::string s; in >> s;) w.push_back(s);
  return w;
}

// Each case of testdata/goldens/cases.txt (made by scripts/make-goldens.sh)
// matches its golden: no channel off by more than 8 in more than 0.5% of
// the pixels. The slack covers llvmpipe's rounding across Mesa builds;
// a lost light, texture or feature changes far more.
TEST(RenderCli, SampleHallMatchesItsGoldens) {
  Hall h;
  std::ifstream cases(kGoldens / "cases.txt");
  ASSERT_TRUE(cases) << kGoldens / "cases.txt";
  int n = 0;
  for (std::string line; std::getline(cases, line);) {
    std::vector<std::string> w = words(line);
    if (w.empty() || w[0][0] == '#') continue;
    std::string name = w[0];
    w.erase(w.begin());
    raster::Image actual = h.render(name, w);
    fs::path golden = kGoldens / (name + ".png");
    ASSERT_TRUE(fs::exists(golden)) << golden << " is missing: run scripts/make-goldens.sh";
    raster::DiffOptions o;
    o.tolerance = 8;
    o.max_differing_share = 0.005;
    raster::DiffResult d = raster::diff_images(actual, Hall::load(golden), o);
    EXPECT_TRUE(d.passed) << name << ": " << d.summary() << " (actual left in " << h.dir.path() << ")";
    ++n;
  }
  EXPECT_GE(n, 5);
}

TEST(RenderCli, JsonSaysWhatWasDrawn) {
  Hall h;
  test::CliResult r;
  raster::Image img = h.render("json", {"--width", "64", "--height", "36", "--json"}, &r);
  EXPECT_EQ(img.width, 64u);
  EXPECT_EQ(img.height, 36u);
  nlohmann::json j = r.json();
  EXPECT_EQ(j["cell"], sample::kHallName);
  EXPECT_EQ(j["renderer"], "raster");
  EXPECT_EQ(j["lights"], sample::kHallLights);
  EXPECT_EQ(j["raster"]["lights_uploaded"], sample::kHallLights);
  EXPECT_GT(j["raster"]["draw_calls"].get<int>(), 0);
  EXPECT_EQ(j["raster"]["textures_failed"], 0);
}

// Pixels of `a` brighter than the same pixel of `b` by more than 2 levels
// (luma).
double share_brighter(const raster::Image& a, const raster::Image& b) {
  size_t n = 0, total = a.pixels.size() / 4;
  auto luma = [](const uint8_t* p) { return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]; };
  for (size_t i = 0; i < total; ++i)
    if (luma(&a.pixels[i * 4]) > luma(&b.pixels[i * 4]) + 2.0) ++n;
  return total ? double(n) / double(total) : 0.0;
}

// OpenMW's 8-light choice leaves parts of the hall without lights that
// reach them: with every light the frame is brighter, never darker, and
// fewer slots cost more. The hall's floor is 256-unit tiles, each reached
// by few lights, so 8 slots cost little: measured 0.67% of the pixels
// darker by more than 2 levels (4 slots: 37%); the gate is 0.4%.
TEST(RenderCli, EightLightsPerObjectAreDarkerThanEveryLight) {
  Hall h;
  std::vector<std::string> size = {"--width", "320", "--height", "180"};
  auto mode = [&](std::string name, std::vector<std::string> extra) {
    extra.insert(extra.end(), size.begin(), size.end());
    return h.render(name, extra);
  };
  raster::Image all = mode("all", {});
  raster::Image eight = mode("eight", {"--light-mode", "per-object", "--max-lights", "8"});
  raster::Image four = mode("four", {"--light-mode", "per-object", "--max-lights", "4"});
  double brighter8 = share_brighter(all, eight), darker8 = share_brighter(eight, all);
  double brighter4 = share_brighter(all, four);
  std::cout << "all vs 8: " << brighter8 << " brighter, " << darker8 << " darker; all vs 4: " << brighter4
            << "; mean luma " << mean_luma(all) << " " << mean_luma(eight) << " " << mean_luma(four) << "\n";
  EXPECT_GT(brighter8, 0.004);
  EXPECT_LT(darker8, 0.001);
  EXPECT_GT(brighter4, brighter8);
  EXPECT_LT(mean_luma(eight), mean_luma(all));
  EXPECT_LT(mean_luma(four), mean_luma(eight));
}

// The panel k of a raster | trace | difference strip, box-filtered by f.
raster::Image panel(const raster::Image& strip, int k, uint32_t f) {
  uint32_t w = strip.width / 3, h = strip.height;
  raster::Image out(w / f, h / f);
  for (uint32_t y = 0; y < out.height; ++y)
    for (uint32_t x = 0; x < out.width; ++x)
      for (int c = 0; c < 4; ++c) {
        uint32_t sum = 0;
        for (uint32_t j = 0; j < f; ++j)
          for (uint32_t i = 0; i < f; ++i) sum += strip.at(k * w + x * f + i, y * f + j)[c];
        out.at(x, y)[c] = uint8_t((sum + f * f / 2) / (f * f));
      }
  return out;
}

// With shadows off the tracer evaluates the rasterizer's light model per
// pixel (anisotropic filtering off, which the tracer's isotropic footprint
// mip cannot match). What is left is texel-level filtering at texture
// edges and mortar lines, so the light model is compared on 4x4 blocks: no
// channel off by more than 16 levels in more than 0.5% of them (measured:
// largest 15, 2.3% above 6). Per pixel, at most 8% differ by more than 8
// levels, with a mean under 3 (measured 4.5% and 2.2). The same gate
// refuses the rasterizer with another attenuation formula.
TEST(RenderCli, TracerWithoutShadowsMatchesTheRasterizer) {
  Hall h;
  test::CliResult r;
  std::vector<std::string> args = {"--width", "320", "--height", "180", "--anisotropy", "1"};
  std::vector<std::string> compare = {"--renderer", "compare", "--shadows", "none", "--spp", "1", "--json"};
  compare.insert(compare.end(), args.begin(), args.end());
  h.render("compare", compare, &r);
  nlohmann::json j = r.json();
  EXPECT_LT(j["compare"]["differing_share"].get<double>(), 0.08) << j["compare"].dump();
  EXPECT_LT(j["compare"]["mean_delta"].get<double>(), 3.0) << j["compare"].dump();
  raster::Image strip = Hall::load(h.dir / "compare.png");
  ASSERT_EQ(strip.width, 3u * 320u) << "raster | trace | difference";
  raster::DiffOptions o;
  o.tolerance = 16;
  o.max_differing_share = 0.005;
  raster::Image traced = panel(strip, 1, 4);
  raster::DiffResult d = raster::diff_images(traced, panel(strip, 0, 4), o);
  EXPECT_TRUE(d.passed) << d.summary();

  std::vector<std::string> other = {"--attenuation", "openmw"};
  other.insert(other.end(), args.begin(), args.end());
  raster::Image openmw = h.render("openmw", other);
  raster::Image strip_like(openmw.width * 3, openmw.height);
  for (uint32_t y = 0; y < openmw.height; ++y)
    std::copy_n(openmw.at(0, y), openmw.row_bytes(), strip_like.at(0, y));
  EXPECT_FALSE(raster::diff_images(traced, panel(strip_like, 0, 4), o).passed)
      << "the gate must tell another light model apart";
}

// Soft shadows take light away; the image does not depend on threads.
TEST(RenderCli, TracedShadowsDarkenAndAreTheSameOnAnyThreadCount) {
  Hall h;
  std::vector<std::string> base = {"--renderer", "trace", "--width", "96", "--height", "54", "--spp", "1",
                                   "--light-samples", "4"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = base;
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  raster::Image one = h.render("t1", with({"--threads", "1"}));
  raster::Image two = h.render("t2", with({"--threads", "2"}));
  EXPECT_EQ(one, two);
  raster::Image lit = h.render("none", with({"--shadows", "none"}));
  EXPECT_LT(mean_luma(one), mean_luma(lit));
}

TEST(RenderCli, WritesExrBesideThePng) {
  Hall h;
  fs::path exr = h.dir / "hall.exr";
  h.render("exr", {"--renderer", "trace", "--width", "32", "--height", "18", "--spp", "1", "--shadows", "hard",
                   "--exr", exr.string()});
  ASSERT_TRUE(fs::exists(exr));
  auto bytes = read_file(exr);
  ASSERT_GE(bytes.size(), 4u);
  EXPECT_EQ(bytes[0], 0x76);  // OpenEXR magic 20000630
  EXPECT_EQ(bytes[1], 0x2f);
}

TEST(RenderCli, ExplicitCameraLooksWhereItIsTold) {
  Hall h;
  // From the middle of the hall at head height, towards the +X wall and
  // towards the -X wall: two different pictures.
  raster::Image east = h.render("east", {"--width", "64", "--height", "36", "--camera", "0,0,128", "--look-at",
                                         "1000,0,128", "--fov", "70"});
  raster::Image west = h.render("west", {"--width", "64", "--height", "36", "--camera", "0,0,128", "--look-at",
                                         "-1000,0,128", "--fov", "70"});
  EXPECT_NE(east, west);
}

TEST(RenderCli, BadOptionsAreClearErrors) {
  Hall h;
  auto run = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = {"render", "--openmw-cfg", h.cfg, "--cell", std::string(sample::kHallName),
                                  "--out", (h.dir / "x.png").string()};
    a.insert(a.end(), extra.begin(), extra.end());
    return test::run_lx(a);
  };
  auto r = run({"--camera", "1,2"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("--camera '1,2': expected three numbers X,Y,Z"), std::string::npos) << r.err;
  r = run({"--camera", "1,2,3"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("--camera and --look-at go together"), std::string::npos) << r.err;
  r = run({"--camera", "1,x,3", "--look-at", "0,0,0"});
  EXPECT_NE(r.err.find("'x' is not a number"), std::string::npos) << r.err;
  r = run({"--light-mode", "some"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("--light-mode 'some': expected one of all, per-object, nearest-camera"), std::string::npos)
      << r.err;
  r = run({"--renderer", "trace", "--shadows", "fuzzy"});
  EXPECT_NE(r.err.find("--shadows 'fuzzy'"), std::string::npos) << r.err;
  r = run({"--renderer", "painter"});
  EXPECT_EQ(r.code, 2);
  r = run({"--exr", (h.dir / "x.exr").string()});
  EXPECT_NE(r.err.find("--exr needs --renderer trace or compare"), std::string::npos) << r.err;
  r = test::run_lx({"render", "--openmw-cfg", h.cfg, "--cell", "No Such Cell", "--out", (h.dir / "x.png").string()});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("No Such Cell"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(h.dir / "x.png")) << "nothing is written for a failed render";
}

TEST(RenderCli, OutIsRequired) {
  Hall h;
  auto r = test::run_lx({"render", "--openmw-cfg", h.cfg, "--cell", std::string(sample::kHallName)});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace lx
