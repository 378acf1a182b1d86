#include "engine/world_loader.h"

#include <cstdlib>
#include <system_error>

#include "sample/sample.h"

#ifndef LX_BUILD_SAMPLE_DIR
#define LX_BUILD_SAMPLE_DIR ""
#endif

namespace lx::engine {

std::filesystem::path default_sample_dir() {
  if (const char* env = std::getenv("LX_SAMPLE_DIR"); env && *env) return env;
  // An lx installed from a package was built in a folder that is not on the
  // user's machine: the build folder counts only where it still exists.
  std::filesystem::path build = LX_BUILD_SAMPLE_DIR;
  std::error_code ec;
  if (!build.empty() && std::filesystem::is_directory(build.parent_path(), ec)) return build;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
    return std::filesystem::path(xdg) / "lxengine" / "sample";
  if (const char* home = std::getenv("HOME"); home && *home)
    return std::filesystem::path(home) / ".cache" / "lxengine" / "sample";
  return std::filesystem::temp_directory_path() / "lxengine-sample";
}

LoadedWorld load_world(const DataSources& sources, Diagnostics& diag, const std::filesystem::path& sample_dir) {
  LoadedWorld out;
  DataSources effective = sources;
  if (sources.empty()) {
    sample::ensure_sample(sample_dir);
    effective.openmw_cfg = (sample_dir / std::string(sample::kConfigName)).string();
    out.sample = true;
  }
  out.vfs = std::make_unique<vfs::Vfs>(open_vfs(effective, diag));
  out.encoding = code_page_of(*out.vfs);
  out.world = std::make_unique<tes3::World>(tes3::World::load(*out.vfs, out.encoding));
  diag.warnings.insert(diag.warnings.end(), out.world->warnings().begin(), out.world->warnings().end());
  diag.errors.insert(diag.errors.end(), out.world->errors().begin(), out.world->errors().end());
  if (out.vfs->content().empty())
    diag.warnings.push_back("no content files: nothing to show (give --content or an openmw.cfg)");
  return out;
}

}  // namespace lx::engine
