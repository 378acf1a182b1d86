// lx check [data options] [--cell C] [--json]: the content doctor. For every
// cell of the load order (or one), its references and lights and everything
// that does not resolve: masters, IDs with no record, models, textures, and
// each model that is there but cannot be read (with its file and offset).
// Exit 0 when everything resolves, 1 when something is missing or broken.
#include <fmt/format.h>

#include "core/error.h"
#include "core/progress.h"
#include "core/strings.h"
#include "lx/cli.h"
#include "lx/world_loader.h"
#include "tes3/cell_builder.h"
#include "tes3/content_check.h"

namespace lx::cli {

namespace {

nlohmann::json cell_json(const tes3::CellCheck& c, const tes3::MergedCell& mc, CodePage cp) {
  nlohmann::json j;
  j["name"] = to_utf8(c.label, cp);
  j["interior"] = c.interior;
  j["grid"] = c.interior ? nlohmann::json(nullptr) : nlohmann::json::array({mc.header.grid_x, mc.header.grid_y});
  j["references"] = c.references;
  j["resolved"] = c.resolved;
  j["lights"] = c.lights;
  j["lights_without_model"] = c.lights_without_model;
  nlohmann::json ids = nlohmann::json::object();
  for (const auto& [id, n] : c.unresolved_ids) ids[to_utf8(id, cp)] = n;
  j["unresolved_ids"] = std::move(ids);
  nlohmann::json models = nlohmann::json::array();
  for (const auto& m : c.models) {
    nlohmann::json e{{"path", to_utf8(m.path, cp)}, {"present", m.present}, {"references", m.references}};
    if (!m.error.empty()) e["error"] = m.error;
    models.push_back(std::move(e));
  }
  j["models"] = std::move(models);
  nlohmann::json textures = nlohmann::json::array();
  for (const auto& t : c.textures)
    textures.push_back({{"name", to_utf8(t.name, cp)},
                        {"resolved", t.resolved ? nlohmann::json(*t.resolved) : nlohmann::json(nullptr)},
                        {"models", t.models}});
  j["textures"] = std::move(textures);
  if (c.land) {
    nlohmann::json terrain = nlohmann::json::array();
    for (const auto& t : c.terrain)
      terrain.push_back({{"index", t.index},
                         {"name", to_utf8(t.name, cp)},
                         {"resolved", t.resolved ? nlohmann::json(*t.resolved) : nlohmann::json(nullptr)},
                         {"tiles", t.tiles},
                         {"unknown_index", t.unknown_index}});
    j["terrain"] = std::move(terrain);
  }
  j["clean"] = c.clean();
  return j;
}

void print_cell(const tes3::CellCheck& c, Context& ctx, CodePage cp) {
  ctx.out << fmt::format("{:<36} {:>6} refs {:>6} resolved {:>4} lights {:>5} models {:>3} missing {:>3} broken "
                         "{:>5} textures {:>4} missing\n",
                         to_utf8(c.label, cp), c.references, c.resolved, c.lights, c.models.size(), c.models_missing(),
                         c.models_broken(), c.textures.size(), c.textures_missing());
  for (const auto& [id, n] : c.unresolved_ids)
    ctx.out << fmt::format("  no record   {} ({} reference{})\n", to_utf8(id, cp), n, n == 1 ? "" : "s");
  for (const auto& m : c.models) {
    if (!m.present)
      ctx.out << fmt::format("  no model    {} ({} reference{})\n", to_utf8(m.path, cp), m.references,
                             m.references == 1 ? "" : "s");
    else if (!m.error.empty())
      ctx.out << fmt::format("  bad model   {}\n", m.error);
  }
  for (const auto& t : c.textures)
    if (!t.resolved)
      ctx.out << fmt::format("  no texture  {} (named by {} model{})\n", to_utf8(t.name, cp), t.models,
                             t.models == 1 ? "" : "s");
  for (const auto& t : c.terrain) {
    if (t.unknown_index)
      ctx.out << fmt::format("  no LTEX     terrain index {} ({} tiles, drawn with the default texture)\n", t.index,
                             t.tiles);
    if (!t.resolved)
      ctx.out << fmt::format("  no texture  {} (terrain, {} tiles)\n", to_utf8(t.name, cp), t.tiles);
  }
}

}  // namespace

void add_check(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand("check", "Check that every cell's records, models and textures resolve");
  auto opts = std::make_shared<DataOptions>();
  auto cell = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  auto threads = std::make_shared<unsigned>(0);
  add_data_options(cmd, *opts);
  cmd->add_option("--cell", *cell, "Only this cell: an interior name (any case) or an exterior grid X,Y");
  cmd->add_option("--threads", *threads, "Threads reading models (0: one per core)");
  cmd->add_flag("--json", *json, "Machine-readable output");
  cmd->callback([&ctx, opts, cell, json, threads] {
    LoadedWorld lw = load_world(*opts, ctx);
    std::vector<const tes3::MergedCell*> cells;
    if (!cell->empty()) {
      tes3::CellSpec spec = tes3::CellSpec::parse(*cell);
      const tes3::MergedCell* c =
          spec.grid ? lw.world->exterior(spec.grid->first, spec.grid->second) : lw.world->interior(spec.name);
      if (!c) throw Error(fmt::format("lx check: no cell '{}' in the load order", *cell));
      cells.push_back(c);
    } else {
      cells = lw.world->cells();
    }
    tes3::ModelLibrary library(*lw.vfs);
    Progress bar("reading models", 0);
    tes3::CheckOptions co;
    co.threads = *threads;
    co.on_model = [&bar](size_t, size_t) { bar.advance(); };
    tes3::ContentCheck check = tes3::check_content(*lw.world, *lw.vfs, library, cells, co);
    bar.finish();

    size_t refs = 0, resolved = 0, lights = 0, ids = 0, id_refs = 0, models_missing = 0, broken = 0, tex_missing = 0,
           terrain = 0;
    for (const auto& c : check.cells) {
      refs += c.references;
      resolved += c.resolved;
      lights += c.lights;
      ids += c.unresolved_ids.size();
      for (const auto& [id, n] : c.unresolved_ids) id_refs += n;
      models_missing += c.models_missing();
      broken += c.models_broken();
      tex_missing += c.textures_missing();
      terrain += c.terrain_problems();
    }
    bool clean = check.clean();
    if (!clean) ctx.status = 1;
    if (*json) {
      nlohmann::json j;
      nlohmann::json mm = nlohmann::json::array();
      for (const auto& [plugin, master] : check.missing_masters)
        mm.push_back({{"plugin", plugin}, {"master", to_utf8(master, lw.encoding)}});
      j["missing_masters"] = std::move(mm);
      j["errors"] = check.errors;
      j["warnings"] = check.warnings;
      nlohmann::json cj = nlohmann::json::array();
      for (size_t i = 0; i < check.cells.size(); ++i) cj.push_back(cell_json(check.cells[i], *cells[i], lw.encoding));
      j["cells"] = std::move(cj);
      j["summary"] = {{"cells", check.cells.size()},     {"references", refs},
                      {"resolved", resolved},            {"lights", lights},
                      {"unresolved_ids", ids},           {"unresolved_references", id_refs},
                      {"models_read", check.models_read}, {"models_missing", models_missing},
                      {"models_broken", broken},         {"textures_missing", tex_missing},
                      {"terrain_problems", terrain}};
      j["clean"] = clean;
      ctx.print_json(j);
      return;
    }
    for (const auto& [plugin, master] : check.missing_masters)
      ctx.out << fmt::format("no master   {} needs {}\n", plugin, to_utf8(master, lw.encoding));
    for (const auto& e : check.errors) ctx.out << fmt::format("error       {}\n", e);
    for (const auto& c : check.cells) print_cell(c, ctx, lw.encoding);
    ctx.out << fmt::format(
        "{} cell{}, {} references ({} resolved, {} lights), {} models read: {} references name no record ({} IDs), "
        "{} models missing, {} broken, {} textures missing, {} terrain problems{}\n",
        check.cells.size(), check.cells.size() == 1 ? "" : "s", refs, resolved, lights, check.models_read, id_refs, ids,
        models_missing, broken, tex_missing, terrain, clean ? "; everything resolves" : "");
  });
}

}  // namespace lx::cli
