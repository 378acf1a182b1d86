// lx check and lx render --model on the sample data set and on broken
// content: exit codes, what is reported, and the JSON.
#include <gtest/gtest.h>

#include "core/mapped_file.h"
#include "core/test_support.h"
#include "formats/esm/cell.h"
#include "formats/esm/object.h"
#include "formats/esm/plugin_writer.h"
#include "formats/image/raster_reader.h"
#include "lx/cli_test_support.h"
#include "sample/sample.h"

namespace lx {
namespace {

namespace fs = std::filesystem;

using test::Sample;

TEST(CheckCli, TheSampleDataResolvesEverything) {
  Sample s;
  test::CliResult r = test::run_lx({"check", "--quiet", "--openmw-cfg", s.cfg, "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  nlohmann::json j = r.json();
  EXPECT_TRUE(j["clean"].get<bool>());
  EXPECT_EQ(j["cells"].size(), s.manifest.cells.size());
  size_t refs = 0;
  for (const auto& c : j["cells"]) refs += c["references"].get<size_t>();
  EXPECT_EQ(j["summary"]["references"].get<size_t>(), refs);
  EXPECT_GT(j["summary"]["models_read"].get<size_t>(), 5u);
  EXPECT_EQ(j["summary"]["models_missing"], 0);
}

TEST(CheckCli, MissingAndBrokenContentExitsOneAndSaysWhat) {
  test::TempDir dir;
  fs::create_directories(dir / "Data/meshes");
  write_file(dir / "Data/meshes/bad.nif", std::vector<uint8_t>{'N', 'e', 't', 'I', 'm', 'm'});
  esm::Header h;
  h.masters = {{"Morrowind.esm", 1}};
  esm::PluginWriter w(h);
  esm::Object o;
  o.type = "STAT";
  o.id = "bad";
  o.model = "bad.nif";
  w.add(o);
  esm::Cell c;
  c.name = "Room";
  c.flags = esm::cell_flags::kInterior;
  esm::CellRef a, b;
  a.ref_num = {1, 0};
  a.id = "bad";
  b.ref_num = {2, 0};
  b.id = "vanilla_thing";
  c.refs = {a, b};
  w.add(c);
  write_file(dir / "Data/mod.esp", w.finish());
  std::string data = (dir / "Data").string();

  test::CliResult r = test::run_lx({"check", "--quiet", "--data", data, "--content", "mod.esp"});
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.out.find("mod.esp needs Morrowind.esm"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("no record   vanilla_thing (1 reference)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("bad model   meshes\\bad.nif"), std::string::npos) << r.out;

  test::CliResult j = test::run_lx({"check", "--quiet", "--data", data, "--content", "mod.esp", "--cell", "ROOM", "--json"});
  EXPECT_EQ(j.code, 1);
  nlohmann::json out = j.json();
  EXPECT_FALSE(out["clean"].get<bool>());
  ASSERT_EQ(out["cells"].size(), 1u);
  EXPECT_EQ(out["cells"][0]["unresolved_ids"]["vanilla_thing"], 1);
  ASSERT_EQ(out["cells"][0]["models"].size(), 1u);
  EXPECT_TRUE(out["cells"][0]["models"][0]["present"].get<bool>());
  EXPECT_NE(out["cells"][0]["models"][0]["error"].get<std::string>().find("bad.nif"), std::string::npos);
  EXPECT_EQ(out["missing_masters"][0]["master"], "Morrowind.esm");

  EXPECT_EQ(test::run_lx({"check", "--quiet", "--data", data, "--content", "mod.esp", "--cell", "nowhere"}).code, 1);
  EXPECT_EQ(test::run_lx({"check", "--no-such-option"}).code, 2);
}

// One model from the sample archive, framed from the front: it fills the
// middle of the image and leaves the corners to the background.
TEST(RenderModelCli, AModelFromTheArchiveIsFramedAndLit) {
  Sample s;
  fs::path out = s.dir / "model.png";
  std::string model = "meshes\\lx\\barrel.nif";
  ASSERT_NE(std::find(s.manifest.models.begin(), s.manifest.models.end(), model), s.manifest.models.end());
  test::CliResult r = test::run_lx({"render", "--quiet", "--openmw-cfg", s.cfg, "--model", model, "--width", "160",
                                    "--height", "120", "--out", out.string(), "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  nlohmann::json j = r.json();
  EXPECT_EQ(j["view"]["shows"], "the model from the front");
  image::Image img = image::decode_png(read_file(out), out.string());
  auto px = [&](uint32_t x, uint32_t y) { return &img.pixels[(size_t(y) * img.width + x) * 4]; };
  const uint8_t* corner = px(0, 0);
  size_t differs = 0;
  for (uint32_t y = 40; y < 80; ++y)
    for (uint32_t x = 60; x < 100; ++x)
      if (std::abs(int(px(x, y)[0]) - int(corner[0])) + std::abs(int(px(x, y)[1]) - int(corner[1])) +
              std::abs(int(px(x, y)[2]) - int(corner[2])) > 24)
        ++differs;
  EXPECT_GT(differs, 40u * 40u / 2) << model;
}

TEST(RenderModelCli, AModelThatIsNotThereIsAnError) {
  Sample s;
  fs::path out = s.dir / "none.png";
  test::CliResult r = test::run_lx({"render", "--quiet", "--openmw-cfg", s.cfg, "--model", "meshes\\no\\such.nif",
                                    "--out", out.string()});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("no\\such.nif"), std::string::npos) << r.err;
  EXPECT_EQ(test::run_lx({"render", "--quiet", "--model", "not/a/file.nif", "--out", out.string()}).code, 1);
}

}  // namespace
}  // namespace lx
