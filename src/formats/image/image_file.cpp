#include "formats/image/image_file.h"

#include <algorithm>

#include "core/error.h"
#include "core/strings.h"
#include "formats/image/dds_reader.h"
#include "formats/image/raster_reader.h"

namespace lx::image {

std::optional<ImageFileFormat> detect_image_format(Bytes b) {
  auto starts = [&](std::string_view m) {
    return b.size() >= m.size() &&
           std::equal(m.begin(), m.end(), b.begin(), [](char c, uint8_t u) { return static_cast<uint8_t>(c) == u; });
  };
  if (starts("DDS ")) return ImageFileFormat::Dds;
  if (starts("\x89PNG\r\n\x1a\n")) return ImageFileFormat::Png;
  if (starts("BM") && b.size() >= 26) return ImageFileFormat::Bmp;
  if (b.size() >= 18) {
    uint8_t cmap = b[1], type = b[2], bpp = b[16];
    bool type_ok = type == 1 || type == 2 || type == 3 || type == 9 || type == 10 || type == 11;
    bool bpp_ok = bpp == 8 || bpp == 15 || bpp == 16 || bpp == 24 || bpp == 32;
    bool size_ok = (b[12] | b[13]) != 0 && (b[14] | b[15]) != 0;
    if (cmap <= 1 && type_ok && bpp_ok && size_ok) return ImageFileFormat::Tga;
  }
  return std::nullopt;
}

std::optional<ImageFileFormat> format_from_extension(const std::filesystem::path& path) {
  std::string ext = to_lower(path.extension().string());
  if (ext == ".dds") return ImageFileFormat::Dds;
  if (ext == ".png") return ImageFileFormat::Png;
  if (ext == ".tga") return ImageFileFormat::Tga;
  if (ext == ".bmp") return ImageFileFormat::Bmp;
  return std::nullopt;
}

const char* image_format_name(ImageFileFormat f) {
  switch (f) {
    case ImageFileFormat::Dds: return "dds";
    case ImageFileFormat::Png: return "png";
    case ImageFileFormat::Tga: return "tga";
    case ImageFileFormat::Bmp: return "bmp";
  }
  return "?";
}

const char* channels_name(int channels) {
  switch (channels) {
    case 1: return "L8";
    case 2: return "LA8";
    case 3: return "RGB8";
    case 4: return "RGBA8";
  }
  return "?";
}

LoadedImage load_image(Bytes bytes, std::string_view name) {
  return with_file(name, [&] {
    std::optional<ImageFileFormat> f = detect_image_format(bytes);
    if (!f) throw FormatError("not a DDS, PNG, TGA or BMP file (no known signature or TGA header)", 0);
    LoadedImage out;
    out.format = *f;
    if (*f == ImageFileFormat::Dds) {
      DdsFile dds = parse_dds(bytes);
      if (dds.cubemap)
        throw RefusedError("cube map: a single image was asked for; cube maps are read face by face",
                           dds::kOffCaps2);
      out.pixel_format = dds.layout.name;
      out.warnings = dds.warnings;
      out.chain = decode_face(dds, 0);
      return out;
    }
    RasterFormat rf = *f == ImageFileFormat::Png ? RasterFormat::Png
                      : *f == ImageFileFormat::Tga ? RasterFormat::Tga
                                                   : RasterFormat::Bmp;
    RasterInfo info;
    out.chain.levels.push_back(decode_raster(rf, bytes, name, &info));
    out.pixel_format = channels_name(info.channels);
    return out;
  });
}

}  // namespace lx::image
