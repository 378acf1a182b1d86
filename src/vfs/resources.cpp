// How the game turns the names written in NIFs and plugins into VFS paths.
#include <algorithm>
#include <array>

#include "core/strings.h"
#include "vfs/vfs.h"

namespace lx::vfs {

namespace {

// The extension starts at the last '.' after the last separator.
std::string with_extension(const std::string& path, std::string_view ext) {
  size_t dot = path.rfind('.');
  size_t sep = path.rfind('\\');
  if (dot == std::string::npos || (sep != std::string::npos && dot < sep)) return path;
  return path.substr(0, dot) + std::string(ext);
}

std::string base_name(const std::string& path) {
  size_t sep = path.rfind('\\');
  return sep == std::string::npos ? path : path.substr(sep + 1);
}

}  // namespace

std::vector<std::string> Vfs::texture_candidates(std::string_view name) {
  std::string p = normalize_path(name);
  if (p.empty()) return {};
  // Texture names in NIFs often carry the author's own path
  // ("c:\work\data files\textures\x.tga"): keep what follows the textures
  // (or bookart) folder, or put the name under textures\.
  bool placed = false;
  for (std::string_view top : std::array<std::string_view, 2>{"textures", "bookart"}) {
    std::string dir = std::string(top) + "\\";
    if (p.starts_with(dir)) {
      placed = true;
      break;
    }
    size_t at = p.find("\\" + dir);
    if (at != std::string::npos) {
      p.erase(0, at + 1);
      placed = true;
      break;
    }
  }
  if (!placed) p = "textures\\" + p;

  std::vector<std::string> out;
  auto add = [&](std::string s) {
    if (std::find(out.begin(), out.end(), s) == out.end()) out.push_back(std::move(s));
  };
  const std::string dds = with_extension(p, ".dds");
  add(dds);
  add(p);
  add("textures\\" + base_name(dds));
  add("textures\\" + base_name(p));
  return out;
}

std::optional<std::string> Vfs::resolve_texture(std::string_view name) const {
  for (std::string& c : texture_candidates(name))
    if (index_.count(c)) return std::move(c);
  return std::nullopt;
}

std::string Vfs::resolve_mesh(std::string_view modl) { return normalize_path("meshes\\" + std::string(modl)); }

}  // namespace lx::vfs
