#include "formats/nif/extra_data.h"

#include "formats/nif/blocks.h"
#include "formats/nif/stream.h"

namespace lx::nif {

template <class S>
void NiExtraData::fields(S& s) {
  s.ref(next);
  s.u32(num_bytes);
}

template <class S>
void NiBinaryExtraData::fields(S& s) {
  NiExtraData::fields(s);
  s.pods(payload, num_bytes);
}

void NiGenericExtraData::read(NifIn& in) { fields(in); }
void NiGenericExtraData::write(NifOut& out) const { const_cast<NiGenericExtraData*>(this)->fields(out); }
void NiGenericExtraData::check_links(LinkCheck& check) { fields(check); }
LX_NIF_DEFINE(BrickNiExtraData)
LX_NIF_DEFINE(TES3ObjectExtraData)

template <class S>
void NiStringExtraData::fields(S& s) {
  NiExtraData::fields(s);
  s.str(value);
}
LX_NIF_DEFINE(NiStringExtraData)

template <class S>
void NiTextKeyExtraData::fields(S& s) {
  NiExtraData::fields(s);
  s.each(keys, u32_count, 8, [&](TextKey& k) {
    s.f32(k.time);
    s.str(k.text);
  });
}
LX_NIF_DEFINE(NiTextKeyExtraData)

template <class S>
void NiVertWeightsExtraData::fields(S& s) {
  NiExtraData::fields(s);
  s.pods(weights, u16_count);
}
LX_NIF_DEFINE(NiVertWeightsExtraData)

}  // namespace lx::nif
