#include "formats/esm/light.h"

namespace lx::esm {

Light Light::load(const RecordView& r) {
  Light l;
  l.record_flags = r.flags();
  for_each_subrecord(r, [&](const Subrecord& s) {
    switch (s.tag.value) {
      case FourCC("NAME").value: l.id = s.string(); break;
      case FourCC("MODL").value: l.model = s.string(); break;
      case FourCC("FNAM").value: l.name = s.string(); break;
      case FourCC("ITEX").value: l.icon = s.string(); break;
      case FourCC("SNAM").value: l.sound = s.string(); break;
      case FourCC("SCRI").value: l.script = s.string(); break;
      case FourCC("DELE").value: l.deleted = true; break;
      case FourCC("LHDT").value: {
        ByteReader b = s.reader();
        b.require(24, "LHDT");
        l.weight = b.f32();
        l.value = b.i32();
        l.time = b.i32();
        l.radius = b.i32();
        l.color = b.u32();
        l.flags = b.u32();
        break;
      }
      default: break;
    }
  });
  return l;
}

void Light::save(RecordWriter& w) const {
  w.begin(kType, record_flags);
  w.zstring("NAME", id);
  if (deleted) w.u32("DELE", 0);
  if (!model.empty()) w.zstring("MODL", model);
  if (!name.empty()) w.zstring("FNAM", name);
  if (!icon.empty()) w.zstring("ITEX", icon);
  w.begin_sub("LHDT");
  ByteWriter& b = w.bytes();
  b.f32(weight);
  b.i32(value);
  b.i32(time);
  b.i32(radius);
  b.u32(color);
  b.u32(flags);
  w.end_sub();
  if (!script.empty()) w.zstring("SCRI", script);
  if (!sound.empty()) w.zstring("SNAM", sound);
  w.end();
}

}  // namespace lx::esm
