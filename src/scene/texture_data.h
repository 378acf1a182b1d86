// Texture bytes as a renderer receives them, and the function that turns a
// TextureHandle into them. The scene layer does not decode anything: the
// application passes a decoder in (tes3/ has one built on formats/image),
// so a renderer never includes a format codec and a codec never includes a
// renderer.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "scene/scene.h"

namespace lx::scene {

enum class PixelFormat {
  RGBA8,  // 4 bytes a texel, rows top to bottom
  BC1,    // DXT1 blocks (with 1-bit alpha), 8 bytes per 4x4
  BC2,    // DXT3, 16 bytes per 4x4
  BC3,    // DXT5, 16 bytes per 4x4
};

struct TextureLevel {
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> bytes;
};

struct TextureData {
  PixelFormat format = PixelFormat::RGBA8;
  std::vector<TextureLevel> levels;  // largest first; at least one
};

// Opens the handle and decodes it. With keep_compressed, DXT data comes back
// as its blocks (for glCompressedTexImage2D); otherwise, or for formats that
// are not block-compressed, as RGBA8 per level. Throws lx::Error (naming the
// texture) when the bytes are missing or bad; the renderer then reports it
// once and draws its placeholder.
using TextureDecoder = std::function<TextureData(const TextureHandle&, bool keep_compressed)>;

}  // namespace lx::scene
