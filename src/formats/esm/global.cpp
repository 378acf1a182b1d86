#include "formats/esm/global.h"

namespace lx::esm {

Global Global::load(const RecordView& r) {
  Global g;
  g.record_flags = r.flags();
  for_each_subrecord(r, [&](const Subrecord& s) {
    switch (s.tag.value) {
      case FourCC("NAME").value: g.id = s.string(); break;
      case FourCC("FNAM").value: g.kind = static_cast<char>(s.get<uint8_t>()); break;
      case FourCC("FLTV").value: g.value = s.get<float>(); break;
      case FourCC("DELE").value: g.deleted = true; break;
      default: break;
    }
  });
  return g;
}

void Global::save(RecordWriter& w) const {
  w.begin(kType, record_flags);
  w.zstring("NAME", id);
  if (deleted) w.u32("DELE", 0);
  w.u8("FNAM", static_cast<uint8_t>(kind));
  w.f32("FLTV", value);
  w.end();
}

}  // namespace lx::esm
