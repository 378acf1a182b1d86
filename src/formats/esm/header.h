// The TES3 header record (FORMATS.md 1.2): HEDR, then MAST/DATA pairs.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "formats/esm/record.h"
#include "formats/esm/record_writer.h"

namespace lx::esm {

// HEDR file types as OpenMW reads them.
namespace file_type {
constexpr uint32_t kEsp = 0;
constexpr uint32_t kEsm = 1;
constexpr uint32_t kEss = 32;
}  // namespace file_type
// "esp", "esm", "ess" or "unknown".
std::string_view file_type_name(uint32_t type);

// HEDR versions: 1.2 for original Morrowind files, 1.3 for Tribunal and later.
constexpr float kVersion12 = 1.2f;
constexpr float kVersion13 = 1.3f;

struct Master {
  std::string name;   // code-page bytes, e.g. "Morrowind.esm"
  uint64_t size = 0;  // informational: the master's size when this file was saved

  bool operator==(const Master&) const = default;
};

struct Header {
  static constexpr FourCC kType = "TES3";
  static constexpr size_t kAuthorSize = 32;
  static constexpr size_t kDescriptionSize = 256;

  uint32_t flags = 0;  // record flags
  float version = kVersion13;
  uint32_t file_type = file_type::kEsp;
  std::string author;       // code-page bytes, at most 32
  std::string description;  // code-page bytes, at most 256
  // What HEDR claims; often wrong (count the records instead). PluginWriter
  // fills in the real count.
  uint32_t record_count = 0;
  std::vector<Master> masters;  // in the order of the file: FRMR master indices count from 1 here
  std::optional<uint32_t> form;  // OpenMW's FORM field before HEDR

  // Throws FormatError when HEDR is missing or short.
  static Header load(const RecordView& r);
  // Writes the whole record. `count_at`, when given, receives the buffer
  // position of the HEDR record count (so a writer can patch it later).
  // Throws RefusedError when author or description does not fit.
  void save(RecordWriter& w, size_t* count_at = nullptr) const;

  bool operator==(const Header&) const = default;
};

}  // namespace lx::esm
