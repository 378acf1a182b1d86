// PNG, TGA and BMP to RGBA8 through stb_image (Debian's libstb), with the
// structural checks of raster_checks.h in front so that files stb would
// read leniently are refused. RLE BMPs, which stb cannot read, are expanded
// by bmp_rle.h first. Rows come out top to bottom: stb flips bottom-origin
// TGAs and BMPs itself; the TGA right-to-left bit, which stb ignores, is
// applied here.
#pragma once

#include <string_view>

#include "core/byte_reader.h"
#include "formats/image/image.h"

namespace lx::image {

enum class RasterFormat : uint8_t { Png, Tga, Bmp };

struct RasterInfo {
  uint32_t width = 0;
  uint32_t height = 0;
  int channels = 0;  // 1 grey, 2 grey + alpha, 3 RGB, 4 RGBA, as stored
};

// Each throws FormatError attributed to `name` (stb's reason in the message
// when stb refuses), or RefusedError above kMaxDimension.
Image decode_png(Bytes bytes, std::string_view name);
Image decode_tga(Bytes bytes, std::string_view name);
Image decode_bmp(Bytes bytes, std::string_view name);
// `info`, when given, receives what the file stores (its channel count).
Image decode_raster(RasterFormat format, Bytes bytes, std::string_view name, RasterInfo* info = nullptr);

const char* raster_format_name(RasterFormat f);  // "png", "tga", "bmp"

}  // namespace lx::image
