// S3TC / DXT block decoding (FORMATS.md 4.3) to RGBA8.
//
// Interpolated colours and alphas are rounded to nearest ((2a + b + 1) / 3,
// (a + b + 1) / 2, (6a + b + 3) / 7 ...), the convention of Microsoft's
// reference and most GPU and library decoders. Decoders that truncate
// (Pillow, libsquish) differ from this by at most 1 per channel.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/byte_reader.h"
#include "formats/image/image.h"

namespace lx::image {

enum class BlockFormat : uint8_t { Dxt1, Dxt3, Dxt5 };

constexpr size_t block_bytes(BlockFormat f) { return f == BlockFormat::Dxt1 ? 8 : 16; }

// Bytes of one level: max(1, ceil(w/4)) * max(1, ceil(h/4)) blocks.
constexpr uint64_t compressed_size(BlockFormat f, uint32_t width, uint32_t height) {
  uint64_t bw = (static_cast<uint64_t>(width) + 3) / 4, bh = (static_cast<uint64_t>(height) + 3) / 4;
  return (bw ? bw : 1) * (bh ? bh : 1) * block_bytes(f);
}

// "DXT1", "DXT3", "DXT5".
const char* block_format_name(BlockFormat f);
// GL_COMPRESSED_RGBA_S3TC_DXT{1,3,5}_EXT: 0x83F1, 0x83F2, 0x83F3. DXT1 goes
// up as RGBA so that its 3-colour blocks keep their transparent texels.
uint32_t gl_compressed_format(BlockFormat f);

// One block to 16 texels, row by row (texel i = 4y + x), 64 bytes.
void decode_block(BlockFormat f, const uint8_t* block, uint8_t out[64]);

// A whole level of `width` x `height` texels into `out`, whose rows are
// `out_stride` bytes apart. Throws FormatError when `blocks` holds fewer
// than compressed_size() bytes.
void decode_blocks(BlockFormat f, Bytes blocks, uint32_t width, uint32_t height, uint8_t* out,
                   size_t out_stride);
Image decode_blocks(BlockFormat f, Bytes blocks, uint32_t width, uint32_t height);

}  // namespace lx::image
