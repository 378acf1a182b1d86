// Where a writer may write. Every name that comes from a file (an archive
// entry, a texture name, a cell name turned into a file name) goes through
// safe_join before anything is created, so that no input can make lxengine
// write outside the folder a user named.
#pragma once

#include <filesystem>
#include <string_view>

namespace lx {

// root / name, with `\` and `/` both taken as separators. Refuses (throws
// RefusedError naming the entry) a name that is empty, absolute, starts with
// a drive letter ("C:"), contains a NUL byte or a ".." component, or that
// would otherwise resolve outside root.
std::filesystem::path safe_join(const std::filesystem::path& root, std::string_view name);

}  // namespace lx
