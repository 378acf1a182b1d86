#include "formats/nif/properties.h"

#include "formats/nif/blocks.h"
#include "formats/nif/stream.h"

namespace lx::nif {

template <class S>
void NiProperty::fields(S& s) {
  NiObjectNET::fields(s);
  s.u16(flags);
}
LX_NIF_INSTANTIATE(NiProperty)

template <class S>
void NiAlphaProperty::fields(S& s) {
  NiProperty::fields(s);
  s.u8(threshold);
}
LX_NIF_DEFINE(NiAlphaProperty)

template <class S>
void NiMaterialProperty::fields(S& s) {
  NiProperty::fields(s);
  s.pod(ambient);
  s.pod(diffuse);
  s.pod(specular);
  s.pod(emissive);
  s.f32(glossiness);
  s.f32(alpha);
}
LX_NIF_DEFINE(NiMaterialProperty)

template <class S>
void NiVertexColorProperty::fields(S& s) {
  NiProperty::fields(s);
  s.u32(vertex_mode);
  s.u32(lighting_mode);
}
LX_NIF_DEFINE(NiVertexColorProperty)

LX_NIF_DEFINE(NiZBufferProperty)
LX_NIF_DEFINE(NiSpecularProperty)
LX_NIF_DEFINE(NiWireframeProperty)
LX_NIF_DEFINE(NiDitherProperty)
LX_NIF_DEFINE(NiShadeProperty)

template <class S>
void NiStencilProperty::fields(S& s) {
  NiProperty::fields(s);
  s.u8(enabled);
  s.u32(function);
  s.u32(reference);
  s.u32(mask);
  s.u32(fail_action);
  s.u32(z_fail_action);
  s.u32(pass_action);
  s.u32(draw_mode);
}
LX_NIF_DEFINE(NiStencilProperty)

template <class S>
void NiFogProperty::fields(S& s) {
  NiProperty::fields(s);
  s.f32(depth);
  s.pod(color);
}
LX_NIF_DEFINE(NiFogProperty)

}  // namespace lx::nif
