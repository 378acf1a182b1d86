// What a DDS pixel format means: a DXT block format, a mask-described
// uncompressed layout (RGB, RGBA, BGR, BGRA, BGRX, L, LA, A, 565, 1555,
// 4444, ...), or 8-bit palette indices. Uncompressed layouts are decoded from
// their masks alone (FORMATS.md 4.2), so no table of known formats is needed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "formats/image/dds_header.h"
#include "formats/image/dxt.h"

namespace lx::image {

enum class DdsEncoding : uint8_t { Block, Masked, Palette8 };

// One channel of a mask layout: value = (pixel & mask) >> shift, in 0..max.
struct MaskChannel {
  uint32_t mask = 0;
  uint32_t shift = 0;
  uint32_t max = 0;
  bool present() const { return mask != 0; }
};

struct DdsLayout {
  DdsEncoding encoding = DdsEncoding::Block;
  BlockFormat block = BlockFormat::Dxt1;  // Block only
  uint32_t bits_per_pixel = 0;            // 4 or 8 for blocks; 8, 16, 24 or 32 otherwise
  MaskChannel r, g, b, a;                 // Masked only; an absent colour reads 0, absent alpha 255
  bool luminance = false;                 // r is the grey level written to R, G and B
  bool premultiplied = false;             // DXT2 / DXT4: colours stored times alpha
  std::string name;                       // "DXT1", "BGRA8", "RGB565", "L8", "P8", ...

  bool compressed() const { return encoding == DdsEncoding::Block; }
  // Bytes of one level (FORMATS.md 4.2).
  uint64_t level_size(uint32_t width, uint32_t height) const;
};

// Throws FormatError naming the ddspf field's offset for a DX10 header, an
// unknown FourCC, an impossible bit count or a mask that is not one run of
// bits inside the pixel. Oddities it can read past go to `warnings`.
DdsLayout classify_pixel_format(const DdsHeader& h, std::vector<std::string>& warnings);

}  // namespace lx::image
