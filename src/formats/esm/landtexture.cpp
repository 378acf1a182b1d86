#include "formats/esm/landtexture.h"

namespace lx::esm {

LandTexture LandTexture::load(const RecordView& r) {
  LandTexture t;
  t.record_flags = r.flags();
  for_each_subrecord(r, [&](const Subrecord& s) {
    switch (s.tag.value) {
      case FourCC("NAME").value: t.id = s.string(); break;
      case FourCC("INTV").value: t.index = s.get<uint32_t>(); break;
      case FourCC("DATA").value: t.texture = s.string(); break;
      case FourCC("DELE").value: t.deleted = true; break;
      default: break;
    }
  });
  return t;
}

void LandTexture::save(RecordWriter& w) const {
  w.begin(kType, record_flags);
  w.zstring("NAME", id);
  if (deleted) w.u32("DELE", 0);
  w.u32("INTV", index);
  w.zstring("DATA", texture);
  w.end();
}

}  // namespace lx::esm
