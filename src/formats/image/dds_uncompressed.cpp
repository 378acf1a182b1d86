#include "formats/image/dds_uncompressed.h"

#include <array>
#include <cstring>

#include <fmt/format.h>

#include "core/error.h"

namespace lx::image {
namespace {

// A channel's value -> 8-bit table. Masks up to 12 bits wide (every format
// Morrowind-era tools write) get a table; wider ones are scaled directly.
struct Scaler {
  MaskChannel ch;
  uint8_t fill;  // the value of an absent channel
  std::vector<uint8_t> table;

  Scaler(const MaskChannel& c, uint8_t absent) : ch(c), fill(absent) {
    if (ch.present() && ch.max <= 4095) {
      table.resize(ch.max + 1);
      for (uint32_t v = 0; v <= ch.max; ++v) table[v] = static_cast<uint8_t>(uint64_t{v} * 255 / ch.max);
    }
  }
  uint8_t operator()(uint32_t px) const {
    if (!ch.present()) return fill;
    uint32_t v = (px & ch.mask) >> ch.shift;
    return table.empty() ? static_cast<uint8_t>(uint64_t{v} * 255 / ch.max) : table[v];
  }
};

void require_level(Bytes data, uint64_t need, uint32_t width, uint32_t height, std::string_view what) {
  if (data.size() < need)
    throw FormatError(fmt::format("{} level {}x{} needs {} bytes, {} remain", what, width, height, need, data.size()));
}

}  // namespace

Image decode_masked(const DdsLayout& layout, Bytes data, uint32_t width, uint32_t height) {
  require_level(data, layout.level_size(width, height), width, height, layout.name);
  Image img(width, height);
  const uint32_t bpp = layout.bits_per_pixel / 8;
  Scaler r(layout.r, 0), g(layout.g, 0), b(layout.b, 0), a(layout.a, 255);
  const uint8_t* src = data.data();
  uint8_t* dst = img.pixels.data();
  const size_t count = static_cast<size_t>(width) * height;
  for (size_t i = 0; i < count; ++i, src += bpp, dst += 4) {
    uint32_t px = 0;
    std::memcpy(&px, src, bpp);  // little-endian host: the low bytes
    uint8_t rv = r(px);
    dst[0] = rv;
    dst[1] = layout.luminance ? rv : g(px);
    dst[2] = layout.luminance ? rv : b(px);
    dst[3] = a(px);
  }
  return img;
}

Image decode_palette8(Bytes palette, Bytes data, uint32_t width, uint32_t height) {
  if (palette.size() < 1024)
    throw FormatError(fmt::format("palette needs 1024 bytes, {} remain", palette.size()));
  require_level(data, static_cast<uint64_t>(width) * height, width, height, "P8");
  Image img(width, height);
  const size_t count = static_cast<size_t>(width) * height;
  for (size_t i = 0; i < count; ++i) std::memcpy(&img.pixels[i * 4], palette.data() + data[i] * 4, 4);
  return img;
}

}  // namespace lx::image
