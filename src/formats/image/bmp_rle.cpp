#include "formats/image/bmp_rle.h"

#include <cstring>

#include <fmt/format.h>

#include "core/byte_writer.h"
#include "core/error.h"
#include "formats/image/image.h"

namespace lx::image {
namespace {

class RleExpander {
 public:
  RleExpander(Bytes bytes, const BmpLayout& l)
      : b_(bytes), w_(l.width), h_(l.height), rle4_(l.compression == 2), colours_(l.colours),
        idx_(static_cast<size_t>(l.width) * l.height, 0), pos_(l.data_offset) {}

  // Indices in file order: the bottom row first.
  std::vector<uint8_t> run() {
    for (;;) {
      const uint64_t at = pos_;
      need(2, "an RLE code");
      const uint32_t n = b_[pos_], v = b_[pos_ + 1];
      pos_ += 2;
      if (n > 0) {  // n texels of one byte (RLE8) or two alternating nibbles (RLE4)
        room(n, at);
        for (uint32_t k = 0; k < n; ++k) put(rle4_ ? ((k & 1) ? v & 0xF : v >> 4) : v, at);
      } else if (v == 0) {  // end of line
        x_ = 0;
        ++y_;
      } else if (v == 1) {  // end of bitmap
        return std::move(idx_);
      } else if (v == 2) {  // move right and up
        need(2, "an RLE delta");
        x_ += b_[pos_];
        y_ += b_[pos_ + 1];
        pos_ += 2;
        if (x_ > w_ || y_ > h_)
          throw FormatError(fmt::format("RLE delta moves to column {}, row {}, outside the {}x{} image", x_, y_, w_, h_),
                            at);
      } else {  // v literal texels, padded to a 16-bit boundary
        const uint32_t bytes = rle4_ ? (v + 1) / 2 : v;
        need((bytes + 1) & ~1u, "an RLE literal run");
        room(v, at);
        for (uint32_t k = 0; k < v; ++k) {
          uint32_t byte = b_[pos_ + (rle4_ ? k / 2 : k)];
          put(rle4_ ? ((k & 1) ? byte & 0xF : byte >> 4) : byte, pos_ + (rle4_ ? k / 2 : k));
        }
        pos_ += (bytes + 1) & ~1u;
      }
    }
  }

 private:
  void need(uint64_t n, const char* what) const {
    if (pos_ + n > b_.size())
      throw FormatError(fmt::format("{} needs {} bytes, {} remain (no end-of-bitmap code)", what, n,
                                    b_.size() > pos_ ? b_.size() - pos_ : 0),
                        pos_);
  }
  void room(uint32_t n, uint64_t at) const {
    if (y_ >= h_ || x_ + n > w_)
      throw FormatError(fmt::format("RLE run of {} texels at column {}, row {} runs outside the {}x{} image", n, x_,
                                    y_, w_, h_),
                        at);
  }
  void put(uint32_t v, uint64_t at) {
    if (v >= colours_)
      throw FormatError(fmt::format("RLE texel uses palette index {}, the palette has {} entries", v, colours_), at);
    idx_[static_cast<size_t>(y_) * w_ + x_++] = static_cast<uint8_t>(v);
  }

  Bytes b_;
  uint32_t w_, h_;
  bool rle4_;
  uint32_t colours_;
  std::vector<uint8_t> idx_;
  uint64_t pos_;
  uint32_t x_ = 0, y_ = 0;
};

}  // namespace

std::vector<uint8_t> expand_bmp_rle(Bytes bytes, const BmpLayout& l) {
  const uint32_t want_bpp = l.compression == 1 ? 8 : 4;
  if (l.bits_per_pixel != want_bpp)
    throw FormatError(fmt::format("RLE{} compression with {} bits per pixel", want_bpp, l.bits_per_pixel), 28);
  if (l.top_down)
    throw FormatError("RLE bitmap with a negative (top-down) height: RLE bitmaps are stored bottom-up", 22);
  check_dimensions(l.width, l.height, "BMP");
  // End-of-bitmap, end-of-line and delta codes skip texels for free, so a
  // few bytes can stand for a picture of any size: fuzzing found a 1 KB file
  // claiming 16384x16384 that took over 2 GiB (the index buffer, the 8-bit
  // copy, stb's RGBA). Above kRleFreeTexels, ask for one byte of RLE data per
  // kRleTexelsPerByte texels, before anything is allocated: a run covers at
  // most 255 texels in 2 bytes, so a picture drawn with runs always has that.
  const uint64_t area = uint64_t{l.width} * l.height;
  const uint64_t rle_bytes = bytes.size() > l.data_offset ? bytes.size() - l.data_offset : 0;
  if (area > kRleFreeTexels && area > rle_bytes * kRleTexelsPerByte)
    throw RefusedError(fmt::format("RLE bitmap of {}x{} has only {} bytes of RLE data; above {} texels at least one "
                                   "byte per {} texels is required",
                                   l.width, l.height, rle_bytes, kRleFreeTexels, kRleTexelsPerByte),
                       l.data_offset);
  std::vector<uint8_t> idx = RleExpander(bytes, l).run();

  // The same picture as an uncompressed 8-bit BMP with a 40-byte header.
  const uint32_t stride = (l.width + 3) & ~3u;
  const uint32_t data = 14 + 40 + l.colours * 4;
  std::vector<uint8_t> out;
  out.reserve(data + static_cast<size_t>(stride) * l.height);
  ByteWriter w(out);
  w.u8('B');
  w.u8('M');
  w.u32(static_cast<uint32_t>(data + static_cast<uint64_t>(stride) * l.height));
  w.u32(0);
  w.u32(data);
  w.u32(40);
  w.i32(static_cast<int32_t>(l.width));
  w.i32(static_cast<int32_t>(l.height));
  w.u16(1);
  w.u16(8);
  w.u32(0);  // BI_RGB
  w.u32(stride * l.height);
  w.u32(0);
  w.u32(0);
  w.u32(l.colours);
  w.u32(0);
  w.bytes(bytes.subspan(l.header_end, static_cast<size_t>(l.colours) * 4));  // RLE files have 4-byte entries
  for (uint32_t y = 0; y < l.height; ++y) {
    w.bytes(Bytes(idx.data() + static_cast<size_t>(y) * l.width, l.width));
    w.zeros(stride - l.width);
  }
  return out;
}

}  // namespace lx::image
