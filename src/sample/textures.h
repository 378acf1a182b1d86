// The sample's textures, painted procedurally (noise.h) and stored as DDS
// with full mip chains: DXT1 where the texture is opaque, DXT5 where it has
// alpha (the rug's alpha-tested fringe, the banner's smooth edges).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "formats/image/image.h"

namespace lx::sample {

enum class Tex : uint8_t {
  Stone, Plaster, Wood, Metal, Floor, Marble, Flame, FlameGlow, Rug, Banner, Leaves,
  // Terrain (LTEX), in LTEX index order.
  Grass, Dirt, Rock, Sand,
  kCount
};
inline constexpr size_t kTextureCount = static_cast<size_t>(Tex::kCount);
inline constexpr std::array<Tex, 4> kTerrainTextures = {Tex::Grass, Tex::Dirt, Tex::Rock, Tex::Sand};

// "stone"
std::string_view texture_stem(Tex t);
// Where it is in the archive: "textures\lx\stone.dds".
std::string texture_archive_path(Tex t);
// How NIFs and LTEX records name it, as vanilla data does: "lx\stone.tga"
// (the game prepends textures\ and loads the .dds).
std::string texture_ref(Tex t);
// True for the DXT5 textures (those with alpha).
bool texture_has_alpha(Tex t);

// The top level, RGBA8.
image::Image paint_texture(Tex t);

struct TextureFile {
  Tex tex;
  std::string path;  // texture_archive_path
  std::vector<uint8_t> dds;
};
// Every texture, in Tex order.
std::vector<TextureFile> make_textures();

}  // namespace lx::sample
