#include "lx/world_options.h"

#include <filesystem>

#include <fmt/format.h>

#include "core/error.h"

namespace lx::cli {

void add_cell_options(CLI::App* cmd, CellOptions& o, bool optional_cell) {
  auto* c = cmd->add_option("--cell", o.cell, "Interior name (any case) or exterior grid X,Y");
  if (!optional_cell) c->required();
  cmd->add_option("--radius", o.build.radius, "Exteriors: also the cells this many steps around (1 gives 3x3)")
      ->check(CLI::Range(0, 8));
}

tes3::CellSpec cell_spec(const CellOptions& o, const LoadedWorld& lw) { return engine::cell_spec_of(o.cell, lw); }

BuiltScene build_scene(const DataOptions& data, const CellOptions& cell, const std::string& model, float time,
                       Context& ctx, const char* command) {
  if (!model.empty() && !cell.cell.empty()) throw Error(fmt::format("{}: --model and --cell go apart", command));
  BuiltScene b;
  engine::Diagnostics diag;
  if (model.empty()) {
    tes3::BuildOptions bo = cell.build;
    bo.time = time;
    static_cast<engine::BuiltScene&>(b) = engine::build_cell_scene(data, cell.cell, bo, diag);
    print_diagnostics(diag, ctx);
    report_missing(b.build, ctx);
    b.missing = missing_json(b.build, b.lw.encoding);
    return b;
  }
  if (!std::filesystem::is_regular_file(model) && data.empty())
    throw Error(fmt::format("{}: --model '{}' is not a file; give data options to look it up in", command, model));
  static_cast<engine::BuiltScene&>(b) = engine::build_model_scene(data, model, time, diag);
  print_diagnostics(diag, ctx);
  if (!b.model_view.error.empty())
    b.missing.push_back({{"kind", "model"}, {"path", b.model_view.model}, {"error", b.model_view.error}});
  for (const auto& [t, n] : b.model_view.missing_textures)
    b.missing.push_back({{"kind", "texture"}, {"path", t}, {"uses", n}});
  return b;
}

}  // namespace lx::cli
