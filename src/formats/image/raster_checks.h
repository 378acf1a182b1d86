// Structural checks stb_image does not make. stb is lenient on purpose: it
// reads a truncated BMP or TGA as if the missing bytes were zeros, takes an
// 8-bit BMP's out-of-palette indices from an uninitialised table, and
// ignores size fields that contradict the file. lxengine refuses those files
// instead, with the offset of the field that is wrong.
#pragma once

#include <cstdint>

#include "core/byte_reader.h"

namespace lx::image {

struct TgaLayout {
  uint32_t width = 0, height = 0;
  bool right_to_left = false;  // descriptor bit 4, which stb_image ignores
  bool top_to_bottom = false;  // descriptor bit 5, which stb_image honours
};

struct BmpLayout {
  uint32_t width = 0, height = 0;  // height without its sign
  bool top_down = false;           // a negative height
  uint32_t bits_per_pixel = 0;
  uint32_t compression = 0;   // 0 RGB, 1 RLE8, 2 RLE4, 3 BITFIELDS
  uint64_t header_end = 0;    // after the info header and any BITFIELDS masks: the palette
  uint64_t data_offset = 0;   // bfOffBits
  uint32_t colours = 0;       // palette entries (bit counts up to 8)
  uint32_t palette_entry = 4; // bytes per entry: 3 in OS/2 1.x files
};

// Throws FormatError for: no "BM", bfSize or bfOffBits beyond the file, a
// header size no BMP version has, width <= 0, height 0, planes != 1, an
// unknown bit count, biClrUsed above 2^bits, a palette, pixel rows or
// biSizeImage beyond the file, or a palette index past the palette's end.
BmpLayout check_bmp(Bytes bytes);

// Throws FormatError for: an unknown image type or bit depth, a colour map
// or pixel data (raw, or RLE packets followed to the last pixel) beyond the
// file.
TgaLayout check_tga(Bytes bytes);

}  // namespace lx::image
