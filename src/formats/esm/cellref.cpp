#include "formats/esm/cellref.h"

#include <fmt/format.h>

namespace lx::esm {

uint32_t RefNum::pack() const {
  if (index > kMaxIndex)
    throw RefusedError(fmt::format("reference index {} does not fit in FRMR's 24 bits", index));
  return (static_cast<uint32_t>(master) << 24) | index;
}

namespace {

Transform read_transform(const Subrecord& s) {
  ByteReader r = s.reader();
  r.require(24);
  Transform t;
  for (float& v : t.pos) v = r.f32();
  for (float& v : t.rot) v = r.f32();
  return t;
}

void write_transform(RecordWriter& w, FourCC tag, const Transform& t) {
  w.begin_sub(tag);
  for (float v : t.pos) w.bytes().f32(v);
  for (float v : t.rot) w.bytes().f32(v);
  w.end_sub();
}

void write_string(RecordWriter& w, FourCC tag, const std::string& s) {
  if (!s.empty()) w.zstring(tag, s);
}

}  // namespace

bool CellRef::read_field(const Subrecord& s) {
  switch (s.tag.value) {
    case FourCC("NAME").value: id = s.string(); return true;
    case FourCC("UNAM").value: blocked = s.get<uint8_t>(); return true;
    case FourCC("XSCL").value: scale = s.get<float>(); return true;
    case FourCC("ANAM").value: owner = s.string(); return true;
    case FourCC("BNAM").value: global = s.string(); return true;
    case FourCC("CNAM").value: faction = s.string(); return true;
    case FourCC("INDX").value: faction_rank = s.get<int32_t>(); return true;
    case FourCC("XSOL").value: soul = s.string(); return true;
    case FourCC("XCHG").value: charge = s.get<float>(); return true;
    case FourCC("INTV").value: health = s.get<int32_t>(); return true;
    case FourCC("NAM9").value: count = s.get<int32_t>(); return true;
    case FourCC("DODT").value: door_dest = read_transform(s); return true;
    case FourCC("DNAM").value: door_dest_cell = s.string(); return true;
    case FourCC("FLTV").value: lock_level = s.get<int32_t>(); return true;
    case FourCC("KNAM").value: key = s.string(); return true;
    case FourCC("TNAM").value: trap = s.string(); return true;
    case FourCC("DELE").value: deleted = true; return true;
    case FourCC("DATA").value: pos = read_transform(s); return true;
    default: return false;
  }
}

void CellRef::save(RecordWriter& w, RefOrder order) const {
  w.u32("FRMR", ref_num.pack());
  w.zstring("NAME", id);
  if (deleted && order == RefOrder::kOpenMw) {
    w.u32("DELE", 0);
    return;
  }
  if (blocked) w.u8("UNAM", *blocked);
  if (scale) w.f32("XSCL", *scale);
  write_string(w, "ANAM", owner);
  write_string(w, "BNAM", global);
  write_string(w, "CNAM", faction);
  if (faction_rank) w.i32("INDX", *faction_rank);
  write_string(w, "XSOL", soul);
  if (charge) w.f32("XCHG", *charge);
  if (health) w.i32("INTV", *health);
  if (count) w.i32("NAM9", *count);
  if (door_dest) write_transform(w, "DODT", *door_dest);
  write_string(w, "DNAM", door_dest_cell);
  if (lock_level) w.i32("FLTV", *lock_level);
  write_string(w, "KNAM", key);
  write_string(w, "TNAM", trap);
  if (deleted) w.u32("DELE", 0);
  write_transform(w, "DATA", pos);
}

}  // namespace lx::esm
