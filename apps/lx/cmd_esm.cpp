// lx esm: stats, dump and generate for TES3 plugins.
//
//   lx esm stats FILE [--json] [--encoding win1252]
//   lx esm dump FILE [--type CELL] [--id "Balmora, Guild of Mages"] [--json]
//   lx esm generate OUT [--seed N] [--scale 0.01]
//
// Strings in plugins are bytes in the plugin's code page; everything printed
// is UTF-8 (and an --id given on the command line is UTF-8 too).
#include <fmt/format.h>

#include <cmath>
#include <memory>

#include "core/encoding.h"
#include "core/error.h"
#include "core/mapped_file.h"
#include "core/strings.h"
#include "formats/esm/decode.h"
#include "formats/esm/synthetic.h"
#include "lx/cli.h"

namespace lx::cli {

namespace {

using nlohmann::json;
using namespace lx::esm;

// A float as the shortest decimal that reads back as it (1.3, not 1.2999999523).
json num(float f) {
  if (!std::isfinite(f)) return nullptr;
  return std::stod(fmt::format("{}", f));
}

std::string hex(uint32_t v) { return fmt::format("0x{:X}", v); }

json rgb(uint32_t c) { return json::array({c & 0xFF, (c >> 8) & 0xFF, (c >> 16) & 0xFF}); }

json vec3(const std::array<float, 3>& v) { return json::array({num(v[0]), num(v[1]), num(v[2])}); }

struct Text {
  CodePage cp;
  json operator()(std::string_view s) const { return to_utf8(s, cp); }
};

json header_json(const Header& h, const Text& t) {
  json masters = json::array();
  for (const Master& m : h.masters) masters.push_back({{"name", t(m.name)}, {"size", m.size}});
  return {{"version", num(h.version)},
          {"type", std::string(file_type_name(h.file_type))},
          {"file_type", h.file_type},
          {"author", t(h.author)},
          {"description", t(h.description)},
          {"hedr_record_count", h.record_count},
          {"masters", masters}};
}

json ref_json(const CellRef& r, const Text& t) {
  json j = {{"ref_num", {{"master", r.ref_num.master}, {"index", r.ref_num.index}}},
            {"id", t(r.id)},
            {"pos", vec3(r.pos.pos)},
            {"rot", vec3(r.pos.rot)},
            {"persistent", r.persistent}};
  auto str = [&](const char* k, const std::string& v) {
    if (!v.empty()) j[k] = t(v);
  };
  if (r.scale) j["scale"] = num(*r.scale);
  if (r.blocked) j["blocked"] = *r.blocked;
  str("owner", r.owner);
  str("global", r.global);
  str("faction", r.faction);
  if (r.faction_rank) j["faction_rank"] = *r.faction_rank;
  str("soul", r.soul);
  if (r.charge) j["charge"] = num(*r.charge);
  if (r.health) j["health"] = *r.health;
  if (r.count) j["count"] = *r.count;
  if (r.door_dest) j["door_dest"] = {{"pos", vec3(r.door_dest->pos)}, {"rot", vec3(r.door_dest->rot)}};
  str("door_dest_cell", r.door_dest_cell);
  if (r.lock_level) j["lock_level"] = *r.lock_level;
  str("key", r.key);
  str("trap", r.trap);
  if (r.deleted) j["deleted"] = true;
  if (r.moved) {
    j["moved"] = r.moved->interior ? json{{"cell", t(r.moved->cell)}}
                                   : json{{"grid", {r.moved->grid_x, r.moved->grid_y}}};
  }
  return j;
}

json cell_json(const Cell& c, const Text& t) {
  json j = {{"name", t(c.name)},
            {"flags", hex(c.flags)},
            {"interior", c.interior()},
            {"grid", {c.grid_x, c.grid_y}},
            {"deleted", c.deleted}};
  if (!c.region.empty()) j["region"] = t(c.region);
  if (c.map_color) j["map_color"] = rgb(*c.map_color);
  if (c.water_height) j["water_height"] = num(*c.water_height);
  if (c.ambient) {
    j["ambient"] = {{"ambient", rgb(c.ambient->ambient)},
                    {"sunlight", rgb(c.ambient->sunlight)},
                    {"fog", rgb(c.ambient->fog)},
                    {"fog_density", num(c.ambient->fog_density)}};
  }
  if (c.temporary_count) j["temporary_count"] = *c.temporary_count;
  json refs = json::array();
  for (const CellRef& r : c.refs) refs.push_back(ref_json(r, t));
  j["refs"] = std::move(refs);
  if (!c.unresolved_moves.empty()) {
    json moves = json::array();
    for (const MovedRef& m : c.unresolved_moves)
      moves.push_back({{"ref_num", {{"master", m.ref_num.master}, {"index", m.ref_num.index}}},
                       {"grid", {m.target.grid_x, m.target.grid_y}},
                       {"cell", t(m.target.cell)}});
    j["unresolved_moves"] = std::move(moves);
  }
  return j;
}

json land_json(const Land& l) {
  json j = {{"grid", {l.grid_x, l.grid_y}},
            {"flags", hex(l.flags)},
            {"heights_valid", l.heights_valid()},
            {"colors_valid", l.colors_valid()},
            {"textures_valid", l.textures_valid()},
            {"has_normals", !l.normals.empty()},
            {"has_colors", !l.colors.empty()},
            {"has_world_map", !l.world_map.empty()},
            {"deleted", l.deleted}};
  if (l.heights) {
    auto h = l.heights->decode();
    auto [lo, hi] = std::minmax_element(h.begin(), h.end());
    j["heights"] = {{"offset", num(l.heights->offset)}, {"min", num(*lo)}, {"max", num(*hi)}};
  }
  if (l.textures) {
    json rows = json::array();  // south row first
    for (int y = 0; y < kLandTextureSide; ++y)
      rows.push_back(std::vector<uint16_t>(l.textures->begin() + y * kLandTextureSide,
                                           l.textures->begin() + (y + 1) * kLandTextureSide));
    j["textures"] = std::move(rows);
  }
  return j;
}

json light_json(const Light& l, const Text& t) {
  static constexpr std::pair<uint32_t, const char*> kNames[] = {
      {light_flags::kDynamic, "dynamic"},         {light_flags::kCanCarry, "can_carry"},
      {light_flags::kNegative, "negative"},       {light_flags::kFlicker, "flicker"},
      {light_flags::kFire, "fire"},               {light_flags::kOffByDefault, "off_by_default"},
      {light_flags::kFlickerSlow, "flicker_slow"}, {light_flags::kPulse, "pulse"},
      {light_flags::kPulseSlow, "pulse_slow"}};
  json names = json::array();
  for (auto [bit, name] : kNames)
    if (l.flags & bit) names.push_back(name);
  return {{"id", t(l.id)},       {"name", t(l.name)},     {"model", t(l.model)},   {"icon", t(l.icon)},
          {"sound", t(l.sound)}, {"script", t(l.script)}, {"weight", num(l.weight)}, {"value", l.value},
          {"time", l.time},      {"radius", l.radius},    {"color", rgb(l.color)}, {"flags", hex(l.flags)},
          {"flag_names", names}, {"deleted", l.deleted}};
}

json object_json(const Object& o, const Text& t) {
  json other = json::array();
  for (const Field& f : o.other) other.push_back({{"tag", printable(f.tag.str())}, {"size", f.data.size()}});
  return {{"id", t(o.id)},         {"name", t(o.name)},     {"model", t(o.model)},
          {"script", t(o.script)}, {"icon", t(o.icon)},     {"deleted", o.deleted},
          {"other", other}};
}

json typed_json(const TypedRecord& rec, const Text& t) {
  struct Visitor {
    const Text& t;
    json operator()(const Header& h) { return header_json(h, t); }
    json operator()(const Cell& c) { return cell_json(c, t); }
    json operator()(const Land& l) { return land_json(l); }
    json operator()(const Light& l) { return light_json(l, t); }
    json operator()(const Object& o) { return object_json(o, t); }
    json operator()(const LandTexture& l) {
      return {{"id", t(l.id)}, {"index", l.index}, {"texture", t(l.texture)}, {"deleted", l.deleted}};
    }
    json operator()(const Region& g) {
      json sounds = json::array();
      for (const RegionSound& s : g.sounds) sounds.push_back({{"sound", t(s.sound)}, {"chance", s.chance}});
      json j = {{"id", t(g.id)},         {"name", t(g.name)},
                {"weather", g.weather},  {"sleep_creature", t(g.sleep_creature)},
                {"sounds", sounds},      {"deleted", g.deleted}};
      if (g.map_color) j["map_color"] = rgb(*g.map_color);
      return j;
    }
    json operator()(const GameSetting& g) {
      json value = nullptr;
      const char* kind = "none";
      if (auto* s = std::get_if<std::string>(&g.value)) {
        value = t(*s);
        kind = "string";
      } else if (auto* i = std::get_if<int32_t>(&g.value)) {
        value = *i;
        kind = "int";
      } else if (auto* f = std::get_if<float>(&g.value)) {
        value = num(*f);
        kind = "float";
      }
      return {{"id", t(g.id)}, {"value", value}, {"value_type", kind}, {"deleted", g.deleted}};
    }
    json operator()(const Global& g) {
      return {{"id", t(g.id)}, {"kind", std::string(1, g.kind)}, {"value", num(g.value)}, {"deleted", g.deleted}};
    }
  };
  return std::visit(Visitor{t}, rec);
}

json record_json(const RecordView& r, const Text& t) {
  json j = {{"type", printable(r.type().str())},
            {"id", r.has_id() ? t(r.id()) : json(nullptr)},
            {"offset", r.offset()},
            {"size", r.size()},
            {"flags", hex(r.flags())},
            {"subrecord_count", r.subrecord_count()}};
  if (auto i = r.index_id(); i && (r.type() == FourCC("SKIL") || r.type() == FourCC("MGEF"))) j["index"] = *i;
  if (std::optional<TypedRecord> typed = decode(r)) {
    j["fields"] = typed_json(*typed, t);
  } else {
    json subs = json::array();
    for (const Subrecord& s : r.subrecords()) subs.push_back({{"tag", printable(s.tag.str())}, {"size", s.size()}});
    j["subrecords"] = std::move(subs);
  }
  return j;
}

// A record in text form: one heading line, then each field on its own line
// (arrays of objects, such as a cell's references, one element per line).
void print_record_text(std::ostream& out, const json& j) {
  std::string id = j["id"].is_null() ? "" : " '" + j["id"].get<std::string>() + "'";
  out << fmt::format("{}{} at 0x{:X} ({} bytes, flags {}, {} subrecords)\n", j["type"].get<std::string>(), id,
                     j["offset"].get<uint64_t>(), j["size"].get<uint32_t>(), j["flags"].get<std::string>(),
                     j["subrecord_count"].get<uint32_t>());
  auto dump = [](const json& v) { return v.dump(-1, ' ', false, json::error_handler_t::replace); };
  if (j.contains("fields")) {
    for (auto& [k, v] : j["fields"].items()) {
      if (v.is_array() && !v.empty() && v.front().is_object()) {
        out << "  " << k << ":\n";
        for (const json& e : v) out << "    - " << dump(e) << "\n";
      } else {
        out << "  " << k << ": " << dump(v) << "\n";
      }
    }
  } else {
    for (const json& s : j["subrecords"])
      out << fmt::format("  {} {}\n", s["tag"].get<std::string>(), s["size"].get<size_t>());
  }
}

CodePage code_page(const std::string& name) {
  auto cp = parse_code_page(name);
  if (!cp) throw RefusedError("unknown encoding '" + name + "' (win1250, win1251 or win1252)");
  return *cp;
}

CLI::Option* add_encoding(CLI::App* cmd, std::string& target) {
  return cmd
      ->add_option("--encoding", target, "Code page of the plugin's strings: win1250, win1251 or win1252")
      ->check([](const std::string& s) {
        return parse_code_page(s) ? std::string() : "unknown encoding '" + s + "' (win1250, win1251 or win1252)";
      });
}

struct Options {
  std::string file;
  bool json = false;
  std::string encoding = "win1252";
  std::string type;
  std::string id;
  uint64_t seed = 1;
  double scale = 1.0;
};

void run_stats(Context& ctx, const Options& o) {
  CodePage cp = code_page(o.encoding);
  Plugin p = Plugin::open(o.file, cp);
  Text t{cp};
  const Header& h = p.header();
  if (h.record_count != p.size())
    ctx.warn(fmt::format("{}: HEDR says {} records, the file holds {}", o.file, h.record_count, p.size()));
  json types = json::object();
  for (auto& [type, n] : p.type_counts()) types[printable(type.str())] = n;
  json j = header_json(h, t);
  j["file"] = o.file;
  j["records"] = p.size();
  j["types"] = types;
  if (o.json) {
    ctx.print_json(j);
    return;
  }
  ctx.out << fmt::format("file:         {}\n", o.file);
  ctx.out << fmt::format("version:      {}\n", j["version"].dump());
  ctx.out << fmt::format("type:         {} ({})\n", j["type"].get<std::string>(), h.file_type);
  ctx.out << fmt::format("author:       {}\n", j["author"].get<std::string>());
  ctx.out << fmt::format("description:  {}\n", j["description"].get<std::string>());
  for (const json& m : j["masters"])
    ctx.out << fmt::format("master:       {} ({} bytes)\n", m["name"].get<std::string>(), m["size"].get<uint64_t>());
  ctx.out << fmt::format("records:      {} (HEDR says {})\n", p.size(), h.record_count);
  for (auto& [type, n] : types.items()) ctx.out << fmt::format("  {:<6} {}\n", type, n.get<size_t>());
}

void run_dump(Context& ctx, const Options& o) {
  CodePage cp = code_page(o.encoding);
  Plugin p = Plugin::open(o.file, cp);
  Text t{cp};
  FourCC type;
  if (!o.type.empty() && !FourCC::parse(o.type, type))
    throw RefusedError("--type takes a four-character record type, such as CELL or NPC_");
  const std::string id = from_utf8(o.id, cp);
  auto wanted = [&](const RecordView& r) {
    if (!o.type.empty() && r.type() != type) return false;
    if (!o.id.empty() && !iequals(r.id(), id)) return false;
    return true;
  };
  json all = json::array();
  auto emit = [&](const RecordView& r) {
    if (!wanted(r)) return;
    json j = with_file(o.file, [&] { return record_json(r, t); });
    if (o.json)
      all.push_back(std::move(j));
    else
      print_record_text(ctx.out, j);
  };
  emit(p.header_record());
  for (const RecordView& r : p) emit(r);
  if (o.json) ctx.print_json(all);
}

void run_generate(Context& ctx, const Options& o) {
  SyntheticOptions opt{o.seed, o.scale};
  std::vector<uint8_t> bytes = generate_synthetic_plugin(opt);
  write_file(o.file, bytes);
  SyntheticCounts counts = synthetic_counts(opt);
  json j = {{"file", o.file},
            {"bytes", bytes.size()},
            {"records", counts.total_records()},
            {"references", counts.references},
            {"seed", o.seed},
            {"scale", o.scale}};
  if (o.json)
    ctx.print_json(j);
  else
    ctx.out << fmt::format("{}: {} bytes, {} records, {} references (seed {}, scale {})\n", o.file, bytes.size(),
                           counts.total_records(), counts.references, o.seed, o.scale);
}

}  // namespace

void add_esm(CLI::App& app, Context& ctx) {
  auto* esm = app.add_subcommand("esm", "TES3 plugins (.esm, .esp, .omwgame)");
  esm->require_subcommand(1);

  auto stats_opt = std::make_shared<Options>();
  auto* stats = esm->add_subcommand("stats", "Header, masters and record counts per type");
  stats->add_option("FILE", stats_opt->file, "Plugin file")->required();
  stats->add_flag("--json", stats_opt->json, "Machine-readable output");
  add_encoding(stats, stats_opt->encoding);
  stats->callback([&ctx, stats_opt] { run_stats(ctx, *stats_opt); });

  auto dump_opt = std::make_shared<Options>();
  auto* dump = esm->add_subcommand("dump", "Records with their decoded fields (or subrecord list)");
  dump->add_option("FILE", dump_opt->file, "Plugin file")->required();
  dump->add_option("--type", dump_opt->type, "Only records of this type (four characters: CELL, NPC_)")
      ->check([](const std::string& s) {
        return s.size() == 4 ? std::string() : "a record type is four characters, such as CELL or NPC_";
      });
  dump->add_option("--id", dump_opt->id, "Only records with this ID (case-insensitive)");
  dump->add_flag("--json", dump_opt->json, "Machine-readable output");
  add_encoding(dump, dump_opt->encoding);
  dump->callback([&ctx, dump_opt] { run_dump(ctx, *dump_opt); });

  auto gen_opt = std::make_shared<Options>();
  auto* gen = esm->add_subcommand("generate", "Write a synthetic Morrowind-sized plugin (deterministic)");
  gen->add_option("OUT", gen_opt->file, "File to write")->required();
  gen->add_option("--seed", gen_opt->seed, "Random seed (same seed, same bytes)");
  gen->add_option("--scale", gen_opt->scale, "Size relative to Morrowind.esm (1.0: about 80 MiB)")
      ->check(CLI::Range(0.0001, 4.0));
  gen->add_flag("--json", gen_opt->json, "Machine-readable output");
  gen->callback([&ctx, gen_opt] { run_generate(ctx, *gen_opt); });
}

}  // namespace lx::cli
