// Where the game's data comes from: data folders, archives and the content
// list, given on the command line or read from an OpenMW openmw.cfg or a
// vanilla Morrowind.ini. Reading a configuration never fails on a value it
// cannot use: it skips it and says why in `warnings`.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/encoding.h"

namespace lx::vfs {

struct Config {
  // Later folders win over earlier ones.
  std::vector<std::filesystem::path> data_dirs;
  // Archive file names, resolved case-insensitively in the data folders (an
  // absolute path is used as it is); later archives win. Empty means every
  // *.bsa at the top of the data folders, in name order.
  std::vector<std::string> archives;
  // Plugin file names in load order, resolved like the archives.
  std::vector<std::string> content;
  std::optional<CodePage> encoding;
  std::vector<std::string> warnings;

  // Adds `later` after this configuration (its folders and archives win).
  void append(const Config& later);
};

// openmw.cfg: data= (OpenMW's quoting: a value that starts with '"' ends at
// the next unescaped '"', and '&' escapes the character after it; relative
// folders are relative to the file's folder), data-local=, content=,
// fallback-archive=, encoding= and replace=. ?userdata?-style tokens are not
// resolved: such a folder is skipped with a warning. Throws IoError when the
// file cannot be read.
Config read_openmw_cfg(const std::filesystem::path& file);
Config parse_openmw_cfg(std::string_view text, const std::filesystem::path& dir, std::string_view name = "openmw.cfg");

// Morrowind.ini: [Game Files] GameFileN= and [Archives] Archive N=, in the
// order of N; the data folder is "Data Files" beside the ini (any case).
// Morrowind.bsa comes first, as the game loads it without a listing, when it
// exists and the ini does not list it.
Config read_morrowind_ini(const std::filesystem::path& file);
// The same for text already read; `file` is where the ini would be (its
// folder is searched for "Data Files", its name is used in warnings).
Config parse_morrowind_ini(std::string_view text, const std::filesystem::path& file);

// The value of a path setting as OpenMW reads it. `trailing` receives what
// followed the closing quote (OpenMW ignores it with a warning).
std::string unquote_cfg_path(std::string_view value, std::string* trailing = nullptr);

}  // namespace lx::vfs
