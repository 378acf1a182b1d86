#include "formats/esm/object.h"

#include <algorithm>
#include <array>

#include <fmt/format.h>

namespace lx::esm {

namespace {
constexpr std::array<FourCC, 19> kPlaceable = {"ACTI", "ALCH", "APPA", "ARMO", "BODY", "BOOK", "CLOT",
                                               "CONT", "CREA", "DOOR", "INGR", "LIGH", "LOCK", "MISC",
                                               "NPC_", "PROB", "REPA", "STAT", "WEAP"};
}

std::span<const FourCC> Object::placeable_types() { return kPlaceable; }

bool Object::is_placeable(FourCC type) {
  return std::find(kPlaceable.begin(), kPlaceable.end(), type) != kPlaceable.end();
}

const Field* Object::find(FourCC tag) const {
  for (const Field& f : other)
    if (f.tag == tag) return &f;
  return nullptr;
}

Object Object::load(const RecordView& r) {
  if (!is_placeable(r.type()))
    throw FormatError(fmt::format("{} is not a placeable object type", r.label()), r.offset());
  Object o;
  o.type = r.type();
  o.record_flags = r.flags();
  bool have_name = false;
  for_each_subrecord(r, [&](const Subrecord& s) {
    switch (s.tag.value) {
      case FourCC("NAME").value:
        // Only the first NAME is the ID; a later one is the type's own data.
        if (!have_name) {
          o.id = s.string();
          have_name = true;
          return;
        }
        break;
      case FourCC("FNAM").value: o.name = s.string(); return;
      case FourCC("MODL").value: o.model = s.string(); return;
      case FourCC("SCRI").value: o.script = s.string(); return;
      case FourCC("ITEX").value: o.icon = s.string(); return;
      case FourCC("DELE").value: o.deleted = true; return;
      default: break;
    }
    o.other.push_back({s.tag, std::vector<uint8_t>(s.data.begin(), s.data.end())});
  });
  return o;
}

void Object::save(RecordWriter& w) const {
  w.begin(type, record_flags);
  w.zstring("NAME", id);
  if (deleted) w.u32("DELE", 0);
  if (!model.empty()) w.zstring("MODL", model);
  if (!name.empty()) w.zstring("FNAM", name);
  if (!script.empty()) w.zstring("SCRI", script);
  if (!icon.empty()) w.zstring("ITEX", icon);
  for (const Field& f : other) w.raw(f.tag, f.data);
  w.end();
}

}  // namespace lx::esm
