// describe_particles(): the parts of a File that a particle system's
// simulation reads, copied into plain data (particle_sim.h). The rules
// follow OpenMW's components/nifosg/nifloader.cpp (handleParticleSystem,
// handleParticleInitialState, handleParticleEmitter, handleParticlePrograms)
// and components/nifosg/particle.cpp (Emitter::emitParticles).
#include <algorithm>
#include <cmath>

#include "formats/nif/blocks.h"
#include "formats/nif/file.h"
#include "formats/nif/particle_sim.h"

namespace lx::nif {

namespace {

constexpr uint16_t kControllerActive = 0x8;
// NiBSPArrayController's emit modes, kept in the controller flags (OpenMW
// reads them there, so "at node" coincides with the active bit).
constexpr uint16_t kEmitAtNode = 0x8;

Vec3 normalized(Vec3 v) {
  float len = length(v);
  return len > 0 && std::isfinite(len) ? v * (1.0f / len) : Vec3{};
}

Transform inverse(const Transform& t) {
  Transform out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out.rotation.m[r][c] = t.rotation.m[c][r];
  // A zero scale has no inverse; the frame is then taken as it is.
  if (!(t.scale != 0) || !std::isfinite(t.scale)) return Transform{};
  out.scale = 1.0f / t.scale;
  out.translation = (out.rotation * t.translation) * -out.scale;
  return out;
}

// The emitter's frame in particle-system space with the scale dropped
// (Emitter::emitParticles orthonormalises emitterToPs).
Transform emitter_frame(const Transform& ps_world_inverse, const Transform& emitter_world) {
  Transform t = ps_world_inverse * emitter_world;
  t.scale = 1;
  return t;
}

// The modifiers OpenMW turns into osgParticle operators.
std::optional<ParticleModifierDesc> modifier_of(const File& f, const NiParticleModifier& m) {
  if (const auto* g = dynamic_cast<const NiParticleGrowFade*>(&m)) return GrowFadeModifier{g->grow, g->fade};
  if (const auto* g = dynamic_cast<const NiGravity*>(&m))
    return GravityModifier{g->force, g->decay, g->field_type == 1, g->position, normalized(g->direction)};
  if (const auto* b = dynamic_cast<const NiParticleBomb*>(&m))
    return BombModifier{b->decay,        b->duration,       b->delta_v,  b->start,
                        b->decay_type,   b->symmetry_type,  b->position, normalized(b->direction)};
  if (const auto* c = dynamic_cast<const NiParticleColorModifier*>(&m)) {
    const NiColorData* data = f.get(c->color_data);
    if (!data) return std::nullopt;  // OpenMW skips a colour modifier without data
    return ColorModifier{data->keys};
  }
  if (const auto* p = dynamic_cast<const NiPlanarCollider*>(&m)) {
    PlanarCollider out{p->bounce, p->height, p->width, p->position, p->x_vector, p->y_vector,
                       p->plane.normal * -1.0f, p->plane.constant};
    return out;
  }
  if (const auto* s = dynamic_cast<const NiSphericalCollider*>(&m))
    return SphericalCollider{s->bounce, s->radius, s->position};
  return std::nullopt;  // NiParticleRotation: unused by OpenMW
}

void add_chain(const File& f, Ref<NiParticleModifier> head, std::vector<ParticleModifierDesc>& out) {
  // The chain is acyclic in a checked file; the bound guards one built in code.
  for (size_t steps = 0; steps <= f.size() && !head.null() && out.size() < kMaxParticleModifiers; ++steps) {
    const NiParticleModifier* m = f.get(head);
    if (!m) break;
    if (auto d = modifier_of(f, *m)) out.push_back(std::move(*d));
    head = m->next;
  }
}

// Every NiNode at or under `index` (OpenMW's getAllNiNodes), with its
// parent's frame for the "at node" mode; the emitter's own parent is itself.
void emitter_nodes(const File& f, int32_t index, const Transform* parent, const Transform& ps_inverse,
                   const ObjectTransforms& objects, ParticleSystemDesc& d, size_t depth) {
  const auto* node = dynamic_cast<const NiNode*>(f.block(index));
  if (!node || depth > File::kMaxNodeDepth || d.emitter_frames.size() >= kMaxEmitterFrames) return;
  const auto& world = static_cast<size_t>(index) < objects.size() ? objects[static_cast<size_t>(index)] : std::nullopt;
  if (!world) return;  // not drawn
  Transform frame = emitter_frame(ps_inverse, *world);
  d.emitter_frames.push_back(frame);
  d.emitter_parents.push_back(parent ? *parent : frame);
  for (const auto& c : node->children) emitter_nodes(f, c.index, &frame, ps_inverse, objects, d, depth + 1);
}

}  // namespace

std::optional<ParticleSystemDesc> describe_particles(const File& f, int32_t block, const Transform& world,
                                                     uint16_t anim_flags, const ObjectTransforms& objects) {
  const auto* ps = dynamic_cast<const NiParticles*>(f.block(block));
  if (!ps) return std::nullopt;
  // The last active particle controller of the chain (handleParticleSystem).
  const NiParticleSystemController* ctrl = nullptr;
  int32_t ctrl_index = -1;
  Ref<NiTimeController> c = ps->controller;
  for (size_t steps = 0; steps <= f.size() && !c.null(); ++steps) {
    const NiTimeController* tc = f.get(c);
    if (!tc) break;
    if (const auto* p = dynamic_cast<const NiParticleSystemController*>(tc); p && (tc->flags & kControllerActive)) {
      ctrl = p;
      ctrl_index = c.index;
    }
    c = tc->next;
  }
  if (!ctrl) return std::nullopt;

  ParticleSystemDesc d;
  d.block = block;
  d.controller_block = ctrl_index;
  d.anim_flags = anim_flags;
  d.initial_size = ctrl->initial_size;
  d.initial_color = ctrl->initial_color;
  d.controller_flags = ctrl->flags;
  d.frequency = ctrl->frequency;
  d.phase = ctrl->phase;
  d.start_time = ctrl->start_time;
  d.stop_time = ctrl->stop_time;

  // Saved particles (handleParticleInitialState): the first num_active of
  // them, each at its data vertex, skipping dead ones and missing vertices;
  // the quota is the data's particle count, else the controller's.
  const auto* data = dynamic_cast<const NiParticlesData*>(f.block(ps->data.index));
  d.quota = std::min(data ? size_t{data->num_particles} : ctrl->particles.size(), kMaxParticlesPerSystem);
  if (data) {
    size_t active = std::min<size_t>(data->num_active, ctrl->particles.size());
    for (size_t i = 0; i < active && d.saved.size() < d.quota; ++i) {
      const ParticleInfo& p = ctrl->particles[i];
      if (!(p.life_span > 0) || p.code >= data->vertices.size()) continue;
      float size = d.initial_size * (p.code < data->sizes.size() ? data->sizes[p.code] : 1.0f);
      d.saved.push_back({data->vertices[p.code], p.velocity, std::max(0.0f, p.age), p.life_span, size});
    }
  }

  // The emitter (handleParticleEmitter): a constant rate, the birth rate
  // when use_birth_rate is set, else one that keeps the controller's
  // particle count alive over an average lifetime.
  if (!ctrl->emitter.null()) {
    d.has_emitter = true;
    d.emit_start = ctrl->emit_start_time;
    d.emit_stop = ctrl->emit_stop_time;
    float mean_life = ctrl->lifetime + ctrl->lifetime_variation / 2;
    if (ctrl->use_birth_rate & 1)
      d.birth_rate = ctrl->birth_rate;
    else if (ctrl->lifetime == 0 && ctrl->lifetime_variation == 0)
      d.birth_rate = 0;
    else
      d.birth_rate = mean_life > 0 ? static_cast<float>(ctrl->particles.size()) / mean_life : 0;
    if (!(d.birth_rate > 0) || !std::isfinite(d.birth_rate)) d.birth_rate = 0;
    d.speed_min = ctrl->speed - ctrl->speed_variation * 0.5f;
    d.speed_max = ctrl->speed + ctrl->speed_variation * 0.5f;
    d.planar = ctrl->planar_angle;
    d.planar_variation = ctrl->planar_angle_variation;
    d.declination = ctrl->declination;
    d.declination_variation = ctrl->declination_variation;
    d.lifetime = ctrl->lifetime;
    d.lifetime_variation = ctrl->lifetime_variation;
    d.box = ctrl->emitter_dimensions;
    Transform ps_inverse = inverse(world);
    bool bsp = dynamic_cast<const NiBSPArrayController*>(ctrl) != nullptr;
    if (bsp) emitter_nodes(f, ctrl->emitter.index, nullptr, ps_inverse, objects, d, 0);
    if (!bsp || !(ctrl->flags & kEmitAtNode)) d.emitter_parents.clear();
    if (d.emitter_frames.empty()) {
      // A plain emitter, or an array controller whose emitter is no NiNode.
      size_t e = static_cast<size_t>(ctrl->emitter.index);
      if (e < objects.size() && objects[e]) d.emitter_frames.push_back(emitter_frame(ps_inverse, *objects[e]));
      d.emitter_parents.clear();
    }
  }

  add_chain(f, ctrl->particle_modifier, d.modifiers);
  add_chain(f, Ref<NiParticleModifier>(ctrl->particle_collider), d.modifiers);
  return d;
}

}  // namespace lx::nif
