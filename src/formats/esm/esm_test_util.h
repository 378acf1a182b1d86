// Shared by the esm tests only.
#pragma once

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/test_support.h"

namespace lx::esm::test {

// Every TES3 file under realdata/esm (not the not_tes3 folder), sorted.
inline std::vector<std::filesystem::path> tes3_files(const std::filesystem::path& realdata) {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(realdata / "esm")) {
    if (!e.is_regular_file()) continue;
    std::string ext = e.path().extension().string();
    if (ext != ".esm" && ext != ".esp" && ext != ".omwgame") continue;
    if (e.path().parent_path().filename() == "not_tes3") continue;
    out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

inline nlohmann::json expected_records(const std::filesystem::path& realdata) {
  std::ifstream in(realdata / "esm" / "EXPECTED_records.json");
  return nlohmann::json::parse(in);
}

// "greatness7_tes3/all_types.esp": the key EXPECTED_records.json uses.
inline std::string expected_key(const std::filesystem::path& realdata, const std::filesystem::path& file) {
  return std::filesystem::relative(file, realdata / "esm").generic_string();
}

}  // namespace lx::esm::test

namespace lx::esm {
// Bytes of a string (NULs included when the view has them).
inline std::vector<uint8_t> test_bytes(std::string_view s) { return {s.begin(), s.end()}; }
}  // namespace lx::esm
