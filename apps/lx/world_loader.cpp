#include "lx/world_loader.h"

namespace lx::cli {

LoadedWorld load_world(const DataOptions& opts, Context& ctx) {
  engine::Diagnostics diag;
  LoadedWorld lw = engine::load_world(opts, diag);
  print_diagnostics(diag, ctx);
  return lw;
}

}  // namespace lx::cli
