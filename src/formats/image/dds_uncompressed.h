// Decoding of the uncompressed DDS layouts to RGBA8: any mask layout, and
// 8-bit palette indices.
#pragma once

#include "core/byte_reader.h"
#include "formats/image/dds_pixel_format.h"
#include "formats/image/image.h"

namespace lx::image {

// Each channel is (pixel & mask) >> shift, scaled to 8 bits as v * 255 / max
// with truncation (what Pillow's references hold; identity for 8-bit
// channels). Throws FormatError when `data` is shorter than the level.
Image decode_masked(const DdsLayout& layout, Bytes data, uint32_t width, uint32_t height);

// `palette` is 256 RGBA entries (the D3D PALETTEENTRY order: red, green,
// blue, then the flags byte, used as alpha).
Image decode_palette8(Bytes palette, Bytes data, uint32_t width, uint32_t height);

}  // namespace lx::image
