#include "formats/esm/synthetic.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "formats/esm/cell.h"
#include "formats/esm/gamesetting.h"
#include "formats/esm/global.h"
#include "formats/esm/landtexture.h"
#include "formats/esm/light.h"
#include "formats/esm/object.h"
#include "formats/esm/plugin_writer.h"
#include "formats/esm/region.h"
#include "formats/esm/synthetic_land.h"

namespace lx::esm {

using synthetic::Rng;

namespace {

// Morrowind-sized counts at scale 1. INFO text length is what brings the
// file to about 80 MiB; the rest follow vanilla's proportions roughly.
struct Plan {
  FourCC type;
  size_t count;
};
constexpr std::array<Plan, 19> kObjects = {{{"STAT", 7000}, {"DOOR", 800}, {"MISC", 2000}, {"WEAP", 600},
                                            {"CONT", 1000}, {"CREA", 600}, {"BODY", 250}, {"LIGH", 1500},
                                            {"NPC_", 2500}, {"ARMO", 600}, {"CLOT", 600}, {"REPA", 150},
                                            {"ACTI", 700},  {"APPA", 200}, {"LOCK", 150}, {"PROB", 150},
                                            {"INGR", 300},  {"BOOK", 500}, {"ALCH", 400}}};
constexpr size_t kGmst = 1500, kGlob = 80, kSoun = 400, kScpt = 600, kRegn = 10, kLtex = 100;
constexpr size_t kExteriors = 1400, kInteriors = 1100, kRefs = 200000, kDial = 2000, kInfo = 19410;
constexpr size_t kInfoText = 840;  // mean INFO response length, bytes

size_t scaled(size_t n, double scale) {
  double v = std::nearbyint(static_cast<double>(n) * scale);
  return v < 1 ? 1 : static_cast<size_t>(v);
}

constexpr std::array<std::string_view, 48> kWords = {
    "ash",    "storm",   "house",  "guild",   "temple", "ancestor", "netch",  "kwama",  "egg",     "mine",
    "saint",  "vivec",   "ghost",  "fence",   "dwemer", "ruin",     "silt",   "strider", "guar",   "scrib",
    "muck",   "shard",   "ebony",  "glass",   "coin",   "drake",    "ward",   "tribunal", "outlander", "sera",
    "muatra", "almsivi", "mages",  "fighter", "thieves", "legion",  "fort",   "tower",  "cavern",  "shrine",
    "pilgrim", "dagoth", "sixth",  "blight",  "corprus", "nerevarine", "telvanni", "m\x92" "aiq"};

std::string words(Rng& rng, size_t approx_len) {
  std::string s;
  s.reserve(approx_len + 16);
  while (s.size() < approx_len) {
    if (!s.empty()) s += (rng.below(12) == 0) ? ". " : " ";
    s += kWords[rng.below(static_cast<uint32_t>(kWords.size()))];
  }
  s += '.';
  if (!s.empty()) s[0] = static_cast<char>(s[0] >= 'a' && s[0] <= 'z' ? s[0] - 32 : s[0]);
  return s;
}

std::vector<uint8_t> random_bytes(Rng& rng, size_t n) {
  std::vector<uint8_t> v(n);
  for (auto& b : v) b = static_cast<uint8_t>(rng.next());
  return v;
}

std::string lower_type(FourCC t) {
  std::string s = t.str();
  std::string out;
  for (char c : s)
    if (c != '_') out += (c >= 'A' && c <= 'Z') ? static_cast<char>(c + 32) : c;
  return out;
}

// Type-specific fields of the generic objects, with the sizes FORMATS.md 1.5 lists.
void add_type_fields(Object& o, Rng& rng, uint32_t miscs) {
  auto field = [&](FourCC tag, size_t n) { o.other.push_back({tag, random_bytes(rng, n)}); };
  auto text = [&](FourCC tag, const std::string& s) {
    std::vector<uint8_t> v(s.begin(), s.end());
    v.push_back(0);
    o.other.push_back({tag, std::move(v)});
  };
  switch (o.type.value) {
    case FourCC("DOOR").value:
      text("SNAM", "Door Open");
      text("ANAM", "Door Close");
      break;
    case FourCC("MISC").value: field("MCDT", 12); break;
    case FourCC("WEAP").value: field("WPDT", 32); break;
    case FourCC("CONT").value: {
      o.other.push_back({"CNDT", std::vector<uint8_t>{0, 0, 0x48, 0x43}});  // 200.0 capacity
      o.other.push_back({"FLAG", std::vector<uint8_t>{8, 0, 0, 0}});
      for (uint32_t i = rng.below(4); i > 0; --i) {
        std::vector<uint8_t> npco(36, 0);
        npco[0] = static_cast<uint8_t>(1 + rng.below(5));
        std::string item = fmt::format("synth_misc_{:05}", rng.below(miscs));
        std::copy(item.begin(), item.end(), npco.begin() + 4);
        o.other.push_back({"NPCO", std::move(npco)});
      }
      break;
    }
    case FourCC("CREA").value:
      field("NPDT", 96);
      field("FLAG", 4);
      field("AIDT", 12);
      break;
    case FourCC("BODY").value: field("BYDT", 4); break;
    case FourCC("NPC_").value:
      text("RNAM", "Dark Elf");
      text("CNAM", "Commoner");
      text("ANAM", "");
      text("BNAM", "b_n_dark elf_m_head_01");
      text("KNAM", "b_n_dark elf_m_hair_01");
      field("NPDT", 52);
      field("FLAG", 4);
      field("AIDT", 12);
      break;
    case FourCC("ARMO").value:
      field("AODT", 24);
      field("INDX", 1);
      text("BNAM", "a_iron_cuirass");
      break;
    case FourCC("CLOT").value: field("CTDT", 12); break;
    case FourCC("REPA").value: field("RIDT", 16); break;
    case FourCC("APPA").value: field("AADT", 16); break;
    case FourCC("LOCK").value: field("LKDT", 16); break;
    case FourCC("PROB").value: field("PBDT", 16); break;
    case FourCC("INGR").value: field("IRDT", 56); break;
    case FourCC("BOOK").value:
      field("BKDT", 20);
      text("TEXT", words(rng, 1000 + rng.below(3000)));
      break;
    case FourCC("ALCH").value:
      field("ALDT", 12);
      field("ENAM", 24);
      break;
    default: break;  // STAT, ACTI: nothing more
  }
}

struct Base {
  FourCC type;
  std::string id;
};

// Counts of every kind for these options.
struct Sizes {
  std::array<size_t, kObjects.size()> objects;
  size_t gmst, glob, soun, scpt, regn, ltex, exteriors, interiors, refs, dial, info;
};

Sizes sizes_for(const SyntheticOptions& o) {
  Sizes s;
  for (size_t i = 0; i < kObjects.size(); ++i) s.objects[i] = scaled(kObjects[i].count, o.scale);
  s.gmst = scaled(kGmst, o.scale);
  s.glob = scaled(kGlob, o.scale);
  s.soun = scaled(kSoun, o.scale);
  s.scpt = scaled(kScpt, o.scale);
  s.regn = scaled(kRegn, o.scale);
  s.ltex = scaled(kLtex, o.scale);
  s.exteriors = scaled(kExteriors, o.scale);
  s.interiors = scaled(kInteriors, o.scale);
  s.refs = scaled(kRefs, o.scale);
  s.dial = scaled(kDial, o.scale);
  s.info = std::max(scaled(kInfo, o.scale), s.dial);
  return s;
}

CellRef make_ref(Rng& rng, const Base& base, uint32_t index, bool interior, int32_t gx, int32_t gy,
                 const std::vector<std::string>& interiors, uint32_t miscs) {
  CellRef r;
  r.ref_num = {index, 0};
  r.id = base.id;
  if (interior) {
    r.pos.pos = {rng.range(-2048, 2048), rng.range(-2048, 2048), rng.range(-256, 512)};
  } else {
    r.pos.pos = {kLandCellSize * gx + rng.range(0, kLandCellSize), kLandCellSize * gy + rng.range(0, kLandCellSize),
                 rng.range(-200, 3000)};
  }
  r.pos.rot = {0, 0, rng.range(0, 6.2831853f)};
  if (rng.chance(0.25f)) r.scale = rng.range(0.5f, 2.0f);
  if (rng.chance(0.02f)) r.blocked = 0;
  const FourCC t = base.type;
  r.persistent = t == FourCC("NPC_") || t == FourCC("CREA") || t == FourCC("DOOR");
  if (t == FourCC("DOOR") && rng.chance(0.6f)) {
    r.door_dest = Transform{{rng.range(-1024, 1024), rng.range(-1024, 1024), 0}, {0, 0, rng.range(0, 6.28f)}};
    if (!interiors.empty() && (!interior || rng.chance(0.5f)))
      r.door_dest_cell = interiors[rng.below(static_cast<uint32_t>(interiors.size()))];
  }
  if (t == FourCC("CONT") || t == FourCC("DOOR")) {
    if (rng.chance(0.2f)) r.lock_level = static_cast<int32_t>(1 + rng.below(100));
    if (rng.chance(0.1f)) r.key = fmt::format("synth_misc_{:05}", rng.below(miscs));
    if (rng.chance(0.05f)) r.trap = "trap_fire00";
  }
  if (t == FourCC("LIGH") && rng.chance(0.3f)) r.health = std::bit_cast<int32_t>(rng.range(10, 600));
  if (t == FourCC("MISC") && rng.chance(0.2f)) r.count = static_cast<int32_t>(1 + rng.below(50));
  if (interior && rng.chance(0.15f)) {
    r.owner = "synth_npc_00000";
    if (rng.chance(0.3f)) r.global = "synth_global_000";
  }
  if (rng.chance(0.003f)) r.deleted = true;
  return r;
}

}  // namespace

SyntheticCounts synthetic_counts(const SyntheticOptions& options) {
  Sizes s = sizes_for(options);
  SyntheticCounts c;
  for (size_t i = 0; i < kObjects.size(); ++i) c.records[kObjects[i].type] += s.objects[i];
  c.records["GMST"] = s.gmst;
  c.records["GLOB"] = s.glob;
  c.records["SOUN"] = s.soun;
  c.records["SCPT"] = s.scpt;
  c.records["REGN"] = s.regn;
  c.records["LTEX"] = s.ltex;
  c.records["CELL"] = s.exteriors + s.interiors;
  c.records["LAND"] = s.exteriors;
  c.records["DIAL"] = s.dial;
  c.records["INFO"] = s.info;
  c.exterior_cells = s.exteriors;
  c.interior_cells = s.interiors;
  c.references = s.refs;
  return c;
}

std::vector<uint8_t> generate_synthetic_plugin(const SyntheticOptions& options) {
  const Sizes s = sizes_for(options);
  Rng rng(options.seed);
  auto count_of = [&](FourCC t) {
    for (size_t i = 0; i < kObjects.size(); ++i)
      if (kObjects[i].type == t) return static_cast<uint32_t>(s.objects[i]);
    return uint32_t{1};
  };
  const uint32_t npcs = count_of("NPC_"), miscs = std::min<uint32_t>(count_of("MISC"), 1000);
  const uint32_t scripts = static_cast<uint32_t>(std::min<size_t>(s.scpt, 100));

  Header h;
  h.version = kVersion13;
  h.file_type = file_type::kEsm;
  h.author = "lxengine synthetic";
  h.description = fmt::format("Generated from seed {} at scale {}", options.seed, options.scale);
  PluginWriter out(h);
  out.reserve(static_cast<size_t>(88e6 * options.scale) + (1 << 20));

  for (size_t i = 0; i < s.gmst; ++i) {
    GameSetting g;
    switch (i % 3) {
      case 0:
        g.id = fmt::format("sSynth{:04}", i);
        g.value = words(rng, 10 + rng.below(40));
        break;
      case 1:
        g.id = fmt::format("iSynth{:04}", i);
        g.value = static_cast<int32_t>(rng.below(1000));
        break;
      default:
        g.id = fmt::format("fSynth{:04}", i);
        g.value = rng.range(0, 10);
    }
    out.add(g);
  }
  for (size_t i = 0; i < s.glob; ++i) {
    static constexpr char kKinds[] = {'s', 'l', 'f'};
    out.add(Global{0, fmt::format("synth_global_{:03}", i), kKinds[i % 3], static_cast<float>(rng.below(100)), false});
  }
  for (size_t i = 0; i < s.soun; ++i) {
    RecordWriter& w = out.begin("SOUN");
    w.zstring("NAME", fmt::format("synth_sound_{:04}", i));
    w.zstring("FNAM", fmt::format("Fx\\synth\\sound_{:04}.wav", i));
    w.raw("DATA", std::vector<uint8_t>{static_cast<uint8_t>(rng.below(256)), 0, 255});
    out.end();
  }
  for (size_t i = 0; i < s.scpt; ++i) {
    std::string text = "Begin synth_script_" + std::to_string(i) + "\n" + words(rng, 2000 + rng.below(4000)) + "\nEnd\n";
    std::vector<uint8_t> compiled = random_bytes(rng, text.size() / 3);
    RecordWriter& w = out.begin("SCPT");
    w.begin_sub("SCHD");
    w.bytes().fixed(fmt::format("synth_script_{:04}", i), 32);
    w.bytes().u32(1);
    w.bytes().u32(0);
    w.bytes().u32(0);
    w.bytes().u32(static_cast<uint32_t>(compiled.size()));
    w.bytes().u32(0);
    w.end_sub();
    w.raw("SCDT", compiled);
    w.chars("SCTX", text);
    out.end();
  }
  std::vector<std::string> regions;
  for (size_t i = 0; i < s.regn; ++i) {
    Region g;
    g.id = fmt::format("Synth Region {}", i);
    g.name = g.id;
    g.weather = random_bytes(rng, 10);
    g.map_color = static_cast<uint32_t>(rng.next() & 0xFFFFFF);
    g.sounds = {{"Bird 1", 10}, {"Wind", 5}};
    regions.push_back(g.id);
    out.add(g);
  }
  for (size_t i = 0; i < s.ltex; ++i)
    out.add(LandTexture{0, fmt::format("synth_tex_{:03}", i), static_cast<uint32_t>(i),
                        fmt::format("tx_synth_{:03}.tga", i), false});

  // Objects, in the Construction Set's type order.
  std::vector<size_t> order(kObjects.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [](size_t a, size_t b) { return cs_type_rank(kObjects[a].type) < cs_type_rank(kObjects[b].type); });
  std::vector<Base> bases, statics;
  for (size_t k : order) {
    const FourCC type = kObjects[k].type;
    const bool persistent = type == FourCC("NPC_") || type == FourCC("CREA") || type == FourCC("DOOR");
    for (size_t i = 0; i < s.objects[k]; ++i) {
      std::string id = fmt::format("synth_{}_{:05}", lower_type(type), i);
      std::string model = fmt::format("synth\\{}_{:05}.nif", lower_type(type), i % 2000);
      if (type == FourCC("LIGH")) {
        Light l;
        l.id = id;
        if (i % 10 != 0) l.model = model;  // some lights have no mesh
        l.name = "Light";
        l.radius = static_cast<int32_t>(64 + rng.below(512));
        l.color = static_cast<uint32_t>(rng.next() & 0xFFFFFF);
        l.flags = static_cast<uint32_t>(rng.next() & 0x1FF);
        l.time = static_cast<int32_t>(rng.below(1000));
        out.add(l);
      } else {
        Object o;
        o.type = type;
        o.record_flags = persistent ? record_flags::kPersistent : 0;
        o.id = id;
        if (type != FourCC("NPC_")) o.model = model;  // NPCs are built from body parts
        if (type != FourCC("STAT")) o.name = words(rng, 8 + rng.below(16));
        if (type != FourCC("STAT") && rng.chance(0.05f)) o.script = fmt::format("synth_script_{:04}", rng.below(scripts));
        if (type != FourCC("STAT") && type != FourCC("ACTI") && type != FourCC("DOOR") && type != FourCC("NPC_") &&
            type != FourCC("CREA") && type != FourCC("BODY") && type != FourCC("CONT"))
          o.icon = fmt::format("synth\\{}_{:03}.dds", lower_type(type), i % 300);
        add_type_fields(o, rng, miscs);
        out.add(o);
      }
      (type == FourCC("STAT") ? statics : bases).push_back({type, std::move(id)});
    }
  }

  // Cells: interiors first, then exteriors each followed by its LAND.
  const size_t cells = s.interiors + s.exteriors;
  std::vector<std::string> interior_names;
  for (size_t i = 0; i < s.interiors; ++i) interior_names.push_back(fmt::format("Synth Interior {:04}", i));
  // References per cell: random weights, then exact shares of the total.
  std::vector<double> weight(cells);
  double total_weight = 0;
  for (double& w : weight) total_weight += (w = 0.5 + rng.unit());
  std::vector<size_t> per_cell(cells);
  size_t given = 0;
  for (size_t i = 0; i < cells; ++i) given += (per_cell[i] = static_cast<size_t>(s.refs * weight[i] / total_weight));
  for (size_t i = 0; given < s.refs; i = (i + 1) % cells, ++given) ++per_cell[i];
  // Exteriors on a square around (0, 0).
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(s.exteriors))));
  uint32_t next_ref = 1;
  for (size_t c = 0; c < cells; ++c) {
    const bool interior = c < s.interiors;
    Cell cell;
    int32_t gx = 0, gy = 0;
    if (interior) {
      cell.name = interior_names[c];
      cell.flags = cell_flags::kInterior | (rng.chance(0.5f) ? cell_flags::kHasWater : 0);
      cell.water_height = rng.range(-500, 0);
      cell.ambient = CellAmbient{static_cast<uint32_t>(rng.next() & 0xFFFFFF), static_cast<uint32_t>(rng.next() & 0xFFFFFF),
                                 static_cast<uint32_t>(rng.next() & 0xFFFFFF), rng.range(0.2f, 1.0f)};
    } else {
      size_t e = c - s.interiors;
      gx = static_cast<int32_t>(e % side) - side / 2;
      gy = static_cast<int32_t>(e / side) - side / 2;
      cell.flags = cell_flags::kHasWater;
      cell.grid_x = gx;
      cell.grid_y = gy;
      if (rng.chance(0.1f)) cell.name = fmt::format("Synth Town {}", e);
      cell.region = regions[rng.below(static_cast<uint32_t>(regions.size()))];
      cell.map_color = static_cast<uint32_t>(rng.next() & 0xFFFFFF);
    }
    cell.refs.reserve(per_cell[c]);
    for (size_t k = 0; k < per_cell[c]; ++k) {
      const Base& base = (rng.chance(0.5f) || bases.empty()) && !statics.empty()
                             ? statics[rng.below(static_cast<uint32_t>(statics.size()))]
                             : bases[rng.below(static_cast<uint32_t>(bases.size()))];
      cell.refs.push_back(make_ref(rng, base, next_ref++, interior, gx, gy, interior_names, miscs));
    }
    size_t temporaries = 0;
    for (const CellRef& r : cell.refs) temporaries += !r.persistent;
    if (temporaries) cell.temporary_count = static_cast<uint32_t>(temporaries);
    cell.sort_refs();
    out.add(cell);
    if (!interior) out.add(synthetic::make_land(options.seed, gx, gy, static_cast<uint32_t>(s.ltex)));
  }

  // Dialogue: each topic followed by its responses, linked by PNAM/NNAM.
  size_t info_left = s.info;
  for (size_t d = 0; d < s.dial; ++d) {
    std::string topic = fmt::format("synth topic {}", d);
    RecordWriter& w = out.begin("DIAL");
    w.zstring("NAME", topic);
    w.u8("DATA", 0);
    out.end();
    size_t n = info_left / (s.dial - d);
    info_left -= n;
    std::vector<std::string> ids(n);
    for (std::string& id : ids) id = std::to_string(rng.next() >> 1);
    for (size_t i = 0; i < n; ++i) {
      RecordWriter& iw = out.begin("INFO");
      iw.zstring("INAM", ids[i]);
      iw.zstring("PNAM", i > 0 ? ids[i - 1] : std::string());
      iw.zstring("NNAM", i + 1 < n ? ids[i + 1] : std::string());
      iw.raw("DATA", random_bytes(rng, 12));
      if (rng.chance(0.3f)) iw.zstring("ONAM", fmt::format("synth_npc_{:05}", rng.below(npcs)));
      iw.chars("NAME", words(rng, kInfoText / 2 + rng.below(kInfoText)));
      out.end();
    }
  }
  return out.finish();
}

}  // namespace lx::esm
