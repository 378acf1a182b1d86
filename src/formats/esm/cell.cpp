#include "formats/esm/cell.h"

#include <algorithm>
#include <tuple>
#include <unordered_map>
#include <utility>

namespace lx::esm {

namespace {

bool read_header_field(Cell& c, const Subrecord& s) {
  switch (s.tag.value) {
    case FourCC("NAME").value: c.name = s.string(); return true;
    case FourCC("DATA").value: {
      ByteReader r = s.reader();
      c.flags = r.u32();
      c.grid_x = r.i32();
      c.grid_y = r.i32();
      return true;
    }
    case FourCC("RGNN").value: c.region = s.string(); return true;
    case FourCC("NAM5").value: c.map_color = s.get<uint32_t>(); return true;
    case FourCC("WHGT").value:
      c.water_height = s.get<float>();
      c.water_height_as_int = false;
      return true;
    case FourCC("INTV").value:
      c.water_height = static_cast<float>(s.get<int32_t>());
      c.water_height_as_int = true;
      return true;
    case FourCC("AMBI").value: {
      // Some editors pad AMBI: read 16 bytes, ignore the rest.
      ByteReader r = s.reader();
      CellAmbient a;
      a.ambient = r.u32();
      a.sunlight = r.u32();
      a.fog = r.u32();
      a.fog_density = r.f32();
      c.ambient = a;
      return true;
    }
    case FourCC("DELE").value: c.deleted = true; return true;
    default: return false;
  }
}

void write_move(RecordWriter& w, RefNum ref, const MoveTarget& t) {
  w.u32("MVRF", ref.pack());
  if (t.interior) {
    w.zstring("CNAM", t.cell);
  } else {
    w.begin_sub("CNDT");
    w.bytes().i32(t.grid_x);
    w.bytes().i32(t.grid_y);
    w.end_sub();
  }
}

}  // namespace

Cell Cell::load(const RecordView& r) {
  Cell c;
  c.record_flags = r.flags();
  bool in_refs = false;    // past the header fields
  bool after_nam0 = false;
  CellRef* cur = nullptr;  // the block being read
  std::optional<MovedRef> move;  // an MVRF whose CNDT/CNAM may follow
  std::vector<MovedRef> moves;
  for_each_subrecord(r, [&](const Subrecord& s) {
    switch (s.tag.value) {
      case FourCC("FRMR").value:
        in_refs = true;
        if (move) moves.push_back(*std::exchange(move, std::nullopt));
        cur = &c.refs.emplace_back();
        cur->ref_num = RefNum::unpack(s.get<uint32_t>());
        cur->persistent = !after_nam0;
        return;
      case FourCC("MVRF").value:
        in_refs = true;
        cur = nullptr;
        if (move) moves.push_back(*move);
        move = MovedRef{RefNum::unpack(s.get<uint32_t>()), {}};
        return;
      case FourCC("NAM0").value:
        in_refs = true;
        cur = nullptr;
        after_nam0 = true;
        c.temporary_count = s.get<uint32_t>();
        return;
      default: break;
    }
    if (move && !cur) {
      if (s.tag == FourCC("CNDT")) {
        ByteReader b = s.reader();
        move->target.interior = false;
        move->target.grid_x = b.i32();
        move->target.grid_y = b.i32();
        return;
      }
      if (s.tag == FourCC("CNAM")) {
        move->target.interior = true;
        move->target.cell = s.string();
        return;
      }
    }
    if (cur) {
      cur->read_field(s);  // unknown fields in a block are skipped
    } else if (!in_refs) {
      read_header_field(c, s);
    }
  });
  if (move) moves.push_back(*move);
  if (!moves.empty()) {
    // Attach each move to its reference's block, wherever in the cell it is.
    std::unordered_map<uint32_t, size_t> by_ref;
    for (size_t i = 0; i < c.refs.size(); ++i) by_ref.emplace(c.refs[i].ref_num.pack(), i);
    for (MovedRef& m : moves) {
      auto it = by_ref.find(m.ref_num.pack());
      if (it != by_ref.end())
        c.refs[it->second].moved = std::move(m.target);
      else
        c.unresolved_moves.push_back(std::move(m));
    }
  }
  return c;
}

void Cell::save(RecordWriter& w, RefOrder order) const {
  w.begin(kType, record_flags);
  w.zstring("NAME", name);
  w.begin_sub("DATA");
  w.bytes().u32(flags);
  w.bytes().i32(grid_x);
  w.bytes().i32(grid_y);
  w.end_sub();
  if (!region.empty()) w.zstring("RGNN", region);
  if (map_color) w.u32("NAM5", *map_color);
  if (water_height) {
    if (water_height_as_int)
      w.i32("INTV", static_cast<int32_t>(*water_height));
    else
      w.f32("WHGT", *water_height);
  }
  if (ambient) {
    w.begin_sub("AMBI");
    w.bytes().u32(ambient->ambient);
    w.bytes().u32(ambient->sunlight);
    w.bytes().u32(ambient->fog);
    w.bytes().f32(ambient->fog_density);
    w.end_sub();
  }
  if (deleted) w.u32("DELE", 0);
  size_t temporaries = 0;
  for (const CellRef& ref : refs) temporaries += !ref.persistent;
  auto write_ref = [&](const CellRef& ref) {
    if (ref.moved) write_move(w, ref.ref_num, *ref.moved);
    ref.save(w, order);
  };
  for (const CellRef& ref : refs)
    if (ref.persistent) write_ref(ref);
  if (temporaries > 0) {
    w.u32("NAM0", static_cast<uint32_t>(temporaries));
    for (const CellRef& ref : refs)
      if (!ref.persistent) write_ref(ref);
  }
  for (const MovedRef& m : unresolved_moves) write_move(w, m.ref_num, m.target);
  w.end();
}

void Cell::sort_refs() {
  std::stable_sort(refs.begin(), refs.end(), [](const CellRef& a, const CellRef& b) {
    auto key = [](const CellRef& r) {
      uint32_t m = r.ref_num.master == 0 ? UINT32_MAX : r.ref_num.master;
      return std::tuple(!r.persistent, m, r.ref_num.index);
    };
    return key(a) < key(b);
  });
}

}  // namespace lx::esm
