// A deterministic archive for the benchmarks: `files` entries with
// Morrowind-like names and sizes, packed with the writer.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_set>
#include <vector>

#include <fmt/format.h>

#include "formats/bsa/writer.h"

namespace lx::bsa {

inline std::vector<uint8_t> synthetic_archive(size_t files, std::vector<std::string>* names_out = nullptr) {
  static const char* const kDirs[] = {"meshes\\f", "meshes\\x", "meshes\\i", "meshes\\r", "textures", "icons\\a", "icons\\m"};
  uint64_t state = 0x9E3779B97F4A7C15ull;
  auto next = [&] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<uint32_t>(state >> 33);
  };
  std::vector<std::string> names;
  std::vector<std::vector<uint8_t>> data;
  names.reserve(files);
  data.reserve(files);
  // The hash is weak (XOR of the first half): structured names collide
  // easily, and the writer refuses collisions, so such a name is redrawn.
  std::unordered_set<uint64_t> used;
  for (size_t i = 0; i < files; ++i) {
    const char* dir = kDirs[next() % 7];
    std::string name;
    do {
      name = fmt::format("{}\\obj_{:05}_{:x}.{}", dir, i, next() % 65536, dir[0] == 'm' ? "nif" : "dds");
    } while (!used.insert(hash_path(name).value()).second);
    names.push_back(std::move(name));
    std::vector<uint8_t> d(64 + next() % 4032);
    for (auto& b : d) b = static_cast<uint8_t>(next());
    data.push_back(std::move(d));
  }
  std::vector<PackEntry> in;
  in.reserve(files);
  for (size_t i = 0; i < files; ++i) in.push_back({names[i], {data[i].data(), data[i].size()}});
  if (names_out) *names_out = names;
  return pack(in);
}

}  // namespace lx::bsa
