#include "formats/image/image.h"

#include <bit>

#include <fmt/format.h>

#include "core/error.h"

namespace lx::image {

void check_dimensions(uint64_t width, uint64_t height, std::string_view what) {
  if (width == 0 || height == 0)
    throw FormatError(fmt::format("{}: {}x{} has no pixels", what, width, height));
  if (width > kMaxDimension || height > kMaxDimension)
    throw RefusedError(fmt::format("{}: {}x{} is larger than the {}x{} limit", what, width, height,
                                   kMaxDimension, kMaxDimension));
}

Image::Image(uint32_t w, uint32_t h) : width(w), height(h) {
  check_dimensions(w, h, "image");
  pixels.assign(static_cast<size_t>(w) * h * 4, 0);
}

bool Image::has_alpha() const {
  for (size_t i = 3; i < pixels.size(); i += 4)
    if (pixels[i] != 255) return true;
  return false;
}

uint32_t full_chain_length(uint32_t width, uint32_t height) {
  uint32_t m = width > height ? width : height;
  return m == 0 ? 0 : static_cast<uint32_t>(std::bit_width(m));
}

}  // namespace lx::image
