// GLOB (FORMATS.md 1.8): a global script variable. The value is stored as a
// float whatever the type.
#pragma once

#include <cstdint>
#include <string>

#include "formats/esm/record.h"
#include "formats/esm/record_writer.h"

namespace lx::esm {

struct Global {
  static constexpr FourCC kType = "GLOB";

  uint32_t record_flags = 0;
  std::string id;   // NAME
  char kind = 'f';  // FNAM: 's' short, 'l' long, 'f' float
  float value = 0;  // FLTV
  bool deleted = false;

  static Global load(const RecordView& r);
  void save(RecordWriter& w) const;

  bool operator==(const Global&) const = default;
};

}  // namespace lx::esm
