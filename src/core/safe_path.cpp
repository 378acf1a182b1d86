#include "core/safe_path.h"

#include "core/error.h"
#include "core/strings.h"

namespace lx {

std::filesystem::path safe_join(const std::filesystem::path& root, std::string_view name) {
  auto refuse = [&](std::string_view why) -> RefusedError {
    return RefusedError("refused entry name '" + printable(name) + "': " + std::string(why));
  };
  if (name.empty()) throw refuse("empty name");
  if (name.find('\0') != std::string_view::npos) throw refuse("contains a NUL byte");
  if (name.front() == '/' || name.front() == '\\') throw refuse("absolute path");
  if (name.size() >= 2 && name[1] == ':' &&
      ((name[0] >= 'a' && name[0] <= 'z') || (name[0] >= 'A' && name[0] <= 'Z')))
    throw refuse("drive letter");
  std::filesystem::path out = root;
  size_t start = 0;
  while (start <= name.size()) {
    size_t end = name.find_first_of("/\\", start);
    if (end == std::string_view::npos) end = name.size();
    std::string_view part = name.substr(start, end - start);
    if (part == "..") throw refuse("'..' component");
    if (!part.empty() && part != ".") out /= std::string(part);
    start = end + 1;
  }
  if (out == root) throw refuse("names no file");
  return out;
}

}  // namespace lx
