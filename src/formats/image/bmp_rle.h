// RLE-compressed BMPs (biCompression 1 = RLE8, 2 = RLE4). stb_image has no
// RLE decoder, so the runs are expanded here into an uncompressed 8-bit BMP
// in memory, which stb then reads like any other.
#pragma once

#include <cstdint>
#include <vector>

#include "core/byte_reader.h"
#include "formats/image/raster_checks.h"

namespace lx::image {

// `layout` is check_bmp's result for `bytes`. Throws FormatError (with the
// offset of the offending code) for a top-down RLE bitmap (the format does
// not allow one), a bit count that does not match the compression, a run or
// delta that leaves the image, a palette index past the palette, or data
// that ends before the end-of-bitmap code; RefusedError above
// kMaxDimension or the expansion bound below. Texels the runs skip (delta
// and end-of-line codes) are palette index 0.
std::vector<uint8_t> expand_bmp_rle(Bytes bytes, const BmpLayout& layout);

// Expansion bounds: a bitmap of more than kRleFreeTexels texels (4096x4096)
// is refused (RefusedError) unless it has at least one byte of RLE data per
// kRleTexelsPerByte texels; runs alone give 127.5 texels per byte at most.
inline constexpr uint64_t kRleFreeTexels = uint64_t{1} << 24;
inline constexpr uint64_t kRleTexelsPerByte = 128;

}  // namespace lx::image
