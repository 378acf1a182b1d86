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

vfs::Config data_config(const DataOptions& opts) {
  vfs::Config cfg;
  if (!opts.openmw_cfg.empty()) cfg.append(vfs::read_openmw_cfg(opts.openmw_cfg));
  if (!opts.morrowind_ini.empty()) cfg.append(vfs::read_morrowind_ini(opts.morrowind_ini));
  vfs::Config cli;
  cli.data_dirs.assign(opts.data.begin(), opts.data.end());
  cli.archives = opts.archives;
  cli.content = opts.content;
  if (!opts.encoding.empty()) cli.encoding = parse_code_page(opts.encoding);
  cfg.append(cli);
  return cfg;
}

vfs::Vfs build_vfs(const DataOptions& opts, Context& ctx) {
  vfs::Config cfg = data_config(opts);
  if (cfg.data_dirs.empty())
    throw Error("no data folder: give --data DIR, --openmw-cfg FILE or --morrowind-ini FILE");
  vfs::Vfs v(cfg);
  for (const std::string& w : v.warnings()) ctx.warn(w);
  for (const std::string& e : v.errors()) ctx.err << "lx: " << e << "\n";
  if (!v.errors().empty()) ctx.status = 1;
  return v;
}

CodePage data_code_page(const vfs::Vfs& vfs) { return vfs.encoding().value_or(CodePage::Win1252); }

}  // namespace lx::cli
