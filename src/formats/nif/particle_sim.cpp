// simulate(): a particle system stepped from its saved state, frame by
// frame as osgParticle runs OpenMW's: the emitter adds particles, the
// modifiers act on every live particle, then each particle ages and moves
// (position += velocity·dt) and dies once its age passed its life span.
// Each rule cites the OpenMW file it comes from.
#include <algorithm>
#include <cmath>
#include <limits>

#include "formats/nif/keyframe_eval.h"
#include "formats/nif/particle_sim.h"

#include "core/splitmix.h"

namespace lx::nif {

float controller_time(uint16_t flags, float frequency, float phase, float start, float stop, float t) {
  float time = frequency * t + phase;
  if (time >= start && time <= stop) return time;
  float delta = stop - start;
  switch ((flags >> 1) & 3) {
    case 0:  // cycle
    case 1: {  // reverse
      if (!(delta > 0)) return start;
      float cycles = (time - start) / delta;
      if (!std::isfinite(cycles)) return start;
      float whole = std::floor(cycles);
      float remainder = (cycles - whole) * delta;
      bool forward = ((flags >> 1) & 3) == 0 || std::fmod(std::fabs(whole), 2.0f) == 0;
      return forward ? start + remainder : stop - remainder;
    }
    default:  // constant
      return std::min(stop, std::max(start, time));
  }
}

namespace {

// The same sequence on every platform and thread (core/splitmix.h).
class Rng {
 public:
  explicit Rng(uint64_t seed) : g_(seed) {}
  uint64_t next() { return g_.next(); }
  // 0..1 with both ends possible, like OpenMW's rollClosedProbability.
  float closed() { return static_cast<float>(g_.bits24()) / static_cast<float>((1u << 24) - 1); }

