#include "engine/cell_scene.h"

#include <chrono>
#include <filesystem>

#include <fmt/format.h>

#include "core/error.h"
#include "core/strings.h"
#include "sample/sample.h"

namespace lx::engine {

namespace {

double ms_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

tes3::CellSpec cell_spec_of(const std::string& cell, const LoadedWorld& lw) {
  if (!cell.empty()) return tes3::CellSpec::parse(from_utf8(cell, lw.encoding));
  if (lw.sample) return tes3::CellSpec::parse(sample::kHallName);
  throw Error("--cell is required with data options");
}

BuiltScene build_cell_scene(const DataSources& sources, const std::string& cell, const tes3::BuildOptions& options,
                            Diagnostics& diag) {
  BuiltScene b;
  auto t0 = std::chrono::steady_clock::now();
  b.lw = load_world(sources, diag);
  b.load_ms = ms_since(t0);
  auto t1 = std::chrono::steady_clock::now();
  b.library = std::make_unique<tes3::ModelLibrary>(*b.lw.vfs);
  b.scene = tes3::build_cell(*b.lw.world, *b.lw.vfs, *b.library, cell_spec_of(cell, b.lw), options, b.build);
  b.build_ms = ms_since(t1);
  return b;
}

BuiltScene build_model_scene(const DataSources& sources, const std::string& model, float time, Diagnostics& diag) {
  BuiltScene b;
  b.model = true;
  auto t0 = std::chrono::steady_clock::now();
  std::filesystem::path file(model);
  DataSources data = sources;
  std::string vfs_path = model;
  if (std::filesystem::is_regular_file(file)) {
    std::filesystem::path abs = std::filesystem::absolute(file).lexically_normal();
    std::filesystem::path root = abs.parent_path();
    for (std::filesystem::path p = abs.parent_path(); p.has_parent_path() && p != p.parent_path(); p = p.parent_path())
      if (iequals(p.filename().string(), "meshes")) {
        root = p.parent_path();
        break;
      }
    data.data.push_back(root.string());  // last, so that it wins
    vfs_path = std::filesystem::relative(abs, root).string();
  } else if (data.empty()) {
    throw Error(fmt::format("model '{}' is not a file; give data sources to look it up in", model));
  }
  b.lw.vfs = std::make_unique<vfs::Vfs>(open_vfs(data, diag));
  b.lw.encoding = code_page_of(*b.lw.vfs);
  b.load_ms = ms_since(t0);
  auto t1 = std::chrono::steady_clock::now();
  b.library = std::make_unique<tes3::ModelLibrary>(*b.lw.vfs);
  b.scene = tes3::build_model_scene(*b.lw.vfs, *b.library, vfs_path, b.model_view, time);
  if (!b.model_view.error.empty()) diag.errors.push_back(b.model_view.error);
  for (const auto& [t, n] : b.model_view.missing_textures)
    diag.warnings.push_back(fmt::format("{}: texture {} missing ({} use{})", b.model_view.model, t, n, n == 1 ? "" : "s"));
  b.build_ms = ms_since(t1);
  return b;
}

}  // namespace lx::engine
