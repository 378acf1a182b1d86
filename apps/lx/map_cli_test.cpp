// lx map end to end on the sample exterior: tiles at every zoom, the coarser
// ones the average of the finer, one process equal to three shards and a
// merge byte for byte, a rerun that does nothing, and a run killed while it
// wrote a tile that, rerun, ends with the same tiles.
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <map>

#include <gtest/gtest.h>

#include "core/mapped_file.h"
#include "core/test_support.h"
#include "formats/esm/cell.h"
#include "formats/esm/object.h"
#include "formats/esm/plugin_writer.h"
#include "formats/image/raster_reader.h"
#include "lx/cli_test_support.h"

extern char** environ;

namespace lx {
namespace {

namespace fs = std::filesystem;

using Files = std::map<std::string, std::vector<uint8_t>>;

// Every file under root/sub, by path relative to root.
Files files_under(const fs::path& root, const std::string& sub) {
  Files f;
  if (!fs::exists(root / sub)) return f;
  for (const auto& e : fs::recursive_directory_iterator(root / sub))
    if (e.is_regular_file()) f[fs::relative(e.path(), root).string()] = read_file(e.path());
  return f;
}

// The outputs that must not depend on how the work was shared out.
Files outputs(const fs::path& root) {
  Files f = files_under(root, "tiles");
  for (const char* name : {"map.json", "map-data.js", "index.html"})
    if (fs::exists(root / name)) f[name] = read_file(root / name);
  return f;
}

void expect_same(const Files& a, const Files& b) {
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [name, bytes] : a) {
    auto it = b.find(name);
    ASSERT_NE(it, b.end()) << name;
    EXPECT_TRUE(it->second == bytes) << name << " differs";
  }
}

class MapCli : public ::testing::Test {
 protected:
  test::Sample sample;
  test::TempDir out;

