// lx render: placeholder until the renderers land.
#include "lx/cli.h"

namespace lx::cli {

void add_render(CLI::App& app, Context& ctx) {}

}  // namespace lx::cli
