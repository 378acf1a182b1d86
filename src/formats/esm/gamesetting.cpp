#include "formats/esm/gamesetting.h"

namespace lx::esm {

GameSetting GameSetting::load(const RecordView& r) {
  GameSetting g;
  g.record_flags = r.flags();
  for_each_subrecord(r, [&](const Subrecord& s) {
    switch (s.tag.value) {
      case FourCC("NAME").value: g.id = s.string(); break;
      case FourCC("STRV").value: g.value = s.string(); break;  // may lack its NUL, or be empty
      case FourCC("INTV").value: g.value = s.get<int32_t>(); break;
      case FourCC("FLTV").value: g.value = s.get<float>(); break;
      case FourCC("DELE").value: g.deleted = true; break;
      default: break;
    }
  });
  return g;
}

void GameSetting::save(RecordWriter& w) const {
  w.begin(kType, record_flags);
  w.zstring("NAME", id);
  if (deleted) w.u32("DELE", 0);
  if (auto* s = std::get_if<std::string>(&value)) w.zstring("STRV", *s);
  if (auto* i = std::get_if<int32_t>(&value)) w.i32("INTV", *i);
  if (auto* f = std::get_if<float>(&value)) w.f32("FLTV", *f);
  w.end();
}

}  // namespace lx::esm
