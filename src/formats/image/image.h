// The CPU-side picture every texture codec produces and every writer takes:
// RGBA8, rows top to bottom (the D3D / NIF UV convention, see FORMATS.md 4.2),
// and a mip chain of such levels, largest first.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

namespace lx::image {

// The largest width or height lxengine decodes. A header claiming more is
// refused before anything is allocated: 16384x16384 RGBA8 is already 1 GiB.
inline constexpr uint32_t kMaxDimension = 16384;

// Throws RefusedError naming `what` when width or height is 0 or above
// kMaxDimension.
void check_dimensions(uint64_t width, uint64_t height, std::string_view what);

struct Image {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<uint8_t> pixels;  // width * height * 4 bytes: R, G, B, A

  Image() = default;
  // A transparent black image; checks the dimensions first.
  Image(uint32_t w, uint32_t h);

  size_t row_bytes() const { return static_cast<size_t>(width) * 4; }
  uint8_t* row(uint32_t y) { return pixels.data() + y * row_bytes(); }
  const uint8_t* row(uint32_t y) const { return pixels.data() + y * row_bytes(); }
  uint8_t* at(uint32_t x, uint32_t y) { return row(y) + static_cast<size_t>(x) * 4; }
  const uint8_t* at(uint32_t x, uint32_t y) const { return row(y) + static_cast<size_t>(x) * 4; }

  // True when some texel has alpha below 255.
  bool has_alpha() const;
  bool operator==(const Image& o) const = default;
};

struct MipChain {
  std::vector<Image> levels;  // level 0 is the full-size image

  bool empty() const { return levels.empty(); }
  size_t size() const { return levels.size(); }
  const Image& top() const { return levels.front(); }
};

// Size of level `level` of a chain whose top is `size`: max(1, size >> level).
constexpr uint32_t mip_size(uint32_t size, uint32_t level) {
  uint32_t s = level >= 32 ? 0 : size >> level;
  return s ? s : 1;
}

// Levels in a full chain down to 1x1: floor(log2(max(w, h))) + 1.
uint32_t full_chain_length(uint32_t width, uint32_t height);

}  // namespace lx::image
