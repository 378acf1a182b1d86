// lx scene [data options] --cell C [--radius N] [--json]: what a cell
// becomes: the engine-neutral scene's counts, bounds and what is missing.
#include <fmt/format.h>

#include "lx/cli.h"
#include "lx/world_loader.h"
#include "lx/world_options.h"
#include "tes3/cell_builder.h"

namespace lx::cli {

nlohmann::json missing_json(const tes3::BuildReport& report, CodePage cp) {
  nlohmann::json missing = nlohmann::json::array();
  for (const auto& m : report.missing_models)
    missing.push_back({{"kind", "model"}, {"path", m.path}, {"cell", to_utf8(m.cell, cp)}, {"references", m.references},
                       {"error", m.error}});
  for (const auto& [t, n] : report.missing_textures)
    missing.push_back({{"kind", "texture"}, {"path", t}, {"cell", to_utf8(report.cell, cp)}, {"uses", n}});
  for (const auto& [id, n] : report.unresolved_ids)
    missing.push_back({{"kind", "record"}, {"id", to_utf8(id, cp)}, {"cell", to_utf8(report.cell, cp)}, {"references", n}});
  return missing;
}

nlohmann::json scene_summary(const scene::Scene& s, const tes3::BuildReport& report, CodePage cp) {
  nlohmann::json j;
  j["cell"] = to_utf8(s.name, cp);
  j["instances"] = s.instances.size();
  j["meshes"] = s.meshes.size();
  j["materials"] = s.materials.size();
  j["textures"] = s.textures.size();
  j["lights"] = s.lights.size();
  j["triangles"] = s.triangle_count();
  // NIF particle systems, before they become camera-facing quads.
  size_t particles = 0;
  for (const auto& p : s.particles) particles += p.positions.size();
  j["particle_systems"] = s.particles.size();
  j["particles"] = particles;
  scene::Bounds b = s.bounds();
  if (b.empty())
    j["bounds"] = nullptr;
  else
    j["bounds"] = {{"min", {b.min.x, b.min.y, b.min.z}}, {"max", {b.max.x, b.max.y, b.max.z}}};
  j["references"] = report.references;
  j["skipped"] = report.skipped;
  j["missing"] = missing_json(report, cp);
  return j;
}

void report_missing(const tes3::BuildReport& report, Context& ctx) {
  for (const auto& m : report.missing_models)
    ctx.warn(fmt::format("{}: model {} missing for {} reference{}{}", m.cell, m.path, m.references,
                         m.references == 1 ? "" : "s", m.error.empty() ? "" : " (" + m.error + ")"));
  for (const auto& [t, n] : report.missing_textures)
    ctx.warn(fmt::format("{}: texture {} missing ({} use{})", report.cell, t, n, n == 1 ? "" : "s"));
  for (const auto& w : report.warnings) ctx.warn(w);
}

void add_scene(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand("scene", "Build a cell into a scene and summarise it");
  auto opts = std::make_shared<DataOptions>();
  auto cell = std::make_shared<CellOptions>();
  auto json = std::make_shared<bool>(false);
  add_data_options(cmd, *opts);
  add_cell_options(cmd, *cell, false);
  cmd->add_flag("--json", *json, "Machine-readable output");
  cmd->callback([&ctx, opts, cell, json] {
    LoadedWorld lw = load_world(*opts, ctx);
    tes3::ModelLibrary library(*lw.vfs);
    tes3::BuildReport report;
    scene::Scene s = tes3::build_cell(*lw.world, *lw.vfs, library, cell_spec(*cell, lw), cell->build, report);
    report_missing(report, ctx);
    nlohmann::json j = scene_summary(s, report, lw.encoding);
    if (*json) {
      ctx.print_json(j);
      return;
    }
    for (auto& [k, v] : j.items())
      if (k != "missing") ctx.out << fmt::format("{:<11} {}\n", k + ":", v.is_string() ? v.get<std::string>() : v.dump());
  });
}

}  // namespace lx::cli
