// What a frame comes back as: RGBA8, rows top to bottom (the same layout as
// lx::image::Image, so an application can hand the bytes to any writer; the
// rasterizer itself knows no file format).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace lx::raster {

struct Image {
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> pixels;  // width * height * 4: R, G, B, A

  Image() = default;
  Image(uint32_t w, uint32_t h) : width(w), height(h), pixels(static_cast<size_t>(w) * h * 4, 0) {}

  size_t row_bytes() const { return static_cast<size_t>(width) * 4; }
  uint8_t* at(uint32_t x, uint32_t y) { return pixels.data() + y * row_bytes() + static_cast<size_t>(x) * 4; }
  const uint8_t* at(uint32_t x, uint32_t y) const {
    return pixels.data() + y * row_bytes() + static_cast<size_t>(x) * 4;
  }
  bool operator==(const Image&) const = default;
};

}  // namespace lx::raster