 private:
  SplitMix64 g_;
};

struct Live {
  Vec3 position, velocity;
  float age = 0, life = 0;
  float size = 0;
  Color4 color;       // osgParticle's colour range, alpha included
  float alpha = 1;    // and its separate alpha range
};

Vec3 normalized(Vec3 v) {
  float len = length(v);
  return len > 0 ? v * (1.0f / len) : v;
}

struct Step {
  const ParticleSystemDesc& d;
  float time, dt;
};

// components/nifosg/particle.cpp GrowFadeAffector: the default size, scaled
// up over the first `grow` seconds and down over the last `fade` ones.
void apply(const GrowFadeModifier& m, Live& p, const Step& s) {
  float size = s.d.initial_size;
  if (m.grow != 0 && p.age < m.grow) size *= p.age / m.grow;
  if (m.fade != 0 && p.life - p.age < m.fade) size *= (p.life - p.age) / m.fade;
  p.size = size;
}

// particle.cpp GravityAffector: a pull along a direction (wind) or towards
// a point, fading as exp(-decay·distance), with OpenMW's factor of 1.6.
void apply(const GravityModifier& m, Live& p, const Step& s) {
  constexpr float kMagic = 1.6f;
  if (!m.point) {
    float decay = 1;
    if (m.decay != 0) decay = std::exp(-m.decay * std::fabs(dot(m.direction, p.position - m.position)));
    p.velocity = p.velocity + m.direction * (m.force * s.dt * decay * kMagic);
  } else {
    Vec3 diff = m.position - p.position;
    float decay = m.decay != 0 ? std::exp(-m.decay * length(diff)) : 1.0f;
    p.velocity = p.velocity + normalized(diff) * (m.force * s.dt * decay * kMagic);
  }
}

// particle.cpp ParticleBomb, run by its own program only from `start` for
// `duration` seconds (nifloader.cpp handleParticlePrograms).
void apply(const BombModifier& m, Live& p, const Step& s) {
  if (s.time < m.start || s.time >= m.start + m.duration) return;
  Vec3 dir = p.position - m.position;
  float distance = length(dir);
  dir = normalized(dir);
  float decay = 1;
  if (m.decay_type == 1) decay = 1 - distance / m.range;
  else if (m.decay_type == 2) decay = std::exp(-distance / m.range);
  if (!(decay > 0)) return;  // also a 0/0 range
  Vec3 push = dir;
  if (m.symmetry_type == 1) {
    push = normalized(dir - m.direction * dot(m.direction, dir));
  } else if (m.symmetry_type == 2) {
    push = dot(m.direction, dir) < 0 ? m.direction * -1.0f : m.direction;
  }
  p.velocity = p.velocity + push * (m.strength * decay * s.dt);
}

// particle.cpp ParticleColorAffector: the colour at age / life span; its
// alpha goes to the separate alpha range. No keys: white.
void apply(const ColorModifier& m, Live& p, const Step&) {
  Color4 c = evaluate(m.keys, p.age / p.life).value_or(Color4{1, 1, 1, 1});
  p.alpha = c.a;
  p.color = {c.r, c.g, c.b, 1};
}

// particle.cpp PlanarCollider: a particle moving into the plane from its
// front, within the collider's rectangle, bounces off it.
void apply(const PlanarCollider& m, Live& p, const Step&) {
  float towards = dot(p.velocity, m.normal);
  if (towards <= 0) return;
  if (!(dot(m.normal, p.position) + m.distance > 0)) return;
  Vec3 rel = p.position - m.position;
  float x = dot(rel, m.x_axis), y = dot(rel, m.y_axis);
  if (x < -m.extent_x * 0.5f || x > m.extent_x * 0.5f) return;
  if (y < -m.extent_y * 0.5f || y > m.extent_y * 0.5f) return;
  p.velocity = (p.velocity - m.normal * (2 * towards)) * m.bounce;
}

// particle.cpp SphericalCollider: reflect off the sphere's tangent plane
// when the particle reaches the surface within this step.
void apply(const SphericalCollider& m, Live& p, const Step& s) {
  Vec3 cent = p.position - m.center;
  float r2 = m.radius * m.radius, v2 = dot(p.velocity, p.velocity);
  if (!(v2 > 0)) return;
  bool inside = dot(cent, cent) <= r2;
  if (!inside && dot(cent, p.velocity) >= 0) return;
  float b = -dot(cent, p.velocity) / v2;
  Vec3 u = cent + p.velocity * b;
  if (!inside && !(dot(u, u) < r2)) return;
  float root = std::sqrt(std::max(0.0f, (r2 - dot(u, u)) / v2));
  float k = inside ? root + b : b - root;
  if (!(k < s.dt)) return;
  Vec3 normal = normalized(p.position + p.velocity * k - m.center);
  p.velocity = (p.velocity - normal * (2 * dot(p.velocity, normal))) * m.bounce;
}

class Simulation {
 public:
  Simulation(const ParticleSystemDesc& d, uint64_t seed) : d_(d), rng_(seed) {
    live_.reserve(d.quota);
    // nifloader.cpp handleParticleInitialState: the saved particles, in the
    // controller's initial colour at full alpha.
    for (const auto& s : d.saved) {
      if (live_.size() >= d.quota) break;
      live_.push_back({s.position, s.velocity, s.age, s.life_span, s.size, d.initial_color, 1});
    }
  }

  // One frame: emit, modify, then age and move everything by dt.
  void frame(float time, float dt) {
    emit(time, dt);
    Step s{d_, time, dt};
    for (Live& p : live_)
      for (const auto& m : d_.modifiers)
        if (!std::holds_alternative<BombModifier>(m)) std::visit([&](const auto& x) { apply(x, p, s); }, m);
    // Bombs run in a program of their own, after the others (handleParticlePrograms).
    for (Live& p : live_)
      for (const auto& m : d_.modifiers)
        if (const auto* b = std::get_if<BombModifier>(&m)) apply(*b, p, s);
    update(dt);
  }

  // osgParticle::Particle::update: the age before this step decides death.
  void update(float dt) {
    std::erase_if(live_, [&](Live& p) {
      float x = p.life > 0 ? p.age / p.life : 0;
      p.age += dt;
      if (x > 1) return true;
      p.position = p.position + p.velocity * dt;
      return false;
    });
  }

