#include "lx/world_options.h"

#include <chrono>
#include <filesystem>

#include <fmt/format.h>

#include "core/error.h"
#include "core/strings.h"
#include "tes3/model_view.h"
#include "sample/sample.h"

namespace lx::cli {

void add_cell_options(CLI::App* cmd, CellOptions& o, bool optional_cell) {
  auto* c = cmd->add_option("--cell", o.cell, "Interior name (any case) or exterior grid X,Y");
  if (!optional_cell) c->required();
  cmd->add_option("--radius", o.build.radius, "Exteriors: also the cells this many steps around (1 gives 3x3)")
      ->check(CLI::Range(0, 8));
}

tes3::CellSpec cell_spec(const CellOptions& o, const LoadedWorld& lw) {
  if (!o.cell.empty()) return tes3::CellSpec::parse(from_utf8(o.cell, lw.encoding));
  if (lw.sample) return tes3::CellSpec::parse(sample::kHallName);
  throw Error("--cell is required with data options");
}

namespace {

// --model: the VFS the data options give, or, without any, one whose data
// folder holds the file (the folder above its meshes\ folder, so that its
// textures resolve as in a game's data). Returns the VFS path to show.
std::string model_source(const DataOptions& options, const std::string& model, Context& ctx,
                         std::unique_ptr<vfs::Vfs>& out, const char* command) {
  std::filesystem::path file(model);
  bool on_disk = std::filesystem::is_regular_file(file);
  DataOptions data = options;
  std::string vfs_path = model;
  if (on_disk) {
    std::filesystem::path abs = std::filesystem::absolute(file).lexically_normal();
    std::filesystem::path root = abs.parent_path();
    for (std::filesystem::path p = abs.parent_path(); p.has_parent_path() && p != p.parent_path(); p = p.parent_path())
      if (iequals(p.filename().string(), "meshes")) {
        root = p.parent_path();
        break;
      }
    data.data.push_back(root.string());  // last, so that it wins
    vfs_path = std::filesystem::relative(abs, root).string();
  } else if (no_data_options(data)) {
    throw Error(fmt::format("{}: --model '{}' is not a file; give data options to look it up in", command, vfs_path));
  }
  out = std::make_unique<vfs::Vfs>(build_vfs(data, ctx));
  return vfs_path;
}

double ms_between(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

}  // namespace

BuiltScene build_scene(const DataOptions& data, const CellOptions& cell, const std::string& model, float time,
                       Context& ctx, const char* command) {
  if (!model.empty() && !cell.cell.empty()) throw Error(fmt::format("{}: --model and --cell go apart", command));
  BuiltScene b;
  b.model = !model.empty();
  auto t0 = std::chrono::steady_clock::now();
  if (model.empty()) {
    b.lw = load_world(data, ctx);
    auto t1 = std::chrono::steady_clock::now();
    b.load_ms = ms_between(t0, t1);
    b.library = std::make_unique<tes3::ModelLibrary>(*b.lw.vfs);
    tes3::BuildReport build;
    tes3::BuildOptions bo = cell.build;
    bo.time = time;
    b.scene = tes3::build_cell(*b.lw.world, *b.lw.vfs, *b.library, cell_spec(cell, b.lw), bo, build);
    report_missing(build, ctx);
    b.missing = missing_json(build, b.lw.encoding);
    b.build_ms = ms_between(t1, std::chrono::steady_clock::now());
    return b;
  }
  std::string path = model_source(data, model, ctx, b.lw.vfs, command);
  auto t1 = std::chrono::steady_clock::now();
  b.load_ms = ms_between(t0, t1);
  b.library = std::make_unique<tes3::ModelLibrary>(*b.lw.vfs);
  tes3::ModelViewReport mv;
  b.scene = tes3::build_model_scene(*b.lw.vfs, *b.library, path, mv, time);
  if (!mv.error.empty()) {
    ctx.err << "lx: " << mv.error << "\n";
    ctx.status = 1;
    b.missing.push_back({{"kind", "model"}, {"path", mv.model}, {"error", mv.error}});
  }
  for (const auto& [t, n] : mv.missing_textures) {
    ctx.warn(fmt::format("{}: texture {} missing ({} use{})", mv.model, t, n, n == 1 ? "" : "s"));
    b.missing.push_back({{"kind", "texture"}, {"path", t}, {"uses", n}});
  }
  b.build_ms = ms_between(t1, std::chrono::steady_clock::now());
  return b;
}

}  // namespace lx::cli
