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
#include "engine/data_sources.h"
#include "lx/cli.h"
#include "vfs/vfs.h"

namespace lx::cli {

// The options fill the engine's data sources (src/engine/data_sources.h).
using DataOptions = engine::DataSources;

// `opts` must outlive the parse (keep it in a shared_ptr the callback holds).
void add_data_options(CLI::App* app, DataOptions& opts);

// The VFS the options describe. Warnings go to ctx.err; errors that leave
// the rest usable (a missing folder, a corrupt archive) too, and they set
// ctx.status = 1. Throws lx::Error when no data folder is given at all.
vfs::Vfs build_vfs(const DataOptions& opts, Context& ctx);

// --encoding, else the configuration's, else win1252.
inline CodePage data_code_page(const vfs::Vfs& vfs) { return engine::code_page_of(vfs); }

// Prints what went wrong without stopping the work: warnings as warnings,
// errors as "lx: ..." lines that set ctx.status = 1.
void print_diagnostics(const engine::Diagnostics& diag, Context& ctx);

}  // namespace lx::cli
