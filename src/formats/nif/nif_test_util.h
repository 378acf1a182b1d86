// Shared by the NIF tests: the realdata NIFs and their expected values.
#pragma once

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/mapped_file.h"
#include "core/test_support.h"

namespace lx::nif::test {

inline std::filesystem::path nif_dir(const std::filesystem::path& realdata) { return realdata / "nif"; }

// Every 4.0.0.2 NIF/KF under realdata/nif, as paths relative to that folder
// ("greatness7_tes3/all_types.nif"), sorted; not_4.0.0.2 is left out.
inline std::vector<std::string> realdata_nifs(const std::filesystem::path& realdata) {
  std::vector<std::string> out;
  auto root = nif_dir(realdata);
  for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
    if (!e.is_regular_file()) continue;
    auto rel = std::filesystem::relative(e.path(), root).generic_string();
    if (rel.starts_with("not_4.0.0.2/")) continue;
    auto ext = e.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext == ".nif" || ext == ".kf") out.push_back(rel);
  }
  std::sort(out.begin(), out.end());
  return out;
}

inline nlohmann::json load_json(const std::filesystem::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

}  // namespace lx::nif::test
