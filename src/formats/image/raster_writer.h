// RGBA8 to PNG (libpng, lossless), TGA and BMP (stb_image_write: a
// run-length TGA with alpha, a 32-bit BITFIELDS BMP with a V4 header so that
// alpha survives).
#pragma once

#include <cstdint>
#include <vector>

#include "formats/image/image.h"
#include "formats/image/raster_reader.h"

namespace lx::image {

std::vector<uint8_t> encode_png(const Image& image);
// RGBA8 rows, top first, as a renderer reads them back (and gltf::PngEncoder's signature).
std::vector<uint8_t> encode_png(uint32_t width, uint32_t height, const std::vector<uint8_t>& rgba);
std::vector<uint8_t> encode_tga(const Image& image);
std::vector<uint8_t> encode_bmp(const Image& image);
std::vector<uint8_t> encode_raster(RasterFormat format, const Image& image);

}  // namespace lx::image
