// GMST (FORMATS.md 1.8): a game setting, one of string, integer or float.
#pragma once

#include <cstdint>
#include <string>
#include <variant>

#include "formats/esm/record.h"
#include "formats/esm/record_writer.h"

namespace lx::esm {

struct GameSetting {
  static constexpr FourCC kType = "GMST";

  uint32_t record_flags = 0;
  std::string id;  // NAME; its first letter (s, i, f) usually matches the type
  // STRV, INTV or FLTV; monostate when none is present (a typo'd field, say).
  std::variant<std::monostate, std::string, int32_t, float> value;
  bool deleted = false;

  static GameSetting load(const RecordView& r);
  void save(RecordWriter& w) const;

  bool operator==(const GameSetting&) const = default;
};

}  // namespace lx::esm
