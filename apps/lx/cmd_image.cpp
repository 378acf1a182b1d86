// lx image: placeholder until the image subcommands land.
#include "lx/cli.h"

namespace lx::cli {

void add_image(CLI::App& app, Context& ctx) {}

}  // namespace lx::cli
