#include "formats/nif/particles.h"

#include "formats/nif/blocks.h"
#include "formats/nif/stream.h"

namespace lx::nif {

static_assert(sizeof(ParticleInfo) == 40, "ParticleInfo must match its 40 bytes on disk");

template <class S>
void NiParticles::fields(S& s) {
  NiGeometry::fields(s);
  s.template expect<NiParticlesData>(data);
}
LX_NIF_DEFINE(NiParticles)
LX_NIF_DEFINE(NiAutoNormalParticles)
LX_NIF_DEFINE(NiRotatingParticles)

template <class S>
void NiParticlesData::fields(S& s) {
  NiGeometryData::fields(s);
  s.u16(num_particles);
  s.f32(particle_radius);
  s.u16(num_active);
  s.u32(has_sizes);
  if (has_sizes) s.pods(sizes, num_vertices);
}
LX_NIF_DEFINE(NiParticlesData)
LX_NIF_DEFINE(NiAutoNormalParticlesData)

template <class S>
void NiRotatingParticlesData::fields(S& s) {
  NiParticlesData::fields(s);
  s.u32(has_rotations);
  if (has_rotations) s.pods(rotations, num_vertices);
}
LX_NIF_DEFINE(NiRotatingParticlesData)

template <class S>
void NiEmitterModifier::fields(S&) {}
LX_NIF_DEFINE(NiEmitterModifier)

template <class S>
void NiParticleSystemController::fields(S& s) {
  NiTimeController::fields(s);
  s.f32(speed);
  s.f32(speed_variation);
  s.f32(declination);
  s.f32(declination_variation);
  s.f32(planar_angle);
  s.f32(planar_angle_variation);
  s.pod(initial_normal);
  s.pod(initial_color);
  s.f32(initial_size);
  s.f32(emit_start_time);
  s.f32(emit_stop_time);
  s.u8(reset_particle_system);
  s.f32(birth_rate);
  s.f32(lifetime);
  s.f32(lifetime_variation);
  s.u8(use_birth_rate);
  s.u8(spawn_on_death);
  s.pod(emitter_dimensions);
  s.ptr(emitter);
  s.u16(num_spawn_generations);
  s.f32(percentage_spawned);
  s.u16(spawn_multiplier);
  s.f32(spawn_speed_chaos);
  s.f32(spawn_direction_chaos);
  uint16_t num_particles = count_of<uint16_t>(particles);
  s.u16(num_particles);
  s.u16(num_valid);
  s.pods(particles, num_particles);
  s.ref(emitter_modifier);
  s.ref(particle_modifier);
  s.ref(particle_collider);
  s.u8(static_target_bound);
}
LX_NIF_DEFINE(NiParticleSystemController)
LX_NIF_DEFINE(NiBSPArrayController)

template <class S>
void NiParticleModifier::fields(S& s) {
  s.ref(next);
  s.ptr(controller);
}

template <class S>
void NiGravity::fields(S& s) {
  NiParticleModifier::fields(s);
  s.f32(decay);
  s.f32(force);
  s.u32(field_type);
  s.pod(position);
  s.pod(direction);
}
LX_NIF_DEFINE(NiGravity)

template <class S>
void NiParticleBomb::fields(S& s) {
  NiParticleModifier::fields(s);
  s.f32(decay);
  s.f32(duration);
  s.f32(delta_v);
  s.f32(start);
  s.u32(decay_type);
  s.u32(symmetry_type);
  s.pod(position);
  s.pod(direction);
}
LX_NIF_DEFINE(NiParticleBomb)

template <class S>
void NiParticleColorModifier::fields(S& s) {
  NiParticleModifier::fields(s);
  s.ref(color_data);
}
LX_NIF_DEFINE(NiParticleColorModifier)

template <class S>
void NiParticleGrowFade::fields(S& s) {
  NiParticleModifier::fields(s);
  s.f32(grow);
  s.f32(fade);
}
LX_NIF_DEFINE(NiParticleGrowFade)

template <class S>
void NiParticleRotation::fields(S& s) {
  NiParticleModifier::fields(s);
  s.u8(random_initial_axis);
  s.pod(initial_axis);
  s.f32(rotation_speed);
}
LX_NIF_DEFINE(NiParticleRotation)

template <class S>
void NiParticleCollider::fields(S& s) {
  NiParticleModifier::fields(s);
  s.f32(bounce);
}

template <class S>
void NiPlanarCollider::fields(S& s) {
  NiParticleCollider::fields(s);
  s.f32(height);
  s.f32(width);
  s.pod(position);
  s.pod(x_vector);
  s.pod(y_vector);
  s.pod(plane);
}
LX_NIF_DEFINE(NiPlanarCollider)

template <class S>
void NiSphericalCollider::fields(S& s) {
  NiParticleCollider::fields(s);
  s.f32(radius);
  s.pod(position);
}
LX_NIF_DEFINE(NiSphericalCollider)

}  // namespace lx::nif
