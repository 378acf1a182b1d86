#include "formats/image/raster_checks.h"

#include <algorithm>
#include <climits>
#include <cstdlib>

#include <fmt/format.h>

#include "core/error.h"

namespace lx::image {
namespace {

constexpr uint32_t kBiRgb = 0, kBiRle8 = 1, kBiRle4 = 2, kBiBitfields = 3, kBiAlphaBitfields = 6;

void check_palette_indices(Bytes bytes, uint64_t data, uint64_t stride, uint32_t width, uint32_t rows, uint32_t bpp,
                           uint32_t colours) {
  if (colours >= (1u << bpp)) return;  // every index value has an entry
  for (uint32_t y = 0; y < rows; ++y) {
    const uint8_t* row = bytes.data() + data + y * stride;
    for (uint32_t x = 0; x < width; ++x) {
      uint32_t idx = bpp == 8 ? row[x] : bpp == 4 ? (row[x / 2] >> ((x & 1) ? 0 : 4)) & 0xF : (row[x / 8] >> (7 - x % 8)) & 1;
      if (idx >= colours)
        throw FormatError(fmt::format("pixel {} of stored row {} uses palette index {}, the palette has {} entries",
                                      x, y, idx, colours),
                          data + y * stride + x * bpp / 8);
    }
  }
}

}  // namespace

BmpLayout check_bmp(Bytes bytes) {
  ByteReader r(bytes);
  r.require(18, "BMP header");
  if (bytes[0] != 'B' || bytes[1] != 'M') throw FormatError("BMP magic: expected \"BM\"", 0);
  r.seek(2);
  uint32_t file_size = r.u32();
  r.skip(4);
  uint32_t data = r.u32();
  uint32_t hs = r.u32();
  if (hs != 12 && hs != 40 && hs != 52 && hs != 56 && hs != 64 && hs != 108 && hs != 124)
    throw FormatError(fmt::format("info header size {}: expected 12, 40, 52, 56, 64, 108 or 124", hs), 14);
  r.require(hs - 4, "BMP info header");
  int64_t width, height;
  uint32_t planes, bpp, compression = kBiRgb, size_image = 0, clr_used = 0;
  if (hs == 12) {  // OS/2 1.x: 16-bit sizes, 3-byte palette entries
    width = r.u16();
    height = r.u16();  // unsigned here: OS/2 1.x has no top-down form
    planes = r.u16();
    bpp = r.u16();
  } else {
    width = r.i32();
    height = r.i32();
    planes = r.u16();
    bpp = r.u16();
    compression = r.u32();
    size_image = r.u32();
    r.skip(8);  // density: no decoder uses it
    clr_used = r.u32();
  }
  if (width <= 0) throw FormatError(fmt::format("width {}: expected at least 1", width), 18);
  if (height == 0) throw FormatError("height 0: expected a non-zero height", hs == 12 ? 20 : 22);
  if (planes != 1) throw FormatError(fmt::format("planes {}: expected 1", planes), hs == 12 ? 22 : 26);
  if (bpp != 1 && bpp != 4 && bpp != 8 && bpp != 16 && bpp != 24 && bpp != 32)
    throw FormatError(fmt::format("bit count {}: expected 1, 4, 8, 16, 24 or 32", bpp), hs == 12 ? 24 : 28);
  if (data > bytes.size())
    throw FormatError(fmt::format("bfOffBits {} points past the end of the {}-byte file", data, bytes.size()), 10);

  const uint64_t rows = static_cast<uint64_t>(std::llabs(height));
  const bool uncompressed = compression == kBiRgb || compression == kBiBitfields || compression == kBiAlphaBitfields;
  uint64_t palette_at = 14 + hs;
  if (hs == 40 && compression == kBiBitfields) palette_at += 12;
  if (hs == 40 && compression == kBiAlphaBitfields) palette_at += 16;
  uint32_t colours = 0;
  if (bpp <= 8) {
    if (clr_used > (1u << bpp))
      throw FormatError(fmt::format("biClrUsed {}: {} bits per pixel allow at most {} palette entries", clr_used, bpp,
                                    1u << bpp),
                        46);
    colours = clr_used ? clr_used : 1u << bpp;
    uint64_t palette_bytes = uint64_t{colours} * (hs == 12 ? 3 : 4);
    if (palette_at + palette_bytes > bytes.size())
      throw FormatError(fmt::format("palette of {} entries needs {} bytes, {} remain", colours, palette_bytes,
                                    bytes.size() > palette_at ? bytes.size() - palette_at : 0),
                        palette_at);
  }
  BmpLayout layout;
  layout.width = static_cast<uint32_t>(width);
  layout.height = static_cast<uint32_t>(std::min<uint64_t>(rows, UINT32_MAX));
  layout.top_down = height < 0;
  layout.bits_per_pixel = bpp;
  layout.compression = compression;
  layout.header_end = palette_at;
  layout.data_offset = data;
  layout.colours = colours;
  layout.palette_entry = hs == 12 ? 3 : 4;
  if (!uncompressed) return layout;  // RLE: checked as bmp_rle expands it

  const uint64_t stride = (static_cast<uint64_t>(width) * bpp + 31) / 32 * 4;
  const uint64_t remain = bytes.size() - data;
  if (stride * rows > remain)  // both below 2^32 * 2^31: no overflow
    throw FormatError(fmt::format("pixel data of {}x{} at {} bits needs {} bytes, {} remain", width, rows, bpp,
                                  stride * rows, remain),
                      data);
  // The size fields come after the pixel check, so that a file cut short
  // is reported as such rather than as a wrong total size.
  if (file_size > bytes.size())
    throw FormatError(fmt::format("bfSize says the file is {} bytes, it has {}", file_size, bytes.size()), 2);
  if (size_image != 0 && size_image > remain)
    throw FormatError(fmt::format("biSizeImage says {} bytes of pixels, the file holds {} after bfOffBits", size_image,
                                  remain),
                      34);
  if (bpp <= 8)
    check_palette_indices(bytes, data, stride, static_cast<uint32_t>(width), static_cast<uint32_t>(rows), bpp, colours);
  return layout;
}

TgaLayout check_tga(Bytes bytes) {
  ByteReader r(bytes);
  r.require(18, "TGA header");
  uint32_t id_len = r.u8(), cmap_type = r.u8(), type = r.u8();
  r.skip(2);  // first colour map entry
  uint32_t cmap_len = r.u16(), cmap_bits = r.u8();
  r.skip(4);  // origin
  TgaLayout t;
  t.width = r.u16();
  t.height = r.u16();
  uint32_t bpp = r.u8(), desc = r.u8();
  t.right_to_left = desc & 0x10;
  t.top_to_bottom = desc & 0x20;
  if (cmap_type > 1) throw FormatError(fmt::format("colour map type {}: expected 0 or 1", cmap_type), 1);
  bool rle = type >= 9;
  uint32_t base = rle ? type - 8 : type;
  if (base < 1 || base > 3) throw FormatError(fmt::format("image type {}: expected 1, 2, 3, 9, 10 or 11", type), 2);
  if ((base == 1) != (cmap_type == 1))
    throw FormatError(fmt::format("image type {} with colour map type {}", type, cmap_type), 1);
  if (t.width == 0 || t.height == 0) throw FormatError(fmt::format("size {}x{} has no pixels", t.width, t.height), 12);
  if (bpp != 8 && bpp != 15 && bpp != 16 && bpp != 24 && bpp != 32)
    throw FormatError(fmt::format("pixel depth {}: expected 8, 15, 16, 24 or 32", bpp), 16);
  r.skip(id_len);
  if (cmap_type == 1) r.skip(r.require_count(cmap_len, (cmap_bits + 7) / 8, "TGA colour map") * ((cmap_bits + 7) / 8));
  const uint32_t px = (bpp + 7) / 8;
  const uint64_t pixels = uint64_t{t.width} * t.height;
  if (!rle) {
    r.require_count(pixels, px, "TGA pixel data");
    return t;
  }
  for (uint64_t done = 0; done < pixels;) {
    uint64_t at = r.file_offset();
    if (r.at_end())
      throw FormatError(fmt::format("RLE data ends after {} of {} pixels", done, pixels), at);
    uint32_t hdr = r.u8(), n = (hdr & 0x7F) + 1;
    size_t need = (hdr & 0x80) ? px : size_t{n} * px;
    if (need > r.remaining())
      throw FormatError(fmt::format("RLE packet of {} pixels needs {} bytes, {} remain", n, need, r.remaining()), at);
    r.skip(need);
    done += n;
  }
  return t;
}

}  // namespace lx::image
