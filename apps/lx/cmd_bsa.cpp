// lx bsa: placeholder until the bsa subcommands land.
#include "lx/cli.h"

namespace lx::cli {

void add_bsa(CLI::App& app, Context& ctx) {}

}  // namespace lx::cli
