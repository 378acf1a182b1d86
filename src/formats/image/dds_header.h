// The 128-byte DDS header (FORMATS.md 4.1) and the DX10 extension, as raw
// fields. read_dds_header checks only what every DDS must have (magic, the
// two structure sizes); what the fields mean is dds_pixel_format's and
// dds_reader's business.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "core/byte_reader.h"

namespace lx::image {

namespace dds {
inline constexpr uint32_t kMagic = 0x20534444;  // "DDS "
inline constexpr uint32_t kHeaderSize = 124;
inline constexpr uint32_t kPixelFormatSize = 32;
inline constexpr size_t kDataOffset = 128;  // 4 + 124
inline constexpr size_t kDx10Size = 20;

// dwFlags
inline constexpr uint32_t kCaps = 0x1, kHeight = 0x2, kWidth = 0x4, kPitch = 0x8, kPixelFormat = 0x1000,
                          kMipMapCount = 0x20000, kLinearSize = 0x80000, kDepth = 0x800000;
// ddspf.dwFlags
inline constexpr uint32_t kAlphaPixels = 0x1, kAlpha = 0x2, kFourCC = 0x4, kPaletteIndexed8 = 0x20,
                          kRgb = 0x40, kYuv = 0x200, kLuminance = 0x20000, kBumpDuDv = 0x80000;
// dwCaps, dwCaps2
inline constexpr uint32_t kCapsComplex = 0x8, kCapsTexture = 0x1000, kCapsMipMap = 0x400000;
inline constexpr uint32_t kCaps2Cubemap = 0x200, kCaps2CubemapAllFaces = 0xFC00, kCaps2Volume = 0x200000;

constexpr uint32_t fourcc(const char (&s)[5]) {
  return static_cast<uint32_t>(static_cast<uint8_t>(s[0])) | static_cast<uint32_t>(static_cast<uint8_t>(s[1])) << 8 |
         static_cast<uint32_t>(static_cast<uint8_t>(s[2])) << 16 | static_cast<uint32_t>(static_cast<uint8_t>(s[3])) << 24;
}
inline constexpr uint32_t kDxt1 = fourcc("DXT1"), kDxt2 = fourcc("DXT2"), kDxt3 = fourcc("DXT3"),
                          kDxt4 = fourcc("DXT4"), kDxt5 = fourcc("DXT5"), kDx10 = fourcc("DX10");

// File offsets of the fields, for messages.
inline constexpr uint64_t kOffSize = 4, kOffFlags = 8, kOffHeight = 12, kOffWidth = 16, kOffDepth = 24,
                          kOffMipCount = 28, kOffPfSize = 76, kOffPfFlags = 80, kOffFourCC = 84,
                          kOffBitCount = 88, kOffMasks = 92, kOffCaps = 108, kOffCaps2 = 112;
}  // namespace dds

struct DdsPixelFormat {
  uint32_t size = 0;
  uint32_t flags = 0;
  uint32_t fourcc = 0;
  uint32_t rgb_bit_count = 0;
  std::array<uint32_t, 4> masks{};  // R, G, B, A
};

struct DdsDx10Header {
  uint32_t dxgi_format = 0;
  uint32_t resource_dimension = 0;
  uint32_t misc_flag = 0;
  uint32_t array_size = 0;
  uint32_t misc_flags2 = 0;
};

struct DdsHeader {
  uint32_t size = 0;
  uint32_t flags = 0;
  uint32_t height = 0;
  uint32_t width = 0;
  uint32_t pitch_or_linear_size = 0;
  uint32_t depth = 0;
  uint32_t mip_map_count = 0;
  std::array<uint32_t, 11> reserved1{};
  DdsPixelFormat pf;
  uint32_t caps = 0, caps2 = 0, caps3 = 0, caps4 = 0, reserved2 = 0;
  std::optional<DdsDx10Header> dx10;  // present when pf.fourcc is "DX10"

  // Offset of the first level (128, or 148 after a DX10 header).
  size_t data_offset() const { return dds::kDataOffset + (dx10 ? dds::kDx10Size : 0); }
  // The writer's tag some tools leave in reserved1: its first 8 non-NUL
  // bytes (GIMP writes "GIMP-DDS" at the start, NVTT "NVTT" and a version
  // at reserved1[9]).
  std::string reserved1_tag() const;
};

// Throws FormatError naming the offset: too short, wrong magic, dwSize not
// 124, ddspf.dwSize not 32, DX10 header cut short.
DdsHeader read_dds_header(Bytes bytes);

// "DXT1", or "0x00000071" for a FourCC that is not four printable bytes.
std::string fourcc_name(uint32_t fourcc);

}  // namespace lx::image
