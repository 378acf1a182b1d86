// lx nif: placeholder until the nif subcommands land.
#include "lx/cli.h"

namespace lx::cli {

void add_nif(CLI::App& app, Context& ctx) {}

}  // namespace lx::cli
