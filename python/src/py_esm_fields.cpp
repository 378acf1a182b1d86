// TypedRecord -> dict, one function per record family. The decoding itself is
// esm::decode's (formats/esm/decode.h), the same call `lx esm dump` makes;
// this file only chooses Python values for the decoded structs.
#include "py_esm_fields.h"

#include "core/strings.h"

namespace lx::python {

namespace {

using namespace lx::esm;

struct Conv {
  CodePage cp;
  py::str t(std::string_view s) const { return text(s, cp); }
};

py::tuple rgb(uint32_t c) { return py::make_tuple(c & 0xFF, (c >> 8) & 0xFF, (c >> 16) & 0xFF); }
py::tuple vec3(const std::array<float, 3>& v) { return py::make_tuple(num(v[0]), num(v[1]), num(v[2])); }
py::dict ref_num(const RefNum& n) {
  py::dict d;
  d["master"] = n.master;
  d["index"] = n.index;
  return d;
}

py::dict ref_fields(const CellRef& r, const Conv& c) {
  py::dict d;
  d["ref_num"] = ref_num(r.ref_num);
  d["id"] = c.t(r.id);
  d["pos"] = vec3(r.pos.pos);
  d["rot"] = vec3(r.pos.rot);
  d["persistent"] = r.persistent;
  // Optional fields only when present, as in the JSON dump: most references
  // carry none of them, and a dict of Nones would hide which ones are set.
  auto str = [&](const char* k, const std::string& v) {
    if (!v.empty()) d[k] = c.t(v);
  };
  if (r.scale) d["scale"] = num(*r.scale);
  if (r.blocked) d["blocked"] = *r.blocked;
  str("owner", r.owner);
  str("global", r.global);
  str("faction", r.faction);
  if (r.faction_rank) d["faction_rank"] = *r.faction_rank;
  str("soul", r.soul);
  if (r.charge) d["charge"] = num(*r.charge);
  if (r.health) d["health"] = *r.health;
  if (r.count) d["count"] = *r.count;
  if (r.door_dest) {
    py::dict dest;
    dest["pos"] = vec3(r.door_dest->pos);
    dest["rot"] = vec3(r.door_dest->rot);
    d["door_dest"] = dest;
  }
  str("door_dest_cell", r.door_dest_cell);
  if (r.lock_level) d["lock_level"] = *r.lock_level;
  str("key", r.key);
  str("trap", r.trap);
  if (r.deleted) d["deleted"] = true;
  if (r.moved) {
    py::dict m;
    if (r.moved->interior)
      m["cell"] = c.t(r.moved->cell);
    else
      m["grid"] = py::make_tuple(r.moved->grid_x, r.moved->grid_y);
    d["moved"] = m;
  }
  return d;
}

py::dict cell_fields(const Cell& cell, const Conv& c) {
  py::dict d;
  d["name"] = c.t(cell.name);
  d["flags"] = cell.flags;
  d["interior"] = cell.interior();
  d["grid"] = py::make_tuple(cell.grid_x, cell.grid_y);
  d["deleted"] = cell.deleted;
  if (!cell.region.empty()) d["region"] = c.t(cell.region);
  if (cell.map_color) d["map_color"] = rgb(*cell.map_color);
  if (cell.water_height) d["water_height"] = num(*cell.water_height);
  if (cell.ambient) {
    py::dict a;
    a["ambient"] = rgb(cell.ambient->ambient);
    a["sunlight"] = rgb(cell.ambient->sunlight);
    a["fog"] = rgb(cell.ambient->fog);
    a["fog_density"] = num(cell.ambient->fog_density);
    d["ambient"] = a;
  }
  if (cell.temporary_count) d["temporary_count"] = *cell.temporary_count;
  py::list refs;
  for (const CellRef& r : cell.refs) refs.append(ref_fields(r, c));
  d["refs"] = refs;
  if (!cell.unresolved_moves.empty()) {
    py::list moves;
    for (const MovedRef& m : cell.unresolved_moves) {
      py::dict e;
      e["ref_num"] = ref_num(m.ref_num);
      e["grid"] = py::make_tuple(m.target.grid_x, m.target.grid_y);
      e["cell"] = c.t(m.target.cell);
      moves.append(e);
    }
    d["unresolved_moves"] = moves;
  }
  return d;
}

// The grids as arrays indexed [y][x], row 0 the southern edge (land.h's
// order), so that heights[y, x] is the vertex x east, y north.
py::dict land_fields(const Land& l) {
  py::dict d;
  d["grid"] = py::make_tuple(l.grid_x, l.grid_y);
  d["flags"] = l.flags;
  d["heights_valid"] = l.heights_valid();
  d["colors_valid"] = l.colors_valid();
  d["textures_valid"] = l.textures_valid();
  d["deleted"] = l.deleted;
  if (l.heights) {
    auto h = l.heights->decode();
    py::array_t<float> a({kLandSide, kLandSide});
    std::memcpy(a.mutable_data(), h.data(), sizeof h);
    d["height_offset"] = num(l.heights->offset);
    d["heights"] = a;  // world units
  }
  if (l.normals.size() == kLandVertices * 3) {
    py::array_t<int8_t> a({kLandSide, kLandSide, 3});
    std::memcpy(a.mutable_data(), l.normals.data(), l.normals.size());
    d["normals"] = a;
  }
  if (l.colors_valid()) {
    py::array_t<uint8_t> a({kLandSide, kLandSide, 3});
    std::memcpy(a.mutable_data(), l.colors.data(), l.colors.size());
    d["colors"] = a;
  }
  if (l.world_map.size() == 81) {
    py::array_t<int8_t> a({9, 9});
    std::memcpy(a.mutable_data(), l.world_map.data(), 81);
    d["world_map"] = a;
  }
  if (l.textures) {
    py::array_t<uint16_t> a({kLandTextureSide, kLandTextureSide});
    std::memcpy(a.mutable_data(), l.textures->data(), sizeof *l.textures);
    d["textures"] = a;
  }
  return d;
}

py::dict light_fields(const Light& l, const Conv& c) {
  static constexpr std::pair<uint32_t, const char*> kNames[] = {{light_flags::kDynamic, "dynamic"},
                                                                {light_flags::kCanCarry, "can_carry"},
                                                                {light_flags::kNegative, "negative"},
                                                                {light_flags::kFlicker, "flicker"},
                                                                {light_flags::kFire, "fire"},
                                                                {light_flags::kOffByDefault, "off_by_default"},
                                                                {light_flags::kFlickerSlow, "flicker_slow"},
                                                                {light_flags::kPulse, "pulse"},
                                                                {light_flags::kPulseSlow, "pulse_slow"}};
  py::list names;
  for (auto [bit, name] : kNames)
    if (l.flags & bit) names.append(name);
  py::dict d;
  d["id"] = c.t(l.id);
  d["name"] = c.t(l.name);
  d["model"] = c.t(l.model);
  d["icon"] = c.t(l.icon);
  d["sound"] = c.t(l.sound);
  d["script"] = c.t(l.script);
  d["weight"] = num(l.weight);
  d["value"] = l.value;
  d["time"] = l.time;
  d["radius"] = l.radius;
  d["color"] = rgb(l.color);
  d["flags"] = l.flags;
  d["flag_names"] = names;
  d["deleted"] = l.deleted;
  return d;
}

py::dict object_fields(const Object& o, const Conv& c) {
  // The subrecords the generic decoder keeps undecoded (NPDT, AI packages,
  // inventories...) go out as raw bytes in file order.
  py::list other;
  for (const Field& f : o.other)
    other.append(py::make_tuple(printable(f.tag.str()), as_bytes(Bytes(f.data.data(), f.data.size()))));
  py::dict d;
  d["id"] = c.t(o.id);
  d["name"] = c.t(o.name);
  d["model"] = c.t(o.model);
  d["script"] = c.t(o.script);
  d["icon"] = c.t(o.icon);
  d["deleted"] = o.deleted;
  d["other"] = other;
  return d;
}

py::dict region_fields(const Region& g, const Conv& c) {
  py::list sounds;
  for (const RegionSound& s : g.sounds) {
    py::dict e;
    e["sound"] = c.t(s.sound);
    e["chance"] = s.chance;
    sounds.append(e);
  }
  py::dict d;
  d["id"] = c.t(g.id);
  d["name"] = c.t(g.name);
  d["weather"] = py::list(py::cast(g.weather));
  d["sleep_creature"] = c.t(g.sleep_creature);
  d["sounds"] = sounds;
  d["deleted"] = g.deleted;
  if (g.map_color) d["map_color"] = rgb(*g.map_color);
  return d;
}

py::dict setting_fields(const GameSetting& g, const Conv& c) {
  py::dict d;
  d["id"] = c.t(g.id);
  if (auto* s = std::get_if<std::string>(&g.value)) {
    d["value"] = c.t(*s);
    d["value_type"] = "string";
  } else if (auto* i = std::get_if<int32_t>(&g.value)) {
    d["value"] = *i;
    d["value_type"] = "int";
  } else if (auto* f = std::get_if<float>(&g.value)) {
    d["value"] = num(*f);
    d["value_type"] = "float";
  } else {
    d["value"] = py::none();
    d["value_type"] = "none";
  }
  d["deleted"] = g.deleted;
  return d;
}

}  // namespace

py::dict header_fields(const Header& h, CodePage cp) {
  Conv c{cp};
  py::list masters;
  for (const Master& m : h.masters) {
    py::dict e;
    e["name"] = c.t(m.name);
    e["size"] = m.size;
    masters.append(e);
  }
  py::dict d;
  d["version"] = num(h.version);
  d["type"] = std::string(file_type_name(h.file_type));
  d["file_type"] = h.file_type;
  d["author"] = c.t(h.author);
  d["description"] = c.t(h.description);
  d["hedr_record_count"] = h.record_count;
  d["masters"] = masters;
  return d;
}

py::dict typed_fields(const TypedRecord& rec, CodePage cp) {
  Conv c{cp};
  struct Visitor {
    const Conv& c;
    py::dict operator()(const Header& h) { return header_fields(h, c.cp); }
    py::dict operator()(const Cell& x) { return cell_fields(x, c); }
    py::dict operator()(const Land& x) { return land_fields(x); }
    py::dict operator()(const Light& x) { return light_fields(x, c); }
    py::dict operator()(const Object& x) { return object_fields(x, c); }
    py::dict operator()(const LandTexture& l) {
      py::dict d;
      d["id"] = c.t(l.id);
      d["index"] = l.index;
      d["texture"] = c.t(l.texture);
      d["deleted"] = l.deleted;
      return d;
    }
    py::dict operator()(const Region& x) { return region_fields(x, c); }
    py::dict operator()(const GameSetting& x) { return setting_fields(x, c); }
    py::dict operator()(const Global& g) {
      py::dict d;
      d["id"] = c.t(g.id);
      d["kind"] = std::string(1, g.kind);
      d["value"] = num(g.value);
      d["deleted"] = g.deleted;
      return d;
    }
  };
  return std::visit(Visitor{c}, rec);
}

}  // namespace lx::python
