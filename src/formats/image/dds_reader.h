// DDS reading in two steps. parse_dds() checks the header and lays out every
// level as a span into the file's bytes, decoding nothing: that is what a GPU
// upload of the compressed blocks needs (glCompressedTexImage2D per level
// with gl_format()). decode_level() / read_dds() turn levels into RGBA8 for
// the CPU.
//
// Levels are located from the header's dimensions and the mip count field
// alone (dwFlags' CAPS / PIXELFORMAT / MIPMAPCOUNT bits are often wrong).
// A file that ends before its declared last level keeps the levels that are
// complete and says so in `warnings`; one without even the first level is
// an error.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/byte_reader.h"
#include "formats/image/dds_header.h"
#include "formats/image/dds_pixel_format.h"
#include "formats/image/image.h"

namespace lx::image {

struct DdsLevel {
  uint32_t width = 0;
  uint32_t height = 0;
  uint64_t offset = 0;  // in the file
  Bytes data;           // exactly the level's bytes
};

struct DdsFace {
  uint32_t face = 0;  // cube face 0..5 = +X -X +Y -Y +Z -Z; 0 for a 2D texture
  std::vector<DdsLevel> levels;
};

struct DdsFile {
  DdsHeader header;
  DdsLayout layout;
  bool cubemap = false;
  uint32_t declared_levels = 1;  // max(1, dwMipMapCount)
  std::vector<DdsFace> faces;    // one for a 2D texture; the faces present for a cube map
  Bytes palette;                 // 1024 bytes for P8, else empty
  std::vector<std::string> warnings;

  uint32_t width() const { return header.width; }
  uint32_t height() const { return header.height; }
  size_t level_count() const { return faces.front().levels.size(); }
  // GL_COMPRESSED_RGBA_S3TC_DXTn_EXT, or 0 when the data is uncompressed.
  uint32_t gl_format() const;
  // 8 (DXT1) or 16 (DXT3, DXT5); 0 when uncompressed.
  size_t block_size() const;
};

// The bytes must outlive the result (levels point into them). Throws
// FormatError (bad header or layout, no complete first level) or
// RefusedError (dimensions above kMaxDimension).
DdsFile parse_dds(Bytes bytes);

Image decode_level(const DdsFile& file, const DdsLevel& level);
MipChain decode_face(const DdsFile& file, size_t face_index);

// The single-image API: a 2D texture's whole chain. Refuses a cube map with
// a RefusedError that says so. Warnings are appended when asked for.
MipChain read_dds(Bytes bytes, std::vector<std::string>* warnings = nullptr);
// Every face's chain (one entry for a 2D texture).
std::vector<MipChain> read_dds_faces(Bytes bytes, std::vector<std::string>* warnings = nullptr);

// "+X", "-X", ... "-Z".
const char* cube_face_name(uint32_t face);

}  // namespace lx::image
