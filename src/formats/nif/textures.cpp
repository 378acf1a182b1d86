#include "formats/nif/textures.h"

#include "formats/nif/blocks.h"
#include "formats/nif/stream.h"

namespace lx::nif {

namespace {

template <class S>
void tex_desc(S& s, TexDesc& d) {
  s.ref(d.source);
  s.u32(d.clamp_mode);
  s.u32(d.filter_mode);
  s.u32(d.uv_set);
  s.i16(d.ps2_l);
  s.i16(d.ps2_k);
  s.u16(d.unknown);
}

// The source fields NiSourceTexture and NiBltSource share: a file name, or
// a link to embedded pixels.
template <class S>
void texture_source(S& s, uint8_t& use_external, std::string& file_name, uint8_t& use_internal,
                    Ref<NiPixelData>& pixel_data) {
  s.u8(use_external);
  if (use_external) {
    s.str(file_name);
  } else {
    s.u8(use_internal);
    if (use_internal) s.ref(pixel_data);
  }
}

}  // namespace

template <class S>
void NiTexturingProperty::fields(S& s) {
  NiProperty::fields(s);
  s.u32(apply_mode);
  // OpenMW reads as many maps as the count says; nif.xml always reads the
  // first five. The two agree for every count Morrowind files use (7).
  s.each(maps, u32_count, 4, [&](Map& m) {
    s.u32(m.has);
    if (!m.has) return;
    tex_desc(s, m.desc);
    if (&m - maps.data() == kBump) {
      s.f32(m.luma_scale);
      s.f32(m.luma_offset);
      s.pod(m.bump_matrix);
    }
  });
}
LX_NIF_DEFINE(NiTexturingProperty)

template <class S>
void NiTexture::fields(S& s) {
  NiObjectNET::fields(s);
}

template <class S>
void NiSourceTexture::fields(S& s) {
  NiTexture::fields(s);
  texture_source(s, use_external, file_name, use_internal, pixel_data);
  s.u32(pixel_layout);
  s.u32(use_mipmaps);
  s.u32(alpha_format);
  s.u8(is_static);
}
LX_NIF_DEFINE(NiSourceTexture)

template <class S>
void NiPixelData::fields(S& s) {
  s.u32(pixel_format);
  for (uint32_t& m : masks) s.u32(m);
  s.u32(bits_per_pixel);
  for (uint8_t& b : fast_compare) s.u8(b);
  s.ref(palette);
  uint32_t num_mipmaps = count_of<uint32_t>(mipmaps);
  s.u32(num_mipmaps);
  s.u32(bytes_per_pixel);
  s.pods(mipmaps, num_mipmaps);
  s.pods(pixels, u32_count);
}
LX_NIF_DEFINE(NiPixelData)

template <class S>
void NiPalette::fields(S& s) {
  // The entry count is stored (16 or 256 in practice) and that many
  // entries follow, whatever nif.xml's fixed 16/256 suggests.
  s.u8(has_alpha);
  s.pods(entries, u32_count);
}
LX_NIF_DEFINE(NiPalette)

template <class S>
void NiBltSource::fields(S& s) {
  texture_source(s, use_external, file_name, use_internal, pixel_data);
}
LX_NIF_DEFINE(NiBltSource)

}  // namespace lx::nif
