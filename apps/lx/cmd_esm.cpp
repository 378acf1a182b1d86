// lx esm: placeholder until the esm subcommands land.
#include "lx/cli.h"

namespace lx::cli {

void add_esm(CLI::App& app, Context& ctx) {}

}  // namespace lx::cli
