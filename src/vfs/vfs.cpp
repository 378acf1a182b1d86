#include "vfs/vfs.h"

#include <algorithm>

#include <fmt/format.h>

#include "core/error.h"
#include "core/mapped_file.h"
#include "core/strings.h"
#include "formats/bsa/byte_stream.h"
#include "vfs/folder_index.h"
#include "vfs/glob.h"

namespace lx::vfs {

namespace fs = std::filesystem;

Vfs::Vfs(const Config& config)
    : data_dirs_(config.data_dirs), encoding_(config.encoding), warnings_(config.warnings) {
  // Loose files first, so that archive and content names can be resolved
  // case-insensitively through the same index. Later folders win.
  std::unordered_map<std::string, Node> loose_index;
  for (size_t i = 0; i < data_dirs_.size(); ++i) {
    const fs::path& dir = data_dirs_[i];
    const auto p = static_cast<uint32_t>(providers_.size());
    providers_.push_back({ProviderKind::Folder, dir, dir.string(), nullptr});
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) {
      errors_.push_back(fmt::format("{}: data folder does not exist or is not a folder", dir.string()));
      continue;
    }
    try {
      FolderScan scan = scan_folder(dir);
      warnings_.insert(warnings_.end(), scan.warnings.begin(), scan.warnings.end());
      for (LooseFile& f : scan.files) {
        const auto at = static_cast<uint32_t>(loose_.size());
        loose_.push_back({std::move(f.path), f.size});
        loose_index.insert_or_assign(std::move(f.key), Node{p, at});
      }
    } catch (const Error& e) {
      errors_.push_back(e.what());
    }
  }

  auto resolve = [&](std::string_view name) -> std::optional<fs::path> {
    fs::path direct(name);
    std::error_code ec;
    if (direct.is_absolute()) return fs::is_regular_file(direct, ec) ? std::optional(direct) : std::nullopt;
    auto it = loose_index.find(normalize_path(name));
    if (it == loose_index.end()) return std::nullopt;
    return loose_[it->second.index].path;
  };

  std::vector<fs::path> archive_paths;
  if (config.archives.empty()) {
    std::vector<std::string> names;
    for (const auto& [key, n] : loose_index)
      if (key.find('\\') == std::string::npos && key.ends_with(".bsa")) names.push_back(key);
    std::sort(names.begin(), names.end());
    for (const std::string& k : names) archive_paths.push_back(loose_[loose_index.at(k).index].path);
  } else {
    for (const std::string& name : config.archives) {
      std::optional<fs::path> p = resolve(name);
      if (!p) {
        errors_.push_back(fmt::format("archive '{}' is not in any data folder", name));
        continue;
      }
      if (std::find(archive_paths.begin(), archive_paths.end(), *p) != archive_paths.end()) {
        warnings_.push_back(fmt::format("archive '{}' is listed twice; loaded once, at its first place", name));
        continue;
      }
      archive_paths.push_back(*p);
    }
  }
  for (const fs::path& path : archive_paths) {
    try {
      auto archive = std::make_shared<const bsa::Archive>(bsa::Archive::load(path));
      std::string name = path.filename().string();
      for (const std::string& w : archive->warnings()) warnings_.push_back(name + ": " + w);
      providers_.push_back({ProviderKind::Archive, path, std::move(name), std::move(archive)});
    } catch (const Error& e) {
      // A corrupt archive costs its own files only.
      errors_.push_back(e.what());
    }
  }

  size_t total = loose_index.size();
  for (const Provider& pr : providers_)
    if (pr.archive) total += pr.archive->size();
  index_.reserve(total);
  for (size_t p = 0; p < providers_.size(); ++p) {
    if (!providers_[p].archive) continue;
    const auto& keys = providers_[p].archive->normalized_names();
    for (size_t k = 0; k < keys.size(); ++k)
      if (!keys[k].empty()) index_.insert_or_assign(keys[k], Node{static_cast<uint32_t>(p), static_cast<uint32_t>(k)});
  }
  for (auto& [key, n] : loose_index) index_.insert_or_assign(key, n);

  for (const std::string& name : config.content) {
    std::optional<fs::path> p = resolve(name);
    if (!p) errors_.push_back(fmt::format("content file '{}' is not in any data folder", name));
    content_.push_back({name, p.value_or(fs::path{})});
  }
}

const Vfs::Node* Vfs::node(std::string_view path, std::string* key) const {
  *key = normalize_path(path);
  auto it = index_.find(*key);
  return it == index_.end() ? nullptr : &it->second;
}

FileInfo Vfs::info(const std::string& key, const Node& n) const {
  const Provider& p = providers_[n.provider];
  uint64_t size = p.archive ? p.archive->entries()[n.index].size : loose_[n.index].size;
  return {key, n.provider, size};
}

std::optional<FileInfo> Vfs::find(std::string_view path) const {
  std::string key;
  const Node* n = node(path, &key);
  if (!n) return std::nullopt;
  return info(key, *n);
}

FileData Vfs::read(std::string_view path) const {
  std::string key;
  const Node* n = node(path, &key);
  if (!n) throw IoError(fmt::format("'{}' is not in the VFS", printable(path)));
  const Provider& p = providers_[n->provider];
  if (p.archive) return {p.archive->bytes(p.archive->entries()[n->index]), p.archive->storage()};
  auto file = std::make_shared<const MappedFile>(MappedFile::open(loose_[n->index].path));
  return {file->bytes(), file};
}

std::unique_ptr<std::istream> Vfs::open(std::string_view path) const {
  FileData d = read(path);
  return bsa::make_stream(d.bytes, std::move(d.owner));
}

std::vector<FileInfo> Vfs::list(std::string_view glob) const {
  Glob g(glob);
  std::vector<FileInfo> out;
  for (const auto& [key, n] : index_)
    if (g.matches(key)) out.push_back(info(key, n));
  std::sort(out.begin(), out.end(), [](const FileInfo& a, const FileInfo& b) { return a.path < b.path; });
  return out;
}

}  // namespace lx::vfs
