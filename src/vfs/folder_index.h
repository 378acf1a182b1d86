// The loose files of one data folder, indexed once by their normalised path
// ("meshes\f\furn_com_chair_01.nif" -> Data/Meshes/F/Furn_Com_Chair_01.NIF),
// so that case-insensitive lookups never probe the disk.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lx::vfs {

struct LooseFile {
  std::string key;  // normalize_path of the path relative to the folder
  std::filesystem::path path;
  uint64_t size = 0;
};

struct FolderScan {
  std::vector<LooseFile> files;  // sorted by key, one per key
  std::vector<std::string> warnings;
};

// Every regular file under dir (symbolic links to files included; linked
// folders are not followed, which keeps a link loop from hanging the scan).
// Two files whose names differ only in case map to one key: the first by
// byte order of the real path is kept and the other reported. Throws IoError
// when dir cannot be listed.
FolderScan scan_folder(const std::filesystem::path& dir);

// The child of dir whose name equals `name` ASCII case-insensitively (an
// exact match first), or nullopt.
std::optional<std::filesystem::path> find_child_icase(const std::filesystem::path& dir, std::string_view name);

}  // namespace lx::vfs
