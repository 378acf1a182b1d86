#include "lx/data_options.h"

#include "core/error.h"

namespace lx::cli {

void add_data_options(CLI::App* app, DataOptions& opts) {
  // allow_extra_args(false): one value per flag, so "--data A GLOB" leaves
  // GLOB to the command's own positional argument.
  app->add_option("--data", opts.data, "Data folder (repeatable; later folders win)")
      ->allow_extra_args(false)
      ->group("Data");
  app->add_option("--archive", opts.archives,
                  "BSA archive in the data folders, any case (repeatable; later wins; default: every *.bsa)")
      ->allow_extra_args(false)
      ->group("Data");
  app->add_option("--content", opts.content, "Plugin (ESM/ESP) in load order (repeatable)")
      ->allow_extra_args(false)
      ->group("Data");
  app->add_option("--openmw-cfg", opts.openmw_cfg, "Read data=, content=, fallback-archive= from an openmw.cfg")
      ->check(CLI::ExistingFile)
      ->group("Data");
  app->add_option("--morrowind-ini", opts.morrowind_ini,
                  "Read [Game Files] and [Archives] from a Morrowind.ini (data: 'Data Files' beside it)")
      ->check(CLI::ExistingFile)
      ->group("Data");
  app->add_option("--encoding", opts.encoding, "Code page of the game's text: win1250, win1251 or win1252")
      ->check(CLI::Validator(
          [](std::string& v) { return parse_code_page(v) ? std::string() : "unknown encoding '" + v + "'"; },
          "ENCODING"))
      ->group("Data");
}

void print_diagnostics(const engine::Diagnostics& diag, Context& ctx) {
  for (const std::string& w : diag.warnings) ctx.warn(w);
  for (const std::string& e : diag.errors) ctx.err << "lx: " << e << "\n";
  if (!diag.errors.empty()) ctx.status = 1;
}

vfs::Vfs build_vfs(const DataOptions& opts, Context& ctx) {
  engine::Diagnostics diag;
  vfs::Vfs v = engine::open_vfs(opts, diag);
  print_diagnostics(diag, ctx);
  return v;
}

}  // namespace lx::cli
