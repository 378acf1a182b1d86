// REGN (FORMATS.md 1.8): weather chances, map colour and ambient sounds of
// a region of exterior cells.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "formats/esm/record.h"
#include "formats/esm/record_writer.h"

namespace lx::esm {

struct RegionSound {
  std::string sound;   // char[32]
  uint8_t chance = 0;  // percent
  bool operator==(const RegionSound&) const = default;
};

struct Region {
  static constexpr FourCC kType = "REGN";

  uint32_t record_flags = 0;
  std::string id;     // NAME
  std::string name;   // FNAM
  // WEAT, in %: clear, cloudy, foggy, overcast, rain, thunder, ash, blight,
  // and (Bloodmoon and later, 10 bytes) snow, blizzard. Empty when absent.
  std::vector<uint8_t> weather;
  std::string sleep_creature;  // BNAM: leveled list met when sleeping
  std::optional<uint32_t> map_color;  // CNAM: 0x00BBGGRR
  std::vector<RegionSound> sounds;    // SNAM, repeated
  bool deleted = false;

  static Region load(const RecordView& r);
  void save(RecordWriter& w) const;

  bool operator==(const Region&) const = default;
};

}  // namespace lx::esm
