#include "formats/image/raster_writer.h"

#include <png.h>
#include <stb/stb_image_write.h>

#include <fmt/format.h>

#include "core/error.h"

namespace lx::image {
namespace {

void check_image(const Image& img, const char* kind) {
  check_dimensions(img.width, img.height, kind);
  if (img.pixels.size() != static_cast<size_t>(img.width) * img.height * 4)
    throw Error(fmt::format("{} writer: {}x{} image holds {} bytes, expected {}", kind, img.width, img.height,
                            img.pixels.size(), static_cast<size_t>(img.width) * img.height * 4));
}

void append(void* ctx, void* data, int size) {
  auto* out = static_cast<std::vector<uint8_t>*>(ctx);
  const auto* p = static_cast<const uint8_t*>(data);
  out->insert(out->end(), p, p + size);
}

}  // namespace

std::vector<uint8_t> encode_png(uint32_t width, uint32_t height, const std::vector<uint8_t>& rgba) {
  Image img(width, height);
  img.pixels = rgba;
  return encode_png(img);
}

std::vector<uint8_t> encode_png(const Image& img) {
  check_image(img, "PNG");
  png_image pi{};
  pi.version = PNG_IMAGE_VERSION;
  pi.width = img.width;
  pi.height = img.height;
  pi.format = PNG_FORMAT_RGBA;
  // First call measures, second writes.
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&pi, nullptr, &size, 0, img.pixels.data(), 0, nullptr))
    throw Error(fmt::format("PNG writer (libpng): {}", pi.message));
  std::vector<uint8_t> out(size);
  if (!png_image_write_to_memory(&pi, out.data(), &size, 0, img.pixels.data(), 0, nullptr))
    throw Error(fmt::format("PNG writer (libpng): {}", pi.message));
  out.resize(size);
  png_image_free(&pi);
  return out;
}

std::vector<uint8_t> encode_tga(const Image& img) {
  check_image(img, "TGA");
  std::vector<uint8_t> out;
  if (!stbi_write_tga_to_func(append, &out, static_cast<int>(img.width), static_cast<int>(img.height), 4,
                              img.pixels.data()))
    throw Error("TGA writer (stb_image_write) failed");
  return out;
}

std::vector<uint8_t> encode_bmp(const Image& img) {
  check_image(img, "BMP");
  std::vector<uint8_t> out;
  if (!stbi_write_bmp_to_func(append, &out, static_cast<int>(img.width), static_cast<int>(img.height), 4,
                              img.pixels.data()))
    throw Error("BMP writer (stb_image_write) failed");
  return out;
}

std::vector<uint8_t> encode_raster(RasterFormat f, const Image& img) {
  switch (f) {
    case RasterFormat::Png: return encode_png(img);
    case RasterFormat::Tga: return encode_tga(img);
    case RasterFormat::Bmp: return encode_bmp(img);
  }
  throw Error("unknown raster format");
}

}  // namespace lx::image
