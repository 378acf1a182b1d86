// lx sample OUTDIR: lxengine's own sample data set (see sample/sample.h),
// written as a complete Data Files folder with an openmw.cfg.
#include <fmt/format.h>

#include <memory>

#include "core/error.h"
#include "lx/cli.h"
#include "sample/sample.h"

namespace lx::cli {

namespace {

struct SampleArgs {
  std::string dir;
  bool json = false, force = false;
};

nlohmann::json type_counts(const std::map<esm::FourCC, size_t>& counts) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [type, n] : counts) j[type.str()] = n;
  return j;
}

nlohmann::json ref_effects(const std::vector<sample::RefEffect>& effects) {
  nlohmann::json j = nlohmann::json::array();
  for (const sample::RefEffect& e : effects)
    j.push_back({{"cell", e.cell}, {"index", e.index}, {"master", e.master}, {"id", e.id}});
  return j;
}

nlohmann::json records(const std::vector<std::pair<esm::FourCC, std::string>>& list) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& [type, id] : list) j.push_back({{"type", type.str()}, {"id", id}});
  return j;
}

nlohmann::json manifest_json(const sample::Manifest& m, const std::string& dir) {
  nlohmann::json files = nlohmann::json::array();
  for (const sample::FileManifest& f : m.files) files.push_back({{"name", f.name}, {"size", f.size}});
  nlohmann::json cells = nlohmann::json::array();
  for (const sample::CellManifest& c : m.cells) {
    nlohmann::json j = {{"name", c.name},
                        {"interior", c.interior},
                        {"refs", c.refs},
                        {"lights", c.lights},
                        {"lights_on", c.lights_on},
                        {"refs_after_patch", c.refs_after_patch},
                        {"lights_after_patch", c.lights_after_patch}};
    if (!c.interior) {
      j["grid"] = {c.grid_x, c.grid_y};
      j["land"] = c.has_land;
    }
    cells.push_back(std::move(j));
  }
  return {{"outdir", dir},
          {"files", files},
          {"esm_records", type_counts(m.esm_records)},
          {"patch_records", type_counts(m.patch_records)},
          {"cells", cells},
          {"models", m.models},
          {"textures", m.textures},
          {"patch",
           {{"overridden", records(m.patch.overridden)},
            {"added", records(m.patch.added)},
            {"deleted_refs", ref_effects(m.patch.deleted_refs)},
            {"replaced_refs", ref_effects(m.patch.replaced_refs)},
            {"added_refs", ref_effects(m.patch.added_refs)}}},
          {"seconds", m.seconds}};
}

void run_sample(const SampleArgs& a, Context& ctx) {
  sample::WriteOptions options;
  options.force = a.force;
  sample::Manifest m = sample::write_sample(a.dir, options);
  if (a.json) {
    ctx.print_json(manifest_json(m, a.dir));
    return;
  }
  for (const sample::FileManifest& f : m.files)
    ctx.out << fmt::format("wrote {:<20} {:>9} bytes\n", f.name, f.size);
  for (const sample::CellManifest& c : m.cells) {
    std::string name = c.interior ? "'" + c.name + "'" : fmt::format("exterior {},{}", c.grid_x, c.grid_y);
    ctx.out << fmt::format("  {:<20} {:>4} refs, {:>2} lights", name, c.refs, c.lights);
    if (c.refs_after_patch != c.refs || c.lights_after_patch != c.lights)
      ctx.out << fmt::format(" ({} refs, {} lights with {})", c.refs_after_patch, c.lights_after_patch,
                             sample::kPatchName);
    ctx.out << "\n";
  }
  ctx.out << fmt::format("{} models, {} textures in {}; generated in {:.0f} ms into {}\n", m.models.size(),
                         m.textures.size(), sample::kBsaName, m.seconds * 1000, a.dir);
}

}  // namespace

void add_sample(CLI::App& app, Context& ctx) {
  auto args = std::make_shared<SampleArgs>();
  auto* cmd = app.add_subcommand(
      "sample", "Write lxengine's sample data (lxsample.esm, lxsample_patch.esp, lxsample.bsa, openmw.cfg)");
  cmd->add_option("OUTDIR", args->dir, "Output folder (created if missing; only ever written inside)")->required();
  cmd->add_flag("--json", args->json, "Print the manifest: files, record counts, cells, models, textures, patch");
  cmd->add_flag("--force", args->force, "Overwrite files of those names that are not sample files");
  cmd->callback([&ctx, args] { run_sample(*args, ctx); });
}

}  // namespace lx::cli