  std::vector<Particle> result() const {
    std::vector<Particle> out;
    out.reserve(live_.size());
    for (const Live& p : live_)
      out.push_back({p.position, p.size, {p.color.r, p.color.g, p.color.b, p.color.a * p.alpha}});
    return out;
  }

 private:
  // particle.cpp Emitter::emitParticles with osgParticle's ConstantRateCounter
  // (whole particles per step, the fraction carried), BoxPlacer and OpenMW's
  // ParticleShooter; only while the controller's time is in the emit window
  // (controller.cpp ParticleSystemController).
  void emit(float time, float dt) {
    if (!d_.has_emitter || d_.emitter_frames.empty()) return;
    float ct = controller_time(d_.controller_flags, d_.frequency, d_.phase, d_.start_time, d_.stop_time, time);
    if (!(ct >= d_.emit_start && ct < d_.emit_stop)) return;
    double v = static_cast<double>(dt) * d_.birth_rate + carry_;
    double whole = std::floor(v);
    carry_ = v - whole;
    size_t room = d_.quota - std::min(d_.quota, live_.size());
    size_t n = static_cast<size_t>(std::min(whole, static_cast<double>(room)));
    if (n == 0) return;
    // One emitter frame per burst: a random one of the array controller's
    // nodes (the index rounds down, as OpenMW's does).
    size_t pick = static_cast<size_t>(rng_.closed() * static_cast<float>(d_.emitter_frames.size() - 1));
    Transform frame = d_.emitter_frames[std::min(pick, d_.emitter_frames.size() - 1)];
    if (!d_.emitter_parents.empty()) {
      Vec3 a = d_.emitter_parents[std::min(pick, d_.emitter_parents.size() - 1)].translation;
      frame.translation = a + (frame.translation - a) * rng_.closed();
    }
    for (size_t i = 0; i < n; ++i) {
      Vec3 pos{d_.box.x * (rng_.closed() - 0.5f), d_.box.y * (rng_.closed() - 0.5f), d_.box.z * (rng_.closed() - 0.5f)};
      // Declination from +Z, then the planar angle about Z.
      float h = d_.planar + d_.planar_variation * (2 * rng_.closed() - 1);
      float dcl = d_.declination + d_.declination_variation * (2 * rng_.closed() - 1);
      Vec3 dir{std::sin(dcl) * std::cos(h), std::sin(dcl) * std::sin(h), std::cos(dcl)};
      float speed = d_.speed_min + (d_.speed_max - d_.speed_min) * rng_.closed();
      float life = std::max(std::numeric_limits<float>::epsilon(),
                            d_.lifetime + d_.lifetime_variation * rng_.closed());
      live_.push_back({frame.apply(pos), frame.apply_direction(dir * speed), 0, life, d_.initial_size,
                       d_.initial_color, 1});
    }
  }

  const ParticleSystemDesc& d_;
  Rng rng_;
  std::vector<Live> live_;
  double carry_ = 0;
};

}  // namespace

std::vector<Particle> simulate(const ParticleSystemDesc& d, float time, uint64_t seed) {
  if (!std::isfinite(time) || time < 0) time = 0;
  Simulation sim(d, seed);
  // nifloader.cpp: a system is updated once at load, dt 0, so that saved
  // particles past their life span are gone from the first frame.
  sim.update(0);
  // Without auto-play the controller has no time source: OpenMW freezes a
  // system that has an emitter, and it shows its saved state for good.
  if (d.has_emitter && !d.auto_play()) return sim.result();
  double wanted = std::ceil(static_cast<double>(time) / kParticleStep);
  size_t budget = std::max<size_t>(1, kMaxParticleWork / std::max<size_t>(1, d.quota));
  size_t steps = static_cast<size_t>(std::min({wanted, static_cast<double>(kMaxParticleSteps),
                                               static_cast<double>(budget)}));
  if (steps == 0) {
    sim.frame(0, 0);  // the first frame: the modifiers have acted once
    return sim.result();
  }
  float dt = time / static_cast<float>(steps);
  for (size_t i = 0; i < steps; ++i) sim.frame(static_cast<float>(i) * dt, dt);
  return sim.result();
}

}  // namespace lx::nif
