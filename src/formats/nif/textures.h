// Texturing: NiTexturingProperty (the texture slots of a shape), the
// texture sources (a file name or embedded NiPixelData with its palette),
// and the two renderer-side objects old exporters left behind.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "formats/nif/properties.h"

namespace lx::nif {

class NiSourceTexture;
class NiPixelData;
class NiPalette;

// One texture map of a NiTexturingProperty.
struct TexDesc {
  enum : uint32_t { kClampClamp = 0, kClampWrap = 1, kWrapClamp = 2, kWrapWrap = 3 };  // S then T
  enum : uint32_t { kNearest = 0, kBilinear = 1, kTrilinear = 2, kNearestMipNearest = 3, kNearestMipLinear = 4, kBilinearMipNearest = 5 };
  Ref<NiSourceTexture> source;
  uint32_t clamp_mode = kWrapWrap;
  uint32_t filter_mode = kTrilinear;
  uint32_t uv_set = 0;
  int16_t ps2_l = 0, ps2_k = -75;
  uint16_t unknown = 0;
};

class NiTexturingProperty : public NiProperty {
 public:
  enum Slot : size_t { kBase = 0, kDark = 1, kDetail = 2, kGloss = 3, kGlow = 4, kBump = 5, kDecal0 = 6, kDecal1 = 7, kDecal2 = 8, kDecal3 = 9 };
  enum : uint32_t { kReplace = 0, kDecal = 1, kModulate = 2, kHilight = 3, kHilight2 = 4 };
  struct Map {
    uint32_t has = 0;  // a 32-bit bool; kept as stored
    TexDesc desc;
    // The bump slot only, when present:
    float luma_scale = 1, luma_offset = 0;
    Mat22 bump_matrix;
  };
  uint32_t apply_mode = kModulate;
  // As many as the file's texture count (7 in Morrowind files: base to
  // decal 0). Slot i's meaning is Slot(i).
  std::vector<Map> maps;

  const Map* map(size_t slot) const { return slot < maps.size() && maps[slot].has ? &maps[slot] : nullptr; }
  LX_NIF_BLOCK(NiTexturingProperty);
};

class NiTexture : public NiObjectNET {
 public:
  LX_NIF_ABSTRACT(NiTexture);
};

class NiSourceTexture : public NiTexture {
 public:
  enum : uint32_t { kPalettized8 = 0, kHighColor16 = 1, kTrueColor32 = 2, kCompressed = 3, kBumpmap = 4, kPalettized4 = 5, kLayoutDefault = 6 };
  uint8_t use_external = 1;
  std::string file_name;        // use_external
  uint8_t use_internal = 0;     // !use_external
  Ref<NiPixelData> pixel_data;  // !use_external && use_internal
  uint32_t pixel_layout = kLayoutDefault;
  uint32_t use_mipmaps = 2;   // 0 no, 1 yes, 2 default
  uint32_t alpha_format = 3;  // 0 none, 1 binary, 2 smooth, 3 default
  uint8_t is_static = 1;
  LX_NIF_BLOCK(NiSourceTexture);
};

// An image stored in the NIF itself.
class NiPixelData : public Block {
 public:
  enum : uint32_t { kRGB = 0, kRGBA = 1, kPal = 2, kPalA = 3, kDXT1 = 4, kDXT3 = 5, kDXT5 = 6 };
  struct Mipmap {
    uint32_t width = 0, height = 0, offset = 0;
  };
  uint32_t pixel_format = kRGB;
  uint32_t masks[4] = {};  // red, green, blue, alpha
  uint32_t bits_per_pixel = 0;
  uint8_t fast_compare[8] = {};
  Ref<NiPalette> palette;
  uint32_t bytes_per_pixel = 0;
  std::vector<Mipmap> mipmaps;
  std::vector<uint8_t> pixels;  // every level, at Mipmap::offset
  LX_NIF_BLOCK(NiPixelData);
};

class NiPalette : public Block {
 public:
  uint8_t has_alpha = 0;
  std::vector<ByteColor4> entries;
  LX_NIF_BLOCK(NiPalette);
};

// A renderer-side texture source; the same source fields as NiSourceTexture.
class NiBltSource : public Block {
 public:
  uint8_t use_external = 1;
  std::string file_name;
  uint8_t use_internal = 0;
  Ref<NiPixelData> pixel_data;
  LX_NIF_BLOCK(NiBltSource);
};

// A renderer object with no fields, saved by some old exporters.
class NiDX8Renderer : public Block {
 public:
  std::string_view type() const override { return kTypeName; }
  static constexpr std::string_view kTypeName = "NiDX8Renderer";
  void read(NifIn&) override {}
  void write(NifOut&) const override {}
  void check_links(LinkCheck&) override {}
};

}  // namespace lx::nif
