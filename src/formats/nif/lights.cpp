#include "formats/nif/lights.h"

#include "formats/nif/blocks.h"
#include "formats/nif/stream.h"

namespace lx::nif {

template <class S>
void NiDynamicEffect::fields(S& s) {
  NiAVObject::fields(s);
  s.pods(affected_nodes, u32_count);
}

template <class S>
void NiLight::fields(S& s) {
  NiDynamicEffect::fields(s);
  s.f32(dimmer);
  s.pod(ambient);
  s.pod(diffuse);
  s.pod(specular);
}
LX_NIF_DEFINE(NiAmbientLight)
LX_NIF_DEFINE(NiDirectionalLight)

template <class S>
void NiPointLight::fields(S& s) {
  NiLight::fields(s);
  s.f32(constant_attenuation);
  s.f32(linear_attenuation);
  s.f32(quadratic_attenuation);
}
LX_NIF_DEFINE(NiPointLight)

template <class S>
void NiSpotLight::fields(S& s) {
  NiPointLight::fields(s);
  s.f32(outer_spot_angle);
  s.f32(exponent);
}
LX_NIF_DEFINE(NiSpotLight)

template <class S>
void NiTextureEffect::fields(S& s) {
  NiDynamicEffect::fields(s);
  s.pod(projection_matrix);
  s.pod(projection_translation);
  s.u32(filter_mode);
  s.u32(clamp_mode);
  s.u32(texture_type);
  s.u32(coordinate_generation);
  s.ref(source);
  s.u8(enable_plane);
  s.pod(plane);
  s.i16(ps2_l);
  s.i16(ps2_k);
  s.u16(unknown);
}
LX_NIF_DEFINE(NiTextureEffect)

}  // namespace lx::nif