  test::CliResult map(const fs::path& dir, std::vector<std::string> extra = {}) {
    std::vector<std::string> args{"map", "--quiet", "--json", "--openmw-cfg", sample.cfg, "--out", dir.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return test::run_lx(args);
  }
};

TEST_F(MapCli, EveryZoomAndTheCoarserTilesAverageTheFiner) {
  fs::path d = out / "m";
  test::CliResult r = map(d);
  ASSERT_EQ(r.code, 0) << r.err;
  nlohmann::json j = r.json();
  EXPECT_EQ(j["rendered"], 9);
  EXPECT_EQ(j["cells"], 9);
  nlohmann::json m = nlohmann::json::parse(read_file(d / "map.json"));
  ASSERT_EQ(m["max_zoom"], 2);  // 3 cells across at 256 px: 3 tiles, in a 4-tile zoom 2
  ASSERT_EQ(m["cells"].size(), 9u);
  EXPECT_EQ(m["grid"]["x_min"], -1);
  EXPECT_EQ(m["grid"]["y_max"], 1);
  EXPECT_NE(m["light"].get<std::string>().find("OpenMW"), std::string::npos);
  const int across[3] = {1, 2, 3};
  for (int z = 0; z <= 2; ++z)
    for (int x = 0; x < across[z]; ++x)
      for (int y = 0; y < across[z]; ++y) EXPECT_TRUE(fs::exists(d / "tiles" / std::to_string(z) / std::to_string(x) / (std::to_string(y) + ".png"))) << z << "/" << x << "/" << y;
  EXPECT_FALSE(fs::exists(d / "tiles/2/3"));
  EXPECT_TRUE(fs::exists(d / "index.html"));
  EXPECT_TRUE(fs::exists(d / "leaflet/leaflet.js"));
  std::vector<uint8_t> js = read_file(d / "map-data.js");
  EXPECT_EQ(std::string(js.begin(), js.begin() + 16), "window.LX_MAP = ");

  // Each coarse pixel against the mean of the 2x2 finer pixels under it,
  // within 1 level where all four are opaque; transparent where none is.
  auto load = [&](int z, int x, int y) -> std::optional<image::Image> {
    fs::path p = d / "tiles" / std::to_string(z) / std::to_string(x) / (std::to_string(y) + ".png");
    if (!fs::exists(p)) return std::nullopt;
    return image::decode_png(read_file(p), p.string());
  };
  size_t opaque = 0, clear = 0;
  for (int z = 0; z < 2; ++z)
    for (int x = 0; x < across[z]; ++x)
      for (int y = 0; y < across[z]; ++y) {
        image::Image coarse = *load(z, x, y);
        for (int c = 0; c < 4; ++c) {
          auto fine = load(z + 1, 2 * x + (c & 1), 2 * y + (c >> 1));
          for (uint32_t py = 0; py < 128; py += 3)
            for (uint32_t px = 0; px < 128; px += 3) {
              const uint8_t* o = coarse.at((c & 1) * 128 + px, (c >> 1) * 128 + py);
              if (!fine) {
                EXPECT_EQ(o[3], 0);
                ++clear;
                continue;
              }
              const uint8_t* q[4] = {fine->at(2 * px, 2 * py), fine->at(2 * px + 1, 2 * py), fine->at(2 * px, 2 * py + 1),
                                     fine->at(2 * px + 1, 2 * py + 1)};
              if (q[0][3] == 255 && q[1][3] == 255 && q[2][3] == 255 && q[3][3] == 255) {
                ++opaque;
                for (int k = 0; k < 3; ++k) {
                  double mean = (q[0][k] + q[1][k] + q[2][k] + q[3][k]) / 4.0;
                  ASSERT_LE(std::abs(o[k] - mean), 1.0) << "zoom " << z << " tile " << x << "," << y;
                }
              }
            }
        }
      }
  EXPECT_GT(opaque, 1000u);
  EXPECT_GT(clear, 100u);
}

TEST_F(MapCli, ThreeShardsAndAMergeEqualOneRunAndARerunDoesNothing) {
  fs::path one = out / "one", three = out / "three";
  ASSERT_EQ(map(one).code, 0);
  for (int i = 0; i < 3; ++i) {
    test::CliResult r = map(three, {"--shard", std::to_string(i) + "/3"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.json()["blocks"], 3);
    EXPECT_FALSE(r.json().contains("merge"));
  }
  EXPECT_FALSE(fs::exists(three / "map.json"));  // not before the merge
  test::CliResult m = test::run_lx({"map", "--quiet", "--json", "--merge", three.string()});
  ASSERT_EQ(m.code, 0) << m.err;
  expect_same(outputs(one), outputs(three));

  auto mtime = fs::last_write_time(one / "tiles/2/1/1.png");
  test::CliResult again = map(one);
  ASSERT_EQ(again.code, 0);
  nlohmann::json j = again.json();
  EXPECT_EQ(j["rendered"], 0);
  EXPECT_EQ(j["skipped"], 9);
  EXPECT_EQ(j["tiles_written"], 0);
  EXPECT_EQ(j["merge"]["coarse_tiles_written"], 0);
  EXPECT_EQ(j["merge"]["coarse_tiles_unchanged"], 5);
  EXPECT_EQ(fs::last_write_time(one / "tiles/2/1/1.png"), mtime);

  // A picture option is an input too: every block is redone.
  test::CliResult msaa = map(one, {"--msaa", "2"});
  ASSERT_EQ(msaa.code, 0);
  EXPECT_EQ(msaa.json()["rendered"], 9);
}

TEST_F(MapCli, MergeBeforeEveryShardFinishedNamesWhatIsMissing) {
  fs::path d = out / "m";
  ASSERT_EQ(map(d, {"--shard", "0/3"}).code, 0);
  test::CliResult m = test::run_lx({"map", "--quiet", "--merge", d.string()});
  EXPECT_NE(m.code, 0);
  EXPECT_NE(m.err.find("6 of 9 blocks are not finished"), std::string::npos) << m.err;
  test::CliResult none = test::run_lx({"map", "--quiet", "--merge", (out / "nothing").string()});
  EXPECT_NE(none.code, 0);
  EXPECT_NE(none.err.find("no map here"), std::string::npos) << none.err;
  EXPECT_NE(test::run_lx({"map", "--quiet", "--out", d.string(), "--shard", "3/3"}).code, 0);
  EXPECT_NE(test::run_lx({"map", "--quiet", "--out", d.string(), "--px-per-cell", "100"}).code, 0);
}

TEST_F(MapCli, KilledWhileWritingATileAndRerunEndsWithTheSameTiles) {
  fs::path whole = out / "whole", killed = out / "killed";
  ASSERT_EQ(map(whole).code, 0);

  std::vector<std::string> args{LX_BINARY, "map", "--quiet", "--openmw-cfg", sample.cfg, "--out", killed.string()};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env_store{"LX_MAP_KILL_AFTER_TILES=4"};
  for (char** e = environ; *e; ++e) env_store.push_back(*e);
  std::vector<char*> env;
  for (auto& e : env_store) env.push_back(e.data());
  env.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, LX_BINARY, nullptr, nullptr, argv.data(), env.data()), 0);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << status;
  // Four tiles in place and the fifth cut short under its temporary name.
  size_t tiles = 0, partial = 0;
  for (const auto& e : fs::recursive_directory_iterator(killed / "tiles")) {
    if (!e.is_regular_file()) continue;
    if (e.path().extension() == ".png") ++tiles;
    if (e.path().extension() == ".lxtmp") ++partial;
  }
  EXPECT_EQ(tiles, 4u);
  EXPECT_EQ(partial, 1u);

