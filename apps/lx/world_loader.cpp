#include "lx/world_loader.h"

#include "core/error.h"
#include "sample/sample.h"

#ifndef LX_DEFAULT_SAMPLE_DIR
#define LX_DEFAULT_SAMPLE_DIR "build/sample"
#endif

namespace lx::cli {

bool no_data_options(const DataOptions& o) {
  return o.data.empty() && o.archives.empty() && o.content.empty() && o.openmw_cfg.empty() &&
         o.morrowind_ini.empty();
}

std::filesystem::path default_sample_dir() {
  if (const char* env = std::getenv("LX_SAMPLE_DIR"); env && *env) return env;
  return LX_DEFAULT_SAMPLE_DIR;
}

LoadedWorld load_world(const DataOptions& opts, Context& ctx) {
  LoadedWorld out;
  DataOptions effective = opts;
  if (no_data_options(opts)) {
    std::filesystem::path dir = default_sample_dir();
    sample::ensure_sample(dir);
    effective.openmw_cfg = (dir / "openmw.cfg").string();
    out.sample = true;
  }
  out.vfs = std::make_unique<vfs::Vfs>(build_vfs(effective, ctx));
  out.encoding = data_code_page(*out.vfs);
  out.world = std::make_unique<tes3::World>(tes3::World::load(*out.vfs, out.encoding));
  for (const std::string& w : out.world->warnings()) ctx.warn(w);
  for (const std::string& e : out.world->errors()) {
    ctx.err << "lx: " << e << "\n";
    ctx.status = 1;
  }
  if (out.vfs->content().empty()) ctx.warn("no content files: nothing to show (give --content or an openmw.cfg)");
  return out;
}

}  // namespace lx::cli
