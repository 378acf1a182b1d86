#include "formats/nif/controllers.h"

#include "formats/nif/blocks.h"
#include "formats/nif/stream.h"

namespace lx::nif {

template <class S>
void NiTimeController::fields(S& s) {
  s.ref(next);
  s.u16(flags);
  s.f32(frequency);
  s.f32(phase);
  s.f32(start_time);
  s.f32(stop_time);
  s.ptr(target);
}
LX_NIF_INSTANTIATE(NiTimeController)

// Most controllers add nothing but a link to their data.
#define LX_NIF_DATA_CONTROLLER(Name) \
  template <class S>                 \
  void Name::fields(S& s) {          \
    NiTimeController::fields(s);     \
    s.ref(data);                     \
  }                                  \
  LX_NIF_DEFINE(Name)

LX_NIF_DATA_CONTROLLER(NiKeyframeController)
LX_NIF_DATA_CONTROLLER(NiAlphaController)
LX_NIF_DATA_CONTROLLER(NiRollController)
LX_NIF_DATA_CONTROLLER(NiLightColorController)
LX_NIF_DATA_CONTROLLER(NiMaterialColorController)
LX_NIF_DATA_CONTROLLER(NiVisController)

template <class S>
void NiUVController::fields(S& s) {
  NiTimeController::fields(s);
  s.u16(uv_set);
  s.ref(data);
}
LX_NIF_DEFINE(NiUVController)

template <class S>
void NiFlipController::fields(S& s) {
  NiTimeController::fields(s);
  s.u32(texture_slot);
  s.f32(accum_time);
  s.f32(delta);
  s.refs(sources, u32_count);
}
LX_NIF_DEFINE(NiFlipController)

template <class S>
void NiGeomMorpherController::fields(S& s) {
  NiTimeController::fields(s);
  s.ref(data);
  s.u8(always_update);
}
LX_NIF_DEFINE(NiGeomMorpherController)

template <class S>
void NiLookAtController::fields(S& s) {
  NiTimeController::fields(s);
  s.ptr(look_at);
}
LX_NIF_DEFINE(NiLookAtController)

template <class S>
void NiPathController::fields(S& s) {
  NiTimeController::fields(s);
  s.i32(bank_direction);
  s.f32(max_bank_angle);
  s.f32(smoothing);
  s.i16(follow_axis);
  s.ref(path_data);
  s.ref(percent_data);
}
LX_NIF_DEFINE(NiPathController)

template <class S>
void NiKeyframeManager::fields(S& s) {
  NiTimeController::fields(s);
  s.each(sequences, u32_count, 13, [&](Sequence& q) {
    s.str(q.name);
    s.u8(q.has_external);
    if (q.has_external) {
      s.str(q.file_name);
    } else {
      s.i32(q.internal[0]);
      s.i32(q.internal[1]);
    }
    s.each(q.entries, u32_count, 8, [&](Sequence::Entry& e) {
      s.str(e.name);
      s.i32(e.controller);
    });
  });
}
LX_NIF_DEFINE(NiKeyframeManager)

}  // namespace lx::nif
