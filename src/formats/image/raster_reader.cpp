#include "formats/image/raster_reader.h"

#include <stb/stb_image.h>

#include <algorithm>
#include <climits>
#include <cstring>
#include <memory>

#include <fmt/format.h>

#include "core/error.h"
#include "formats/image/bmp_rle.h"
#include "formats/image/raster_checks.h"

namespace lx::image {
namespace {

constexpr uint8_t kPngMagic[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};

struct StbFree {
  void operator()(unsigned char* p) const { stbi_image_free(p); }
};

std::string stb_reason() {
  const char* r = stbi_failure_reason();
  return r ? r : "unknown reason";
}

// stb_image is called only once the format's own checks have passed and the
// dimensions, read from the header here, are within kMaxDimension: stb
// would otherwise allocate whatever a header claims. stbi_load (unlike
// stbi_info, which tries every format and ends with "unknown image type")
// goes straight to the loader the signature names, so its failure reason is
// the specific one.
Image stb_decode(Bytes bytes, const char* kind, uint32_t width, uint32_t height, RasterInfo* info) {
  if (bytes.size() > static_cast<size_t>(INT_MAX))
    throw RefusedError(fmt::format("{} of {} bytes: stb_image reads at most 2 GiB", kind, bytes.size()));
  check_dimensions(width, height, kind);
  const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
  const int len = static_cast<int>(bytes.size());
  // stb's vertical flip switch is process-wide; make sure it is off for
  // this thread whatever anyone else set.
  stbi_set_flip_vertically_on_load_thread(0);
  int w = 0, h = 0, c = 0;
  std::unique_ptr<unsigned char, StbFree> px(stbi_load_from_memory(data, len, &w, &h, &c, 4));
  if (!px) throw FormatError(fmt::format("{}: stb_image cannot decode it: {}", kind, stb_reason()));
  if (static_cast<uint32_t>(w) != width || static_cast<uint32_t>(h) != height)
    throw FormatError(fmt::format("{}: stb_image decoded {}x{}, the header says {}x{}", kind, w, h, width, height));
  Image img(width, height);
  std::memcpy(img.pixels.data(), px.get(), img.pixels.size());
  if (info) *info = {width, height, c};
  return img;
}

uint32_t be32(Bytes b, size_t at) {
  return static_cast<uint32_t>(b[at]) << 24 | static_cast<uint32_t>(b[at + 1]) << 16 |
         static_cast<uint32_t>(b[at + 2]) << 8 | b[at + 3];
}

Image png(Bytes bytes, RasterInfo* info) {
  if (bytes.size() < 8 || !std::equal(kPngMagic, kPngMagic + 8, bytes.begin()))
    throw FormatError("PNG signature: expected 89 50 4E 47 0D 0A 1A 0A", 0);
  ByteReader(bytes).require(24, "PNG signature and IHDR");
  if (std::memcmp(bytes.data() + 12, "IHDR", 4) != 0) throw FormatError("first PNG chunk: expected IHDR", 12);
  return stb_decode(bytes, "PNG", be32(bytes, 16), be32(bytes, 20), info);
}

Image tga(Bytes bytes, RasterInfo* info) {
  TgaLayout t = check_tga(bytes);
  Image img = stb_decode(bytes, "TGA", t.width, t.height, info);
  if (t.right_to_left)
    for (uint32_t y = 0; y < img.height; ++y) {
      auto* row = reinterpret_cast<uint32_t*>(img.row(y));  // vector storage is suitably aligned
      std::reverse(row, row + img.width);
    }
  return img;
}

Image bmp(Bytes bytes, RasterInfo* info) {
  BmpLayout l = check_bmp(bytes);
  if (l.compression == 1 || l.compression == 2) return stb_decode(expand_bmp_rle(bytes, l), "BMP", l.width, l.height, info);
  if (l.bits_per_pixel < 16 || l.data_offset <= l.header_end) return stb_decode(bytes, "BMP", l.width, l.height, info);
  // stb_image 2.27 wants a truecolour BMP's pixels right after the header,
  // but bfOffBits may leave a gap (bmpsuite's rgb24pal keeps an unused
  // palette there): hand stb a copy without the gap.
  std::vector<uint8_t> compact(bytes.begin(), bytes.begin() + static_cast<ptrdiff_t>(l.header_end));
  compact.insert(compact.end(), bytes.begin() + static_cast<ptrdiff_t>(l.data_offset), bytes.end());
  uint32_t off = static_cast<uint32_t>(l.header_end), size = static_cast<uint32_t>(compact.size());
  std::memcpy(&compact[2], &size, 4);
  std::memcpy(&compact[10], &off, 4);
  return stb_decode(compact, "BMP", l.width, l.height, info);
}

Image dispatch(RasterFormat f, Bytes bytes, std::string_view name, RasterInfo* info) {
  return with_file(name, [&] {
    switch (f) {
      case RasterFormat::Png: return png(bytes, info);
      case RasterFormat::Tga: return tga(bytes, info);
      case RasterFormat::Bmp: return bmp(bytes, info);
    }
    throw FormatError("unknown raster format");
  });
}

}  // namespace

Image decode_png(Bytes bytes, std::string_view name) { return dispatch(RasterFormat::Png, bytes, name, nullptr); }
Image decode_tga(Bytes bytes, std::string_view name) { return dispatch(RasterFormat::Tga, bytes, name, nullptr); }
Image decode_bmp(Bytes bytes, std::string_view name) { return dispatch(RasterFormat::Bmp, bytes, name, nullptr); }
Image decode_raster(RasterFormat f, Bytes bytes, std::string_view name, RasterInfo* info) {
  return dispatch(f, bytes, name, info);
}

const char* raster_format_name(RasterFormat f) {
  switch (f) {
    case RasterFormat::Png: return "png";
    case RasterFormat::Tga: return "tga";
    case RasterFormat::Bmp: return "bmp";
  }
  return "?";
}

}  // namespace lx::image
