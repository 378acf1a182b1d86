// NIF particle systems through a cell build: each reference gets the
// model's particle sets at the build's time, in materials made from the
// particle object's properties, and a model of particles alone is no
// missing model.
#include <gtest/gtest.h>

#include "core/mapped_file.h"
#include "core/test_support.h"
#include "formats/esm/object.h"
#include "formats/esm/plugin_writer.h"
#include "formats/nif/builder.h"
#include "scene/particles.h"
#include "tes3/cell_builder.h"
#include "vfs/vfs.h"

namespace lx::tes3 {
namespace {

class ParticleWorld : public ::testing::Test {
 protected:
  void SetUp() override {
    std::filesystem::create_directories(dir_.path() / "Data/Meshes");
    nif::Builder b;
    auto node = b.add_particle_node(b.root(), "Mist", 0x20);  // auto-play
    auto p = b.add_particles(node, "MistParticles", {{0, 0, 10}, {0, 0, 20}});
    b.add_texture(p.shape, "tx_mist.dds");
    b.add_alpha(p.shape, {});  // blended, source alpha over
    nif::NiParticleSystemController& c = *b.file().get_mut(p.controller);
    c.birth_rate = 20;
    c.lifetime = 100;
    c.particles[0].life_span = c.particles[1].life_span = 100;
    b.file().get_mut(p.data)->num_particles = 200;
    write_file(dir_.path() / "Data/Meshes/mist.nif", b.write());

    esm::Header h;
    h.file_type = esm::file_type::kEsm;
    esm::PluginWriter w(h);
    esm::Object mist;
    mist.type = "STAT";
    mist.id = "lx_mist";
    mist.model = "mist.nif";
    w.add(mist);
    esm::Cell hall;
    hall.name = "Mist Hall";
    hall.flags = esm::cell_flags::kInterior;
    esm::CellRef a, b2;
    a.ref_num = {1, 0};
    a.id = "lx_mist";
    b2 = a;
    b2.ref_num = {2, 0};
    b2.pos.pos = {500, 0, 0};
    b2.scale = 2;
    hall.refs = {a, b2};
    w.add(hall);
    write_file(dir_.path() / "Data/test.esm", w.finish());
    vfs::Config cfg;
    cfg.data_dirs = {dir_.path() / "Data"};
    cfg.content = {"test.esm"};
    vfs_ = std::make_unique<vfs::Vfs>(cfg);
    world_ = std::make_unique<World>(World::load(*vfs_));
  }

  scene::Scene build(float time, BuildReport& report) {
    ModelLibrary lib(*vfs_);
    BuildOptions o;
    o.time = time;
    return build_cell(*world_, *vfs_, lib, CellSpec::parse("mist hall"), o, report);
  }

  test::TempDir dir_;
  std::unique_ptr<vfs::Vfs> vfs_;
  std::unique_ptr<World> world_;
};

TEST_F(ParticleWorld, EachReferenceGetsTheSystemAtTheBuildTime) {
  ASSERT_TRUE(world_->errors().empty()) << world_->errors().front();
  BuildReport report;
  scene::Scene s = build(0, report);
  EXPECT_TRUE(report.missing_models.empty());  // particles alone are a model
  EXPECT_TRUE(s.instances.empty());
  ASSERT_EQ(s.particles.size(), 2u);
  for (const scene::Particles& p : s.particles) {
    ASSERT_EQ(p.positions.size(), 2u);  // the saved ones
    EXPECT_EQ(p.source, "lx_mist");
    const scene::Material& m = s.materials.at(static_cast<size_t>(p.material));
    EXPECT_EQ(m.alpha_mode, scene::AlphaMode::Blend);
    EXPECT_EQ(m.vertex_colors, scene::VertexColorMode::AmbientDiffuse);
    ASSERT_GE(m.slot(scene::TextureSlot::Base).texture, 0);
    EXPECT_EQ(s.textures[m.slot(scene::TextureSlot::Base).texture].name.find("tx_mist"), 9u);  // "textures\tx_mist..."
  }
  // The second reference: moved 500 along X and twice the size.
  glm::vec3 moved = glm::vec3(s.particles[1].transform * glm::vec4(s.particles[1].positions[1], 1));
  EXPECT_NEAR(moved.x, 500, 1e-3);
  EXPECT_NEAR(moved.z, 40, 1e-3);
  EXPECT_EQ(report.missing_textures.begin()->second, 2u);  // one use per reference

  BuildReport later_report;
  scene::Scene later = build(2, later_report);
  ASSERT_EQ(later.particles.size(), 2u);
  EXPECT_EQ(later.particles[0].positions.size(), 2u + 40u);  // 20 a second for 2 s
  EXPECT_EQ(later.particles[1].positions.size(), later.particles[0].positions.size());

  // Baked for a camera: one blended instance per reference.
  scene::Camera cam;
  cam.position = {250, -1000, 20};
  cam.target = {250, 0, 20};
  EXPECT_EQ(scene::bake_particles(later, cam), 2u * 42u);
  ASSERT_EQ(later.instances.size(), 2u);
  EXPECT_EQ(later.meshes[later.instances[0].mesh].triangle_count(), 84u);
}

}  // namespace
}  // namespace lx::tes3
