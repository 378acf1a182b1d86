// lx vfs: placeholder until the vfs subcommands land.
#include "lx/cli.h"

namespace lx::cli {

void add_vfs(CLI::App& app, Context& ctx) {}

}  // namespace lx::cli
