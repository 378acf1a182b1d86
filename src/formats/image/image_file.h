// Any texture file lxengine reads (DDS, PNG, TGA, BMP), told from its bytes,
// and the writer that an output file's extension asks for.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/byte_reader.h"
#include "formats/image/image.h"

namespace lx::image {

enum class ImageFileFormat : uint8_t { Dds, Png, Tga, Bmp };

// From the first bytes: "DDS ", the PNG signature, "BM", or a TGA header
// whose fields are sane (TGA has no magic).
std::optional<ImageFileFormat> detect_image_format(Bytes head);
// From ".dds", ".png", ".tga", ".bmp" (any case).
std::optional<ImageFileFormat> format_from_extension(const std::filesystem::path& path);
const char* image_format_name(ImageFileFormat f);  // "dds", "png", "tga", "bmp"

struct LoadedImage {
  ImageFileFormat format = ImageFileFormat::Dds;
  MipChain chain;            // a DDS's complete levels; one level otherwise
  std::string pixel_format;  // as stored: "DXT1", "BGRA8", ... for DDS; "RGB8", "RGBA8", "L8", "LA8" otherwise
  std::vector<std::string> warnings;
};

// Throws FormatError attributed to `name` for unknown or bad bytes, and
// RefusedError for a cube map (a single image is wanted) or a size above
// kMaxDimension.
LoadedImage load_image(Bytes bytes, std::string_view name);

// "L8", "LA8", "RGB8", "RGBA8" for a stb channel count.
const char* channels_name(int channels);

}  // namespace lx::image
