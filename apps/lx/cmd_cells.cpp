// lx cells [data options] [--json]: every cell the load order defines.
#include <fmt/format.h>

#include "formats/esm/light.h"
#include "lx/cli.h"
#include "lx/world_loader.h"

namespace lx::cli {

void add_cells(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand("cells", "List the cells of the load order (the sample data without data options)");
  auto opts = std::make_shared<DataOptions>();
  auto json = std::make_shared<bool>(false);
  add_data_options(cmd, *opts);
  cmd->add_flag("--json", *json, "Machine-readable output");
  cmd->callback([&ctx, opts, json] {
    LoadedWorld lw = load_world(*opts, ctx);
    nlohmann::json out = nlohmann::json::array();
    for (const tes3::MergedCell* c : lw.world->cells()) {
      size_t lights = 0;
      for (const auto& [k, r] : c->refs)
        if (auto f = lw.world->find_object(r.ref.id); f && f->record.type() == esm::Light::kType) ++lights;
      nlohmann::json j;
      j["name"] = to_utf8(c->label(), lw.encoding);
      j["grid"] = c->interior() ? nlohmann::json(nullptr) : nlohmann::json::array({c->header.grid_x, c->header.grid_y});
      j["interior"] = c->interior();
      j["references"] = c->refs.size();
      j["lights"] = lights;
      out.push_back(std::move(j));
    }
    if (*json) {
      ctx.print_json(out);
      return;
    }
    for (const auto& j : out)
      ctx.out << fmt::format("{:<40} {:>9} {:>6} refs {:>4} lights\n", j["name"].get<std::string>(),
                             j["interior"].get<bool>() ? "interior" : "exterior", j["references"].get<size_t>(),
                             j["lights"].get<size_t>());
  });
}

}  // namespace lx::cli
