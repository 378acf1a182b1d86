// The data options every command that reads game data takes (lx vfs, and
// later cells, scene, render): where the data folders, archives and plugins
// are, either given one by one or read from openmw.cfg / Morrowind.ini.
//
//   --data DIR          a data folder (repeatable; later wins)
//   --archive NAME      a BSA in the data folders (repeatable; later wins;
//                       default: every *.bsa at the top of the data folders)
//   --content FILE      a plugin, in load order (repeatable)
//   --openmw-cfg FILE   data=, content=, fallback-archive=, encoding= lines
//   --morrowind-ini F   [Game Files], [Archives]; data is "Data Files" beside it
//   --encoding CP       win1250 | win1251 | win1252 (text in plugins and names)
//
// The configuration files come first and the command line's own folders,
// archives and plugins after them, so that those win.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/encoding.h"
#include "lx/cli.h"
#include "vfs/config.h"
#include "vfs/vfs.h"

namespace lx::cli {

struct DataOptions {
  std::vector<std::string> data;
  std::vector<std::string> archives;
  std::vector<std::string> content;
  std::string openmw_cfg;
  std::string morrowind_ini;
  std::string encoding;
};

// `opts` must outlive the parse (keep it in a shared_ptr the callback holds).
void add_data_options(CLI::App* app, DataOptions& opts);

// The configuration the options describe. Throws IoError when a named
// configuration file cannot be read.
vfs::Config data_config(const DataOptions& opts);

// The VFS the options describe. Warnings go to ctx.err; errors that leave
// the rest usable (a missing folder, a corrupt archive) too, and they set
// ctx.status = 1. Throws lx::Error when no data folder is given at all.
vfs::Vfs build_vfs(const DataOptions& opts, Context& ctx);

// --encoding, else the configuration's, else win1252.
CodePage data_code_page(const vfs::Vfs& vfs);

}  // namespace lx::cli
