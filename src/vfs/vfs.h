// The virtual file system: one namespace of normalised paths
// ("meshes\f\furn_com_chair_01.nif") over data folders and BSA archives,
// with OpenMW's precedence: a later archive wins over an earlier one, and a
// loose file in any data folder wins over every archive (among folders, the
// later one wins).
//
// Everything is resolved once, in the constructor; afterwards a Vfs is
// immutable, so any number of threads may look up and read at once.
// Problems that leave the rest usable (a missing folder, a corrupt or missing
// archive, a content file that is not there) are collected in errors() and
// the Vfs serves what it could load.
#pragma once

#include <cstdint>
#include <filesystem>
#include <istream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "core/byte_reader.h"
#include "formats/bsa/archive.h"
#include "vfs/config.h"

namespace lx::vfs {

enum class ProviderKind { Folder, Archive };

struct Provider {
  ProviderKind kind;
  std::filesystem::path path;  // the data folder, or the archive file
  std::string name;            // for listings: the folder path, or the archive's file name
  std::shared_ptr<const bsa::Archive> archive;  // archives only
};

struct FileInfo {
  std::string path;     // normalised
  size_t provider = 0;  // index into Vfs::providers()
  uint64_t size = 0;
};

struct ContentFile {
  std::string name;             // as listed
  std::filesystem::path path;   // empty when no data folder has it
};

// A file's bytes and whatever keeps them alive (the archive's mapping, or the
// loose file's own); valid for as long as this object lives.
struct FileData {
  Bytes bytes;
  std::shared_ptr<const void> owner;
};

class Vfs {
 public:
  Vfs() = default;
  explicit Vfs(const Config& config);
  Vfs(Vfs&&) noexcept = default;
  Vfs& operator=(Vfs&&) noexcept = default;

  bool exists(std::string_view path) const { return find(path).has_value(); }
  // Any case, '/' or '\'.
  std::optional<FileInfo> find(std::string_view path) const;
  // Throws IoError naming the path when it is not in the VFS.
  std::unique_ptr<std::istream> open(std::string_view path) const;
  FileData read(std::string_view path) const;
  // Every path that matches the glob (see glob.h), sorted.
  std::vector<FileInfo> list(std::string_view glob = "*") const;
  size_t size() const { return index_.size(); }

  // A texture name from a NIF or a plugin, resolved as the game does
  // (FORMATS.md §3.4); nullopt when no candidate exists.
  std::optional<std::string> resolve_texture(std::string_view name) const;
  // The candidates resolve_texture tries, in order.
  static std::vector<std::string> texture_candidates(std::string_view name);
  // "meshes\" + MODL, normalised.
  static std::string resolve_mesh(std::string_view modl);

  const std::vector<Provider>& providers() const { return providers_; }
  const Provider& provider(const FileInfo& f) const { return providers_[f.provider]; }
  const std::vector<std::filesystem::path>& data_dirs() const { return data_dirs_; }
  const std::vector<ContentFile>& content() const { return content_; }
  std::optional<CodePage> encoding() const { return encoding_; }
  const std::vector<std::string>& errors() const { return errors_; }
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  struct Node {
    uint32_t provider;
    uint32_t index;  // archive entry, or index into loose_
  };
  struct Loose {
    std::filesystem::path path;
    uint64_t size;
  };
  const Node* node(std::string_view path, std::string* key) const;
  FileInfo info(const std::string& key, const Node& n) const;

  std::vector<std::filesystem::path> data_dirs_;
  std::vector<Provider> providers_;
  std::vector<Loose> loose_;
  std::unordered_map<std::string, Node> index_;
  std::vector<ContentFile> content_;
  std::optional<CodePage> encoding_;
  std::vector<std::string> errors_;
  std::vector<std::string> warnings_;
};

}  // namespace lx::vfs
