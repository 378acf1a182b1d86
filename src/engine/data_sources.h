// Where the game data is: data folders, archives and plugins named one by
// one, or read from an openmw.cfg / Morrowind.ini, and the VFS they give.
// The command line's --data, --archive, --content, --openmw-cfg,
// --morrowind-ini and --encoding fill one of these; so do the Python
// module's keyword arguments.
//
// The configuration files come first and the folders, archives and plugins
// named one by one after them, so that those win.
#pragma once

#include <string>
#include <vector>

#include "core/encoding.h"
#include "vfs/config.h"
#include "vfs/vfs.h"

namespace lx::engine {

struct DataSources {
  std::vector<std::string> data;      // data folders, later wins
  std::vector<std::string> archives;  // BSAs in the data folders (default: every *.bsa at their top)
  std::vector<std::string> content;   // plugins, in load order
  std::string openmw_cfg;             // data=, content=, fallback-archive=, encoding= lines
  std::string morrowind_ini;          // [Game Files], [Archives]; data is "Data Files" beside it
  std::string encoding;               // win1250 | win1251 | win1252; empty: the configuration's

  // True when nothing at all is named (the front ends then use the sample data).
  bool empty() const;
};

// What went wrong without stopping the work: a missing folder, a corrupt
// archive or plugin. Errors mean the result lacks something the user named.
struct Diagnostics {
  std::vector<std::string> warnings;
  std::vector<std::string> errors;
};

// The configuration the sources describe. Throws IoError when a named
// configuration file cannot be read, lx::Error for an unknown encoding.
vfs::Config config_of(const DataSources& sources);

// The VFS the sources describe; its warnings and errors are appended to
// `diag`. Throws lx::Error when no data folder is named at all.
vfs::Vfs open_vfs(const DataSources& sources, Diagnostics& diag);

// The configuration's encoding, else win1252.
CodePage code_page_of(const vfs::Vfs& vfs);

}  // namespace lx::engine
