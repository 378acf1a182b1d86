#include "vfs/folder_index.h"

#include <algorithm>

#include <fmt/format.h>

#include "core/error.h"
#include "core/strings.h"

namespace lx::vfs {

namespace fs = std::filesystem;

FolderScan scan_folder(const fs::path& dir) {
  FolderScan scan;
  std::error_code ec;
  auto fail = [&] {
    IoError e("cannot list the folder: " + ec.message());
    e.set_file(dir.string());
    return e;
  };
  fs::recursive_directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec), end;
  if (ec) throw fail();
  std::vector<LooseFile> all;
  for (; it != end; it.increment(ec)) {
    if (ec) throw fail();
    std::error_code fe;
    if (!it->is_regular_file(fe)) continue;
    uint64_t size = it->file_size(fe);
    if (fe) continue;  // vanished or unreadable since it was listed
    all.push_back({normalize_path(it->path().lexically_relative(dir).generic_string()), it->path(), size});
  }
  std::sort(all.begin(), all.end(), [](const LooseFile& a, const LooseFile& b) {
    return a.key != b.key ? a.key < b.key : a.path.native() < b.path.native();
  });
  for (LooseFile& f : all) {
    if (!scan.files.empty() && scan.files.back().key == f.key) {
      scan.warnings.push_back(fmt::format("{} and {} differ only in case; using the first",
                                          scan.files.back().path.string(), f.path.string()));
      continue;
    }
    scan.files.push_back(std::move(f));
  }
  return scan;
}

std::optional<fs::path> find_child_icase(const fs::path& dir, std::string_view name) {
  std::error_code ec;
  if (fs::exists(dir / name, ec)) return dir / name;
  std::optional<fs::path> found;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    std::string child = it->path().filename().string();
    // Byte order decides between several case variants, not readdir order.
    if (iequals(child, name) && (!found || child < found->filename().string())) found = it->path();
  }
  return found;
}

}  // namespace lx::vfs
