// Particle systems in the model view: saved particles, emission over time,
// the modifiers, determinism and the bounds on hostile values, on NIFs
// written with the Builder and read back.
#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "formats/nif/builder.h"
#include "formats/nif/model.h"

namespace lx::nif {
namespace {

constexpr uint16_t kAutoPlay = 0x20;
constexpr float kDt = kParticleStep;

// Written, then read back, then viewed at `time`.
Model view(const Builder& b, float time) {
  std::vector<uint8_t> bytes = b.write();
  File f = File::read(bytes);
  EXPECT_EQ(f.write(), bytes);
  return build_model(f, time);
}

const ParticleShape& only(const Model& m) {
  EXPECT_EQ(m.particles.size(), 1u);
  return m.particles.at(0);
}

// A copy: the model is gone at the end of the statement.
std::vector<Particle> particles_at(const Builder& b, float time) { return only(view(b, time)).particles; }

// An auto-playing system at the origin with no saved particles and the
// controller handed back for the test to set up.
struct Emitting {
  Builder b;
  ParticleRefs p;
  explicit Emitting(uint16_t quota = 100, Transform emitter_at = {}) {
    auto node = b.add_particle_node(b.root(), "Particles", kAutoPlay);
    auto emitter = b.add_node(b.root(), "Emitter", emitter_at);
    p = b.add_particles(node, "Mist", {{0, 0, 0}}, {}, emitter);
    b.file().get_mut(p.data)->num_active = 0;
    b.file().get_mut(p.data)->num_particles = quota;
  }
  NiParticleSystemController& c() { return *b.file().get_mut(p.controller); }
};

TEST(NifParticles, SavedParticlesAppearAtTheirPositionsAndSizes) {
  Builder b;
  Transform t;
  t.translation = {10, 20, 30};
  t.scale = 2;
  auto node = b.add_node(b.root(), "Node", t);
  auto p = b.add_particles(node, "Sparks", {{1, 0, 0}, {0, 2, 0}, {0, 0, 3}});
  b.file().get_mut(p.data)->sizes = {1, 2, 3};
  b.file().get_mut(p.controller)->initial_size = 10;
  b.file().get_mut(p.controller)->initial_color = {0.5f, 0.25f, 1, 0.75f};
  b.add_texture(p.shape, "tx_mist.dds");

  // A plain NiNode above: no auto-play, so the system keeps its saved state.
  for (float time : {0.0f, 5.0f}) {
    Model m = view(b, time);
    const ParticleShape& ps = only(m);
    EXPECT_EQ(ps.name, "Sparks");
    EXPECT_EQ(ps.type, "NiAutoNormalParticles");
    EXPECT_FLOAT_EQ(ps.world.translation.x, 10);
    EXPECT_FLOAT_EQ(ps.world.scale, 2);
    EXPECT_EQ(ps.state.texturing.base().file, "tx_mist.dds");
    ASSERT_EQ(ps.particles.size(), 3u);
    EXPECT_FLOAT_EQ(ps.particles[1].position.y, 2);
    EXPECT_FLOAT_EQ(ps.particles[2].position.z, 3);
    EXPECT_FLOAT_EQ(ps.particles[0].size, 10);
    EXPECT_FLOAT_EQ(ps.particles[2].size, 30);
    EXPECT_FLOAT_EQ(ps.particles[0].color.b, 1);
    EXPECT_FLOAT_EQ(ps.particles[0].color.a, 0.75f);
  }
  EXPECT_TRUE(view(b, 0).shapes.empty());
}

TEST(NifParticles, DeadInactiveAndVertexlessSavedParticlesAreLeftOut) {
  Builder b;
  auto p = b.add_particles(b.root(), "P", {{1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}});
  auto& c = *b.file().get_mut(p.controller);
  c.particles[0].life_span = 0;  // dead
  c.particles[1].code = 9;       // no such vertex
  c.particles[2].age = 2;        // past its life span of 1
  b.file().get_mut(p.data)->num_active = 4;
  Model m = view(b, 0);
  ASSERT_EQ(only(m).particles.size(), 1u);
  EXPECT_FLOAT_EQ(only(m).particles[0].position.x, 4);

  b.file().get_mut(p.data)->num_active = 3;  // the fourth is not active
  EXPECT_TRUE(only(view(b, 0)).particles.empty());
}

TEST(NifParticles, NoActiveControllerNoSystem) {
  Builder b;
  auto p = b.add_particles(b.root(), "P", {{1, 0, 0}});
  b.file().get_mut(p.controller)->flags = 0;  // not active
  EXPECT_TRUE(view(b, 0).particles.empty());
}

TEST(NifParticles, EmitsAtTheBirthRateFromTheEmitter) {
  Transform at;
  at.translation = {100, 0, 0};
  Emitting e(100, at);
  e.c().birth_rate = 15;
  e.c().lifetime = 100;
  e.c().speed = 0;
  EXPECT_TRUE(only(view(e.b, 0)).particles.empty());
  EXPECT_EQ(only(view(e.b, 1)).particles.size(), 15u);
  EXPECT_EQ(only(view(e.b, 2)).particles.size(), 30u);
  for (const Particle& p : particles_at(e.b, 2)) {
    EXPECT_FLOAT_EQ(p.position.x, 100);
    EXPECT_FLOAT_EQ(p.size, 1);
  }

  // Straight up at 50 units a second (declination 0 is +Z) ...
  e.c().speed = 50;
  for (const Particle& p : particles_at(e.b, 1)) {
    EXPECT_NEAR(p.position.x, 100, 1e-3);
    EXPECT_NEAR(p.position.y, 0, 1e-3);
    EXPECT_GT(p.position.z, 0);
    EXPECT_LE(p.position.z, 50.001f);
  }
  // ... or along +X with a declination of 90 degrees and no planar angle.
  e.c().declination = 1.5707964f;
  for (const Particle& p : particles_at(e.b, 1)) {
    EXPECT_GT(p.position.x, 100);
    EXPECT_NEAR(p.position.z, 0, 1e-3);
  }
  // The box spreads them around the emitter, within half its size.
  e.c().speed = 0;
  e.c().emitter_dimensions = {10, 20, 30};
  auto ps = only(view(e.b, 2)).particles;
  float spread = 0;
  for (const Particle& p : ps) {
    EXPECT_LE(std::fabs(p.position.x - 100), 5.001f);
    EXPECT_LE(std::fabs(p.position.z), 15.001f);
    spread = std::max(spread, std::fabs(p.position.z));
  }
  EXPECT_GT(spread, 5);
}

TEST(NifParticles, AutomaticRateKeepsTheControllerCountAlive) {
  // Without use_birth_rate: the controller's particle count over the mean
  // lifetime, here 10 / (1 + 2/2) = 5 a second.
  Emitting e(100);
  e.c().use_birth_rate = 0;
  e.c().birth_rate = 1000;  // ignored
  e.c().particles.resize(10);
  e.c().lifetime = 1;
  e.c().lifetime_variation = 2;
  EXPECT_EQ(only(view(e.b, 1)).particles.size(), 5u);
}

TEST(NifParticles, QuotaLifetimeAndEmitWindow) {
  Emitting e(5);
  e.c().birth_rate = 1000;
  e.c().lifetime = 100;
  EXPECT_EQ(only(view(e.b, 1)).particles.size(), 5u);  // the data's particle count

  Emitting w(100);
  w.c().birth_rate = 30;
  w.c().lifetime = 0.5f;
  w.c().emit_start_time = 1;
  w.c().emit_stop_time = 2;
  EXPECT_TRUE(only(view(w.b, 0.9f)).particles.empty());
  size_t mid = only(view(w.b, 1.8f)).particles.size();
  EXPECT_GE(mid, 14u);  // half a second of 30 a second, the older ones dying
  EXPECT_LE(mid, 17u);
  EXPECT_TRUE(only(view(w.b, 3)).particles.empty());  // all past their half second
}

TEST(NifParticles, WithoutAutoPlayTheSystemIsFrozen) {
  Builder b;
  auto p = b.add_particles(b.root(), "P", {{0, 0, 0}});
  b.file().get_mut(p.controller)->birth_rate = 100;
  b.file().get_mut(p.controller)->particles[0].velocity = {0, 0, 10};
  for (float t : {0.0f, 3.0f}) {
    auto ps = only(view(b, t)).particles;
    ASSERT_EQ(ps.size(), 1u);
    EXPECT_FLOAT_EQ(ps[0].position.z, 0);
  }
}

TEST(NifParticles, GrowFadeSizes) {
  Builder b;
  auto node = b.add_particle_node(b.root(), "N", kAutoPlay);
  auto p = b.add_particles(node, "P", {{0, 0, 0}});
  b.file().get_mut(p.controller)->initial_size = 2;
  b.file().get_mut(p.controller)->particles[0].life_span = 4;
  auto gf = std::make_unique<NiParticleGrowFade>();
  gf->grow = 1;
  gf->fade = 1;
  b.add_particle_modifier(p.controller, std::move(gf));
  // The modifiers act before each step's ageing, so they see t - dt.
  EXPECT_NEAR(only(view(b, 0.5f)).particles.at(0).size, 2 * (0.5f - kDt), 1e-3);
  EXPECT_NEAR(only(view(b, 2)).particles.at(0).size, 2, 1e-5);
  EXPECT_NEAR(only(view(b, 3.5f)).particles.at(0).size, 2 * (0.5f + kDt), 1e-3);
}

TEST(NifParticles, ColorModifierFollowsAge) {
  Builder b;
  auto node = b.add_particle_node(b.root(), "N", kAutoPlay);
  auto p = b.add_particles(node, "P", {{0, 0, 0}});
  b.file().get_mut(p.controller)->particles[0].life_span = 2;
  auto [data_ref, data] = b.file().emplace<NiColorData>();
  data->keys.type = kLinearKey;
  Key<Color4> red, blue;
  red.value = {1, 0, 0, 1};
  blue.time = 1;
  blue.value = {0, 0, 1, 0};
  data->keys.keys = {red, blue};
  auto cm = std::make_unique<NiParticleColorModifier>();
  cm->color_data = data_ref;
  b.add_particle_modifier(p.controller, std::move(cm));
  Color4 c = only(view(b, 1)).particles.at(0).color;
  float s = (1 - kDt) / 2;  // age / life span when the modifier last acted
  EXPECT_NEAR(c.r, 1 - s, 1e-3);
  EXPECT_NEAR(c.b, s, 1e-3);
  EXPECT_NEAR(c.a, 1 - s, 1e-3);
}

TEST(NifParticles, GravityBombAndPlanarCollider) {
  Builder b;
  auto node = b.add_particle_node(b.root(), "N", kAutoPlay);
  auto p = b.add_particles(node, "P", {{0, 0, 0}});
  b.file().get_mut(p.controller)->particles[0].life_span = 100;
  auto g = std::make_unique<NiGravity>();
  g->force = 10;
  g->field_type = 0;  // wind
  g->direction = {0, 0, -2};
  b.add_particle_modifier(p.controller, std::move(g));
  // v grows by 16·dt a step before each move: z = -16·dt²·(1 + ... + 30).
  EXPECT_NEAR(only(view(b, 1)).particles.at(0).position.z, -16 * kDt * kDt * 465, 1e-3);

  // A floor at z = -1: OpenMW's plane is the stored one negated, so a
  // particle that falls below it while moving down is sent back up.
  auto floor = std::make_unique<NiPlanarCollider>();
  floor->bounce = 1;
  floor->height = floor->width = 100;
  floor->x_vector = {1, 0, 0};
  floor->y_vector = {0, 1, 0};
  floor->plane = {{0, 0, 1}, -1};
  floor->position = {0, 0, -1};
  b.add_particle_modifier(p.controller, std::move(floor));
  EXPECT_GT(only(view(b, 2)).particles.at(0).position.z, -1.5f);  // -32 without the floor

  Builder bomb;
  auto bn = bomb.add_particle_node(bomb.root(), "N", kAutoPlay);
  auto bp = bomb.add_particles(bn, "P", {{1, 0, 0}});
  bomb.file().get_mut(bp.controller)->particles[0].life_span = 100;
  auto pb = std::make_unique<NiParticleBomb>();
  pb->delta_v = 6;
  pb->duration = 0.5f;
  bomb.add_particle_modifier(bp.controller, std::move(pb));
  // Pushed away from the origin by 6 units/s² for 15 steps (0.8 units),
  // then drifting at 3 units/s for the other 1.5 s.
  Vec3 at = only(view(bomb, 2)).particles.at(0).position;
  EXPECT_NEAR(at.x, 1 + 0.8f + 4.5f, 1e-3);
  EXPECT_FLOAT_EQ(at.y, 0);
}

TEST(NifParticles, SameTimeSameParticlesOtherTimeOthers) {
  Emitting e(200);
  e.c().birth_rate = 40;
  e.c().lifetime = 2;
  e.c().lifetime_variation = 1;
  e.c().speed = 20;
  e.c().speed_variation = 10;
  e.c().declination_variation = 1;
  e.c().planar_angle_variation = 3;
  e.c().emitter_dimensions = {5, 5, 5};
  Model a = view(e.b, 1.5f);
  auto same = [](const std::vector<Particle>& x, const std::vector<Particle>& y) {
    if (x.size() != y.size()) return false;
    for (size_t i = 0; i < x.size(); ++i)
      if (x[i].position.x != y[i].position.x || x[i].position.y != y[i].position.y ||
          x[i].position.z != y[i].position.z || x[i].size != y[i].size)
        return false;
    return true;
  };
  ASSERT_GT(only(a).particles.size(), 30u);
  EXPECT_TRUE(same(only(a).particles, only(view(e.b, 1.5f)).particles));
  EXPECT_FALSE(same(only(a).particles, only(view(e.b, 1.6f)).particles));
  const ParticleSystemDesc& d = only(a).system;
  EXPECT_FALSE(same(simulate(d, 1.5f, 1), simulate(d, 1.5f, 2)));
  // And from other threads.
  std::vector<Particle> t1, t2;
  std::thread x([&] { t1 = simulate(d, 1.5f, particle_seed(d.block)); });
  std::thread y([&] { t2 = simulate(d, 1.5f, particle_seed(d.block)); });
  x.join();
  y.join();
  EXPECT_TRUE(same(t1, only(a).particles));
  EXPECT_TRUE(same(t2, only(a).particles));
}

TEST(NifParticles, HostileValuesStayBounded) {
  Emitting e(60000);
  e.c().birth_rate = 1e30f;
  e.c().lifetime = 1e30f;
  e.c().speed = std::nanf("");
  e.c().declination = 1e30f;
  e.c().emitter_dimensions = {1e30f, std::nanf(""), -1};
  Model m = view(e.b, 1e30f);
  EXPECT_LE(only(m).particles.size(), kMaxParticlesPerSystem);
  EXPECT_EQ(only(m).system.quota, kMaxParticlesPerSystem);
  EXPECT_NO_THROW(view(e.b, std::nanf("")));
  EXPECT_NO_THROW(view(e.b, -5));

  // A negative lifetime still gives particles a (tiny) life, no division by 0.
  e.c().lifetime = -3;
  e.c().lifetime_variation = 0;
  e.c().birth_rate = 30;
  EXPECT_NO_THROW(view(e.b, 1));

  // A modifier chain that loops, built in code (a read file refuses one).
  auto gf = std::make_unique<NiParticleGrowFade>();
  auto ref = e.b.add_particle_modifier(e.p.controller, std::move(gf));
  e.b.file().get_mut(ref)->next = ref;
  Model looped = build_model(e.b.file(), 1);
  EXPECT_LE(only(looped).system.modifiers.size(), kMaxParticleModifiers);
}

TEST(NifParticles, TooManySystemsIsAnError) {
  Builder b;
  auto p = b.add_particles(b.root(), "P", {{0, 0, 0}});
  // One particle object under many parents: one path each.
  for (size_t i = 0; i < kMaxModelParticleSystems; ++i) {
    auto n = b.add_node(b.root(), "N");
    b.file().get_mut(n)->children.push_back(p.shape);
  }
  EXPECT_THROW(build_model(b.file()), FormatError);
}

TEST(NifParticles, HiddenEmitterEmitsNothing) {
  Emitting e(100);
  e.c().birth_rate = 30;
  e.c().lifetime = 10;
  EXPECT_FALSE(only(view(e.b, 1)).particles.empty());
  e.b.file().get_mut(Ref<NiNode>(e.c().emitter.index))->flags = NiAVObject::kHidden;
  EXPECT_TRUE(only(view(e.b, 1)).particles.empty());
}

TEST(NifParticles, ControllerTimeWrapsMirrorsOrClamps) {
  EXPECT_FLOAT_EQ(controller_time(0, 1, 0, 0, 2, 2.5f), 0.5f);        // cycle
  EXPECT_FLOAT_EQ(controller_time(1 << 1, 1, 0, 0, 2, 2.5f), 1.5f);   // reverse: an odd cycle runs back
  EXPECT_FLOAT_EQ(controller_time(1 << 1, 1, 0, 0, 2, 4.5f), 0.5f);   // and an even one forward
  EXPECT_FLOAT_EQ(controller_time(2 << 1, 1, 0, 0, 2, 5), 2);    // clamp
  EXPECT_FLOAT_EQ(controller_time(0, 2, 1, 0, 10, 3), 7);        // frequency and phase
}

}  // namespace
}  // namespace lx::nif
