// LIGH (FORMATS.md 1.6): a light source, with or without a mesh.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "formats/esm/record.h"
#include "formats/esm/record_writer.h"

namespace lx::esm {

// LHDT flags.
namespace light_flags {
constexpr uint32_t kDynamic = 0x001;  // ignored by OpenMW's renderer
constexpr uint32_t kCanCarry = 0x002;
constexpr uint32_t kNegative = 0x004;  // darkness
constexpr uint32_t kFlicker = 0x008;
constexpr uint32_t kFire = 0x010;
constexpr uint32_t kOffByDefault = 0x020;
constexpr uint32_t kFlickerSlow = 0x040;
constexpr uint32_t kPulse = 0x080;
constexpr uint32_t kPulseSlow = 0x100;
}  // namespace light_flags

struct Light {
  static constexpr FourCC kType = "LIGH";

  uint32_t record_flags = 0;
  std::string id;      // NAME
  std::string model;   // MODL; empty for a light without a mesh
  std::string name;    // FNAM
  std::string icon;    // ITEX
  std::string sound;   // SNAM: looping sound
  std::string script;  // SCRI
  bool deleted = false;
  // LHDT
  float weight = 0;
  int32_t value = 0;
  int32_t time = 0;    // duration of a carried light
  int32_t radius = 0;  // world units
  uint32_t color = 0;  // 0x00BBGGRR: bytes R, G, B, 0
  uint32_t flags = 0;  // light_flags

  std::array<uint8_t, 3> rgb() const {
    return {static_cast<uint8_t>(color), static_cast<uint8_t>(color >> 8), static_cast<uint8_t>(color >> 16)};
  }
  bool has(uint32_t flag) const { return (flags & flag) != 0; }

  static Light load(const RecordView& r);
  void save(RecordWriter& w) const;

  bool operator==(const Light&) const = default;
};

}  // namespace lx::esm
