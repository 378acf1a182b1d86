// Hostile data inside a load order: a cell with a corrupt model still
// builds everything else, draws a placeholder, and says which file broke
// where.
#include <gtest/gtest.h>

#include "core/mapped_file.h"
#include "core/test_support.h"
#include "formats/esm/cell.h"
#include "formats/esm/object.h"
#include "formats/esm/plugin_writer.h"
#include "formats/nif/builder.h"
#include "tes3/cell_builder.h"
#include "vfs/vfs.h"

namespace lx::tes3 {
namespace {

TEST(KeepGoing, ACorruptModelLeavesThePlaceholderAndTheRestOfTheCell) {
  test::TempDir dir;
  std::filesystem::create_directories(dir.path() / "Data/meshes");
  nif::Builder b;
  b.add_shape(b.root(), "Box", nif::make_box({10, 10, 10}));
  std::vector<uint8_t> good = b.write();
  write_file(dir.path() / "Data/meshes/good.nif", good);
  // The good model cut in the middle of its blocks.
  std::vector<uint8_t> cut(good.begin(), good.begin() + good.size() / 2);
  write_file(dir.path() / "Data/meshes/cut.nif", cut);

  esm::Header h;
  h.file_type = esm::file_type::kEsm;
  esm::PluginWriter w(h);
  for (auto [id, model] : {std::pair{"good", "good.nif"}, std::pair{"cut", "cut.nif"}}) {
    esm::Object o;
    o.type = "STAT";
    o.id = id;
    o.model = model;
    w.add(o);
  }
  esm::Cell c;
  c.name = "Broken Room";
  c.flags = esm::cell_flags::kInterior;
  for (uint32_t i = 0; i < 6; ++i) {
    esm::CellRef r;
    r.ref_num = {i + 1, 0};
    r.id = i % 3 == 0 ? "cut" : "good";
    r.pos.pos = {float(i) * 50.0f, 0, 0};
    c.refs.push_back(r);
  }
  w.add(c);
  write_file(dir.path() / "Data/room.esm", w.finish());

  vfs::Config cfg;
  cfg.data_dirs = {dir.path() / "Data"};
  cfg.content = {"room.esm"};
  vfs::Vfs v(cfg);
  World world = World::load(v);
  ModelLibrary lib(v);
  BuildReport report;
  scene::Scene s = build_cell(world, v, lib, CellSpec::parse("broken room"), {}, report);

  size_t placeholders = 0, real = 0;
  for (const auto& i : s.instances) (i.placeholder ? placeholders : real)++;
  EXPECT_EQ(real, 4u) << "every good reference is placed";
  EXPECT_EQ(placeholders, 2u);
  ASSERT_EQ(report.missing_models.size(), 1u);
  const MissingModel& m = report.missing_models[0];
  EXPECT_EQ(m.path, "meshes\\cut.nif");
  EXPECT_EQ(m.references, 2u);
  EXPECT_EQ(m.cell, "Broken Room");
  // The parser's reason, with the byte offset where the bytes ran out.
  EXPECT_NE(m.error.find("0x"), std::string::npos) << m.error;
  EXPECT_EQ(report.references, 6u);
}

}  // namespace
}  // namespace lx::tes3
