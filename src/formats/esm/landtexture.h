// LTEX (FORMATS.md 1.7): a terrain texture, numbered for the VTEX grids of
// the plugin that defines it.
#pragma once

#include <cstdint>
#include <string>

#include "formats/esm/record.h"
#include "formats/esm/record_writer.h"

namespace lx::esm {

struct LandTexture {
  static constexpr FourCC kType = "LTEX";

  uint32_t record_flags = 0;
  std::string id;       // NAME
  uint32_t index = 0;   // INTV: VTEX value index + 1 means this texture, in the same plugin
  std::string texture;  // DATA: file name relative to textures\ (usually .tga: load the .dds)
  bool deleted = false;

  static LandTexture load(const RecordView& r);
  void save(RecordWriter& w) const;

  bool operator==(const LandTexture&) const = default;
};

}  // namespace lx::esm
