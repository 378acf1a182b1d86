// Every particle NIF of the OAAB mod (realdata/mods, listed by the
// independent scan in EXPECTED_mods.json) simulates without error, at load
// and later, with finite particles within the quota.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/mapped_file.h"
#include "formats/nif/file.h"
#include "formats/nif/model.h"
#include "formats/nif/nif_test_util.h"

namespace lx::nif {
namespace {

bool finite(const Particle& p) {
  return std::isfinite(p.position.x) && std::isfinite(p.position.y) && std::isfinite(p.position.z) &&
         std::isfinite(p.size) && std::isfinite(p.color.r) && std::isfinite(p.color.a);
}

TEST(NifParticlesRealdata, EveryOaabParticleNifSimulates) {
  LX_REQUIRE_REALDATA(rd);
  auto mods = rd / "mods";
  if (!std::filesystem::exists(mods / "EXPECTED_mods.json")) GTEST_SKIP() << "no realdata/mods";
  auto expected = test::load_json(mods / "EXPECTED_mods.json");
  size_t files = 0, systems = 0, emitting = 0;
  for (const auto& [path, info] : expected["oaab"]["nifs"].items()) {
    const auto& types = info["block_types"];
    if (!types.contains("NiParticleSystemController") && !types.contains("NiBSPArrayController")) continue;
    SCOPED_TRACE(path);
    ++files;
    MappedFile mf = MappedFile::open(mods / "oaab" / "Data Files" / path);
    try {
      File f = File::read(mf.bytes());
      Model at_load = build_model(f, 0), later = build_model(f, 10);
      ASSERT_EQ(at_load.particles.size(), later.particles.size());
      // Each particle object the view reaches gives a system (the scan
      // counts blocks, so a system skipped by an LOD choice may be missing).
      size_t objects = types.value("NiAutoNormalParticles", 0) + types.value("NiRotatingParticles", 0);
      EXPECT_LE(at_load.particles.size(), objects);
      systems += at_load.particles.size();
      for (const ParticleShape& ps : later.particles) {
        EXPECT_LE(ps.particles.size(), ps.system.quota);
        for (const Particle& p : ps.particles) ASSERT_TRUE(finite(p));
        if (ps.system.auto_play() && !ps.system.emitter_frames.empty() && !ps.particles.empty()) ++emitting;
      }
      // The same time gives the same particles.
      Model again = build_model(f, 10);
      for (size_t i = 0; i < later.particles.size(); ++i)
        ASSERT_EQ(again.particles[i].particles.size(), later.particles[i].particles.size());
    } catch (const Error& e) {
      ADD_FAILURE() << e.what();
    }
  }
  EXPECT_EQ(files, 86u);
  // Nearly every particle file's systems are found, and most run.
  EXPECT_GE(systems, 120u);
  EXPECT_GE(emitting, 85u);
  std::printf("%zu particle NIFs, %zu systems, %zu emitting at 10 s\n", files, systems, emitting);
}

}  // namespace
}  // namespace lx::nif