  test::CliResult r = map(killed);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.json()["skipped"], 4);  // what was finished is not redone
  EXPECT_EQ(r.json()["rendered"], 5);
  expect_same(outputs(whole), outputs(killed));
  for (const auto& e : fs::recursive_directory_iterator(killed / "tiles"))
    EXPECT_NE(e.path().extension(), ".lxtmp") << e.path();
}

TEST(MapCliDoors, DoorsToInteriorsAreListedWithTheirDestination) {
  test::TempDir dir;
  fs::create_directories(dir / "Data");
  esm::Header h;
  esm::PluginWriter w(h);
  esm::Object door;
  door.type = "DOOR";
  door.id = "house_door";
  door.model = "d\\house_door.nif";
  w.add(door);
  esm::Cell ext;
  ext.grid_x = 2;
  ext.grid_y = -3;
  ext.region = "test region";
  esm::CellRef r;
  r.ref_num = {1, 0};
  r.id = "house_door";
  r.pos.pos = {2 * 8192 + 4096, -3 * 8192 + 1024, 0};
  r.door_dest = esm::Transform{};
  r.door_dest_cell = "My House";
  ext.refs = {r};
  w.add(ext);
  esm::Cell in;
  in.name = "My House";
  in.flags = esm::cell_flags::kInterior;
  w.add(in);
  write_file(dir / "Data/doors.esp", w.finish());
  fs::path d = dir / "map";
  test::CliResult res = test::run_lx({"map", "--quiet", "--data", (dir / "Data").string(), "--content", "doors.esp",
                                      "--out", d.string(), "--px-per-cell", "64"});
  ASSERT_EQ(res.code, 0) << res.err;
  nlohmann::json m = nlohmann::json::parse(read_file(d / "map.json"));
  ASSERT_EQ(m["cells"].size(), 1u);  // the interior is not on the map
  const nlohmann::json& c = m["cells"][0];
  EXPECT_EQ(c["grid"], nlohmann::json::array({2, -3}));
  EXPECT_EQ(c["region"], "test region");
  EXPECT_EQ(c["land"], false);
  ASSERT_EQ(c["doors"].size(), 1u);
  EXPECT_EQ(c["doors"][0]["to"], "My House");
  // One cell of 64 px in a 4-cell block: the door at the cell's centre-x,
  // an eighth up from its south edge.
  auto rect = c["rect"];
  EXPECT_DOUBLE_EQ(c["doors"][0]["px"][0].get<double>(), rect[0].get<double>() + 32.0);
  EXPECT_DOUBLE_EQ(c["doors"][0]["px"][1].get<double>(), rect[3].get<double>() - 8.0);
}

}  // namespace
}  // namespace lx
