// lxengine against a real engine: the three views of OAAB's showcase cells
// that OpenMW 0.47 drew (realdata mods/reference_openmw: images, cameras and
// how they were made), rendered by lx render at the same camera, size and
// field of view with every light on, 25 s after the cell loaded (when the
// images were taken: particle systems have reached their steady state), and
// held to OpenMW's image by the mean
// absolute difference per channel (0-255). The bounds are today's figures
// with a margin for llvmpipe builds; a lost light, texture or model class
// moves them by far more (a lit scene with other lighting rules differs by
// 20 and more).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>

#include <fmt/format.h>

#include "core/mapped_file.h"
#include "core/test_support.h"
#include "formats/image/raster_reader.h"
#include "lx/cli_test_support.h"

namespace lx {
namespace {

namespace fs = std::filesystem;

image::Image load_png(const fs::path& p) { return image::decode_png(read_file(p), p.string()); }

// Mean over pixels and the three colour channels of |a - b|.
double mean_abs_difference(const image::Image& a, const image::Image& b) {
  if (a.width != b.width || a.height != b.height) return 255.0;
  double sum = 0;
  size_t n = 0;
  for (size_t i = 0; i + 3 < a.pixels.size() && i + 3 < b.pixels.size(); i += 4)
    for (size_t c = 0; c < 3; ++c, ++n) sum += std::abs(int(a.pixels[i + c]) - int(b.pixels[i + c]));
  return n ? sum / double(n) : 255.0;
}

std::string point(const nlohmann::json& p) {
  return fmt::format("{},{},{}", p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
}

// Upper bounds per view. Measured on 2026-12-17 (llvmpipe, LLVM 15):
// see docs/PERFORMANCE.md's reference view table for the figures.
const std::map<std::string, double> kBound = {
    {"oaab_oblivion_O1", 1.5},
    {"oaab_water_W1", 10.5},  // 11.37 before particle systems were drawn
    {"oaab_dwemer_D1", 5.0},
};

TEST(ReferenceViews, OaabShowcaseCellsLookAsOpenMwDrawsThem) {
  LX_REQUIRE_REALDATA(root);
  fs::path ref = root / "mods/reference_openmw";
  std::ifstream in(ref / "cameras.json");
  ASSERT_TRUE(in) << ref / "cameras.json";
  nlohmann::json cams = nlohmann::json::parse(in);
  test::TempDir dir;
  std::string data = (root / "mods/oaab/Data Files").string();
  size_t n = 0;
  for (const auto& v : cams["views"]) {
    std::string name = v["name"];
    SCOPED_TRACE(name);
    ASSERT_TRUE(kBound.count(name));
    fs::path out = dir / (name + ".png");
    test::CliResult r = test::run_lx({"render", "--quiet", "--data", data, "--content", "OAAB_Data.esm", "--content",
                                      "OAAB_Cells.ESP", "--cell", v["cell"], "--camera", point(v["eye"]), "--look-at",
                                      point(v["look_at"]), "--fov", fmt::format("{}", v["vertical_fov_deg"].get<double>()),
                                      "--width", std::to_string(v["width"].get<int>()), "--height",
                                      std::to_string(v["height"].get<int>()), "--light-mode", "all", "--time",
                                      "25", "--out", out.string()});
    // Exit 1 is expected: Morrowind.esm is absent, so models and textures are missing.
    ASSERT_TRUE(r.code == 0 || r.code == 1) << r.err;
    ASSERT_TRUE(fs::exists(out)) << r.err;
    double d = mean_abs_difference(load_png(out), load_png(ref / (name + ".png")));
    std::cout << name << ": mean absolute difference " << d << " of 255\n";
    EXPECT_LE(d, kBound.at(name));
    ++n;
  }
  EXPECT_EQ(n, kBound.size());
}

}  // namespace
}  // namespace lx
