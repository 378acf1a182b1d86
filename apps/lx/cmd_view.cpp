// lx view [data options] [--cell C] [render options] [--script FILE]: the
// interactive viewer (view_app.h). lx render --window opens the same window.
#include <memory>

#include "lx/cli.h"
#include "lx/data_options.h"
#include "lx/render_options.h"
#include "lx/view_app.h"
#include "lx/world_options.h"

namespace lx::cli {

namespace {

struct ViewArgs {
  DataOptions data;
  CellOptions cell;
  RenderChoices choices;
  std::string script;
};

}  // namespace

void add_view(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand("view", "Open a cell in a window with panels (cells, render options, lights)");
  auto a = std::make_shared<ViewArgs>();
  add_data_options(cmd, a->data);
  add_cell_options(cmd, a->cell, true);
  add_render_options(cmd, a->choices);
  cmd->add_option("--script", a->script,
                  "Drive the window from a file, one command a line: cell, camera, set, resize, key, wait, "
                  "trace, screenshot, quit");
  cmd->callback([&ctx, a, cmd] {
    a->choices.spp_given = cmd->count("--spp") > 0;  // the trace's cap when given, else 1024 (view_trace.cpp)
    if (int status = run_view(a->data, a->cell, a->choices, a->script, ctx)) ctx.status = status;
  });
}

}  // namespace lx::cli
