#include "formats/image/dds_pixel_format.h"

#include <bit>

#include <fmt/format.h>

#include "core/error.h"

namespace lx::image {
namespace {

const char* dxgi_name(uint32_t f) {
  switch (f) {
    case 28: return "R8G8B8A8_UNORM";
    case 29: return "R8G8B8A8_UNORM_SRGB";
    case 71: return "BC1_UNORM";
    case 72: return "BC1_UNORM_SRGB";
    case 74: return "BC2_UNORM";
    case 77: return "BC3_UNORM";
    case 87: return "B8G8R8A8_UNORM";
    case 98: return "BC7_UNORM";
    default: return nullptr;
  }
}

// Checks that `mask` is one run of bits inside a `bits`-bit pixel.
MaskChannel channel(uint32_t mask, uint32_t bits, const char* which, uint64_t offset) {
  MaskChannel c;
  if (mask == 0) return c;
  if (bits < 32 && (mask >> bits) != 0)
    throw FormatError(fmt::format("{} mask 0x{:08X} has bits outside a {}-bit pixel", which, mask, bits), offset);
  c.shift = static_cast<uint32_t>(std::countr_zero(mask));
  uint32_t run = mask >> c.shift;
  if ((run & (run + 1)) != 0)
    throw FormatError(fmt::format("{} mask 0x{:08X} is not one contiguous run of bits", which, mask), offset);
  c.mask = mask;
  c.max = run;
  return c;
}

bool is(const DdsPixelFormat& pf, uint32_t r, uint32_t g, uint32_t b, uint32_t a) {
  return pf.masks[0] == r && pf.masks[1] == g && pf.masks[2] == b && pf.masks[3] == a;
}

std::string masked_name(const DdsPixelFormat& pf, const DdsLayout& l, bool alpha_only) {
  const uint32_t n = l.bits_per_pixel;
  if (alpha_only) return n == 8 && l.a.mask == 0xFF ? "A8" : fmt::format("A{}", n);
  if (l.luminance) {
    if (!l.a.present()) return n == 8 && l.r.mask == 0xFF ? "L8" : fmt::format("L{}", n);
    if (n == 16 && l.r.mask == 0xFF && l.a.mask == 0xFF00) return "LA8";
    if (n == 8 && l.r.mask == 0x0F && l.a.mask == 0xF0) return "LA4";
    return fmt::format("LA{}", n);
  }
  // 8-bit channels by their order in memory; packed 16-bit formats by
  // their bit fields from high to low, the way they are usually written.
  if (n == 32 && is(pf, 0xFF0000, 0xFF00, 0xFF, 0xFF000000)) return "BGRA8";
  if (n == 32 && is(pf, 0xFF0000, 0xFF00, 0xFF, 0)) return "BGRX8";
  if (n == 32 && is(pf, 0xFF, 0xFF00, 0xFF0000, 0xFF000000)) return "RGBA8";
  if (n == 32 && is(pf, 0xFF, 0xFF00, 0xFF0000, 0)) return "RGBX8";
  if (n == 24 && is(pf, 0xFF0000, 0xFF00, 0xFF, 0)) return "BGR8";
  if (n == 24 && is(pf, 0xFF, 0xFF00, 0xFF0000, 0)) return "RGB8";
  if (n == 16 && is(pf, 0xF800, 0x7E0, 0x1F, 0)) return "RGB565";
  if (n == 16 && is(pf, 0x7C00, 0x3E0, 0x1F, 0x8000)) return "ARGB1555";
  if (n == 16 && is(pf, 0x7C00, 0x3E0, 0x1F, 0)) return "XRGB1555";
  if (n == 16 && is(pf, 0xF00, 0xF0, 0xF, 0xF000)) return "ARGB4444";
  if (n == 16 && is(pf, 0xF00, 0xF0, 0xF, 0)) return "XRGB4444";
  return fmt::format("masked{} R{:X} G{:X} B{:X} A{:X}", n, l.r.mask, l.g.mask, l.b.mask, l.a.mask);
}

DdsLayout block_layout(const DdsHeader& h, std::vector<std::string>& warnings) {
  const DdsPixelFormat& pf = h.pf;
  DdsLayout l;
  l.encoding = DdsEncoding::Block;
  switch (pf.fourcc) {
    case dds::kDxt1: l.block = BlockFormat::Dxt1; break;
    case dds::kDxt2: l.premultiplied = true; [[fallthrough]];
    case dds::kDxt3: l.block = BlockFormat::Dxt3; break;
    case dds::kDxt4: l.premultiplied = true; [[fallthrough]];
    case dds::kDxt5: l.block = BlockFormat::Dxt5; break;
    case dds::kDx10: {
      uint32_t f = h.dx10 ? h.dx10->dxgi_format : 0;
      const char* n = dxgi_name(f);
      throw FormatError(fmt::format("FourCC DX10: the DX10 extension header (DXGI format {}{}) is not supported; "
                                    "expected DXT1, DXT3 or DXT5 (Morrowind does not use DX10 files)",
                                    f, n ? fmt::format(" {}", n) : std::string()),
                        dds::kOffFourCC);
    }
    default:
      throw FormatError(fmt::format("unsupported FourCC {}: expected DXT1, DXT3 or DXT5", fourcc_name(pf.fourcc)),
                        dds::kOffFourCC);
  }
  l.bits_per_pixel = l.block == BlockFormat::Dxt1 ? 4 : 8;
  l.name = fourcc_name(pf.fourcc);
  if (l.premultiplied)
    warnings.push_back(fmt::format("{} stores premultiplied alpha; decoded as {} without unpremultiplying", l.name,
                                   block_format_name(l.block)));
  if (pf.rgb_bit_count != 0)
    warnings.push_back(fmt::format("ignoring dwRGBBitCount {} beside FourCC {}", pf.rgb_bit_count, l.name));
  return l;
}

DdsLayout masked_layout(const DdsHeader& h, std::vector<std::string>& warnings) {
  const DdsPixelFormat& pf = h.pf;
  DdsLayout l;
  l.encoding = DdsEncoding::Masked;
  const uint32_t n = pf.rgb_bit_count;
  if (n != 8 && n != 16 && n != 24 && n != 32)
    throw FormatError(fmt::format("dwRGBBitCount {}: expected 8, 16, 24 or 32 for an uncompressed format", n),
                      dds::kOffBitCount);
  l.bits_per_pixel = n;
  const bool lum = pf.flags & dds::kLuminance;
  const bool rgb = !lum && (pf.flags & dds::kRgb);
  const bool alpha_only = !lum && !rgb;  // only ALPHA / ALPHAPIXELS left
  const bool want_alpha = (pf.flags & (dds::kAlphaPixels | dds::kAlpha)) != 0;

  if (want_alpha) l.a = channel(pf.masks[3], n, "alpha", dds::kOffMasks + 12);
  if (lum) {
    l.luminance = true;
    uint32_t m = pf.masks[0];
    if (n < 32 && (m >> n) != 0 && (l.a.mask & 0xFF) == 0) {
      // Seen in the wild (Pillow's uncompressed_l.dds: 8 bits, mask
      // 0xFF000000): the mask cannot describe the pixel, the grey level is
      // the low byte.
      warnings.push_back(fmt::format("luminance mask 0x{:08X} lies outside the {}-bit pixel; reading the low byte", m, n));
      m = 0xFF;
    }
    l.r = channel(m, n, "luminance", dds::kOffMasks);
    if (!l.r.present()) throw FormatError("LUMINANCE pixel format with a zero luminance mask", dds::kOffMasks);
  } else if (rgb) {
    l.r = channel(pf.masks[0], n, "red", dds::kOffMasks);
    l.g = channel(pf.masks[1], n, "green", dds::kOffMasks + 4);
    l.b = channel(pf.masks[2], n, "blue", dds::kOffMasks + 8);
    if (!l.r.present() && !l.g.present() && !l.b.present())
      throw FormatError("RGB pixel format with all three colour masks zero", dds::kOffMasks);
  } else if (!l.a.present()) {
    throw FormatError("ALPHA pixel format with a zero alpha mask", dds::kOffMasks + 12);
  }
  if (want_alpha && !l.a.present() && !alpha_only)
    warnings.push_back("ALPHAPIXELS is set but the alpha mask is zero; reading the image as opaque");
  l.name = masked_name(pf, l, alpha_only);
  return l;
}

}  // namespace

uint64_t DdsLayout::level_size(uint32_t width, uint32_t height) const {
  if (encoding == DdsEncoding::Block) return compressed_size(block, width, height);
  return static_cast<uint64_t>(height) * ((static_cast<uint64_t>(width) * bits_per_pixel + 7) / 8);
}

DdsLayout classify_pixel_format(const DdsHeader& h, std::vector<std::string>& warnings) {
  const DdsPixelFormat& pf = h.pf;
  if (pf.flags & dds::kFourCC) return block_layout(h, warnings);
  if (pf.flags & (dds::kYuv | dds::kBumpDuDv))
    throw FormatError(fmt::format("pixel format flags 0x{:X}: YUV and bump (DuDv) formats are not supported", pf.flags),
                      dds::kOffPfFlags);
  if (pf.flags & dds::kPaletteIndexed8) {
    DdsLayout l;
    l.encoding = DdsEncoding::Palette8;
    l.bits_per_pixel = 8;
    l.name = "P8";
    if (pf.rgb_bit_count != 8)
      warnings.push_back(fmt::format("ignoring dwRGBBitCount {} of an 8-bit palette format", pf.rgb_bit_count));
    return l;
  }
  if (pf.flags & (dds::kRgb | dds::kLuminance | dds::kAlpha | dds::kAlphaPixels)) return masked_layout(h, warnings);
  // No layout flag at all: a writer that forgot DDPF_FOURCC still names
  // its block format.
  if (pf.fourcc == dds::kDxt1 || pf.fourcc == dds::kDxt3 || pf.fourcc == dds::kDxt5) {
    warnings.push_back(fmt::format("pixel format flags 0x{:X} lack FOURCC; using FourCC {}", pf.flags,
                                   fourcc_name(pf.fourcc)));
    return block_layout(h, warnings);
  }
  throw FormatError(fmt::format("pixel format flags 0x{:X}: expected FOURCC (0x4), RGB (0x40), LUMINANCE (0x20000), "
                                "ALPHA (0x2) or PALETTEINDEXED8 (0x20)",
                                pf.flags),
                    dds::kOffPfFlags);
}

}  // namespace lx::image
