// The DDS reader on hand-made files: header checks, every mask layout, mip
// chains that are short, long or odd-sized, cube maps.
#include <gtest/gtest.h>

#include <cstring>

#include "core/byte_writer.h"
#include "core/error.h"
#include "formats/image/dds_reader.h"
#include "formats/image/dxt.h"

namespace lx::image {
namespace {

struct Spec {
  uint32_t width = 4, height = 4, mips = 0, flags = 0x1007;
  uint32_t pf_flags = dds::kFourCC, fourcc = dds::kDxt1, bits = 0;
  std::array<uint32_t, 4> masks{};
  uint32_t caps2 = 0;
};

std::vector<uint8_t> header(const Spec& s) {
  std::vector<uint8_t> out;
  ByteWriter w(out);
  w.u32(dds::kMagic);
  w.u32(124);
  w.u32(s.flags);
  w.u32(s.height);
  w.u32(s.width);
  w.u32(0);
  w.u32(0);
  w.u32(s.mips);
  w.zeros(44);
  w.u32(32);
  w.u32(s.pf_flags);
  w.u32(s.fourcc);
  w.u32(s.bits);
  for (uint32_t m : s.masks) w.u32(m);
  w.u32(0x1000);
  w.u32(s.caps2);
  w.zeros(12);
  return out;
}

std::vector<uint8_t> with_payload(const Spec& s, size_t payload_bytes, uint8_t fill = 0) {
  std::vector<uint8_t> f = header(s);
  f.resize(f.size() + payload_bytes, fill);
  return f;
}

Spec masked(uint32_t pf_flags, uint32_t bits, std::array<uint32_t, 4> masks) {
  Spec s;
  s.width = 2;
  s.height = 1;
  s.pf_flags = pf_flags;
  s.fourcc = 0;
  s.bits = bits;
  s.masks = masks;
  return s;
}

template <class Fn>
FormatError format_error(Fn&& fn) {
  try {
    fn();
  } catch (const FormatError& e) {
    return e;
  }
  ADD_FAILURE() << "no FormatError";
  return FormatError("none");
}

TEST(DdsReader, RejectsBadMagic) {
  auto f = with_payload({}, 8);
  f[0] = 'X';
  FormatError e = format_error([&] { parse_dds(f); });
  EXPECT_EQ(e.offset(), 0u);
  EXPECT_NE(e.message().find("magic"), std::string::npos);
}

TEST(DdsReader, RejectsBadStructureSizes) {
  auto f = with_payload({}, 8);
  f[4] = 100;
  FormatError e = format_error([&] { parse_dds(f); });
  EXPECT_EQ(e.offset(), 4u);
  EXPECT_NE(e.message().find("expected 124"), std::string::npos);

  f = with_payload({}, 8);
  f[76] = 0;
  e = format_error([&] { parse_dds(f); });
  EXPECT_EQ(e.offset(), 76u);
  EXPECT_NE(e.message().find("expected 32"), std::string::npos);
}

TEST(DdsReader, RejectsAShortHeader) {
  auto f = header({});
  f.resize(100);
  FormatError e = format_error([&] { parse_dds(f); });
  EXPECT_NE(e.message().find("needs 128 bytes"), std::string::npos);
}

TEST(DdsReader, RefusesDx10Clearly) {
  Spec s;
  s.fourcc = dds::kDx10;
  auto f = header(s);
  ByteWriter w(f);
  w.u32(28);  // R8G8B8A8_UNORM
  w.u32(3);
  w.u32(0);
  w.u32(1);
  w.u32(0);
  f.resize(f.size() + 64);
  FormatError e = format_error([&] { parse_dds(f); });
  EXPECT_EQ(e.offset(), 84u);
  EXPECT_NE(e.message().find("DX10"), std::string::npos);
  EXPECT_NE(e.message().find("DXGI format 28"), std::string::npos);
  EXPECT_EQ(read_dds_header(f).dx10->dxgi_format, 28u);
}

TEST(DdsReader, RefusesUnknownFourCC) {
  Spec s;
  s.fourcc = dds::fourcc("ATI2");
  FormatError e = format_error([&] { parse_dds(with_payload(s, 16)); });
  EXPECT_NE(e.message().find("ATI2"), std::string::npos);
  s.fourcc = 113;  // D3DFMT_A16B16G16R16F written as a number
  e = format_error([&] { parse_dds(with_payload(s, 16)); });
  EXPECT_NE(e.message().find("0x00000071"), std::string::npos);
}

TEST(DdsReader, RefusesEmptyAndHugeSizes) {
  Spec s;
  s.width = 0;
  EXPECT_EQ(format_error([&] { parse_dds(with_payload(s, 8)); }).offset(), 16u);
  s.width = 4;
  s.height = 0;
  EXPECT_EQ(format_error([&] { parse_dds(with_payload(s, 8)); }).offset(), 12u);
  s.height = 20000;
  EXPECT_THROW(parse_dds(with_payload(s, 8)), RefusedError);
  s.height = 4;
  s.width = 16385;
  EXPECT_THROW(parse_dds(with_payload(s, 8)), RefusedError);
  s.width = 16384;  // the limit itself is fine, but the blocks are not there
  EXPECT_THROW(parse_dds(with_payload(s, 8)), FormatError);
}

TEST(DdsReader, RefusesVolumeTextures) {
  auto f = with_payload({}, 64);
  uint32_t depth = 4, caps2 = dds::kCaps2Volume;
  std::memcpy(&f[24], &depth, 4);
  std::memcpy(&f[112], &caps2, 4);
  EXPECT_NE(format_error([&] { parse_dds(f); }).message().find("volume"), std::string::npos);
}

TEST(DdsReader, LevelZeroMustBeComplete) {
  auto f = with_payload({}, 7);  // a 4x4 DXT1 needs 8
  FormatError e = format_error([&] { parse_dds(f); });
  EXPECT_EQ(e.offset(), 128u);
  EXPECT_NE(e.message().find("needs 8 bytes, 7 remain"), std::string::npos);
}

// One pixel per format, decoded from the masks alone.
struct MaskCase {
  const char* name;
  Spec spec;
  std::vector<uint8_t> pixels;     // two pixels as stored
  std::array<uint8_t, 8> expect;   // two RGBA texels
};

uint8_t s5(uint32_t v) { return static_cast<uint8_t>(v * 255 / 31); }
uint8_t s6(uint32_t v) { return static_cast<uint8_t>(v * 255 / 63); }
uint8_t s4(uint32_t v) { return static_cast<uint8_t>(v * 17); }

TEST(DdsReader, DecodesEveryMaskLayout) {
  const uint32_t rgb = dds::kRgb, rgba = dds::kRgb | dds::kAlphaPixels;
  const uint32_t lum = dds::kLuminance, luma = dds::kLuminance | dds::kAlphaPixels;
  // 565: r=1, g=2, b=3 / r=31, g=63, b=31
  uint16_t p565a = 1 << 11 | 2 << 5 | 3, p565b = 0xFFFF;
  // 1555: a=1 r=4 g=5 b=6 / a=0 r=31 g=0 b=31
  uint16_t p1555a = 0x8000 | 4 << 10 | 5 << 5 | 6, p1555b = 31 << 10 | 31;
  // 4444: a=0xA r=1 g=2 b=3 / a=0 r=0xF g=0 b=0xF
  uint16_t p4444a = 0xA123, p4444b = 0x0F0F;
  auto le16 = [](uint16_t a, uint16_t b) {
    return std::vector<uint8_t>{static_cast<uint8_t>(a), static_cast<uint8_t>(a >> 8), static_cast<uint8_t>(b),
                                static_cast<uint8_t>(b >> 8)};
  };
  std::vector<MaskCase> cases = {
      {"BGRA8", masked(rgba, 32, {0xFF0000, 0xFF00, 0xFF, 0xFF000000}), {1, 2, 3, 4, 5, 6, 7, 8}, {3, 2, 1, 4, 7, 6, 5, 8}},
      {"BGRX8", masked(rgb, 32, {0xFF0000, 0xFF00, 0xFF, 0}), {1, 2, 3, 4, 5, 6, 7, 8}, {3, 2, 1, 255, 7, 6, 5, 255}},
      {"RGBA8", masked(rgba, 32, {0xFF, 0xFF00, 0xFF0000, 0xFF000000}), {1, 2, 3, 4, 5, 6, 7, 8}, {1, 2, 3, 4, 5, 6, 7, 8}},
      {"BGR8", masked(rgb, 24, {0xFF0000, 0xFF00, 0xFF, 0}), {1, 2, 3, 4, 5, 6}, {3, 2, 1, 255, 6, 5, 4, 255}},
      {"RGB8", masked(rgb, 24, {0xFF, 0xFF00, 0xFF0000, 0}), {1, 2, 3, 4, 5, 6}, {1, 2, 3, 255, 4, 5, 6, 255}},
      {"RGB565", masked(rgb, 16, {0xF800, 0x7E0, 0x1F, 0}), le16(p565a, p565b),
       {s5(1), s6(2), s5(3), 255, 255, 255, 255, 255}},
      {"ARGB1555", masked(rgba, 16, {0x7C00, 0x3E0, 0x1F, 0x8000}), le16(p1555a, p1555b),
       {s5(4), s5(5), s5(6), 255, 255, 0, 255, 0}},
      {"XRGB1555", masked(rgb, 16, {0x7C00, 0x3E0, 0x1F, 0}), le16(p1555a, p1555b),
       {s5(4), s5(5), s5(6), 255, 255, 0, 255, 255}},
      {"ARGB4444", masked(rgba, 16, {0xF00, 0xF0, 0xF, 0xF000}), le16(p4444a, p4444b),
       {s4(1), s4(2), s4(3), s4(0xA), 255, 0, 255, 0}},
      {"L8", masked(lum, 8, {0xFF, 0, 0, 0}), {10, 200}, {10, 10, 10, 255, 200, 200, 200, 255}},
      {"LA8", masked(luma, 16, {0xFF, 0, 0, 0xFF00}), {10, 20, 30, 40}, {10, 10, 10, 20, 30, 30, 30, 40}},
      {"A8", masked(dds::kAlpha, 8, {0, 0, 0, 0xFF}), {10, 200}, {0, 0, 0, 10, 0, 0, 0, 200}},
  };
  for (const MaskCase& c : cases) {
    SCOPED_TRACE(c.name);
    std::vector<uint8_t> f = header(c.spec);
    f.insert(f.end(), c.pixels.begin(), c.pixels.end());
    DdsFile d = parse_dds(f);
    EXPECT_EQ(d.layout.name, c.name);
    EXPECT_FALSE(d.layout.compressed());
    EXPECT_EQ(d.gl_format(), 0u);
    EXPECT_EQ(d.block_size(), 0u);
    Image img = decode_level(d, d.faces[0].levels[0]);
    ASSERT_EQ(img.pixels.size(), 8u);
    for (int i = 0; i < 8; ++i) EXPECT_EQ(img.pixels[i], c.expect[i]) << "byte " << i;
  }
}

TEST(DdsReader, RejectsMasksThatCannotDescribeThePixel) {
  Spec s = masked(dds::kRgb, 16, {0xF800, 0x7E0, 0x1F0000, 0});  // blue outside 16 bits
  FormatError e = format_error([&] { parse_dds(with_payload(s, 4)); });
  EXPECT_EQ(e.offset(), 100u);
  s = masked(dds::kRgb, 16, {0xF801, 0x7E0, 0x1E, 0});  // red not one run of bits
  e = format_error([&] { parse_dds(with_payload(s, 4)); });
  EXPECT_EQ(e.offset(), 92u);
  EXPECT_NE(e.message().find("contiguous"), std::string::npos);
  s = masked(dds::kRgb, 12, {0xF00, 0xF0, 0xF, 0});
  EXPECT_EQ(format_error([&] { parse_dds(with_payload(s, 4)); }).offset(), 88u);
  s = masked(0x0, 32, {0xFF0000, 0xFF00, 0xFF, 0});  // no layout flag at all
  EXPECT_EQ(format_error([&] { parse_dds(with_payload(s, 8)); }).offset(), 80u);
}

TEST(DdsReader, FullChainWithSizesNotMultiplesOfFour) {
  Spec s;
  s.width = 5;
  s.height = 3;
  s.mips = 3;
  s.fourcc = dds::kDxt5;
  // 5x3: 2x1 blocks; 2x1: 1 block; 1x1: 1 block.
  std::vector<uint8_t> file = with_payload(s, 32 + 16 + 16);  // the levels point into it
  DdsFile d = parse_dds(file);
  ASSERT_EQ(d.level_count(), 3u);
  const auto& lv = d.faces[0].levels;
  EXPECT_EQ(lv[0].width, 5u);
  EXPECT_EQ(lv[0].height, 3u);
  EXPECT_EQ(lv[0].data.size(), 32u);
  EXPECT_EQ(lv[0].offset, 128u);
  EXPECT_EQ(lv[1].width, 2u);
  EXPECT_EQ(lv[1].height, 1u);
  EXPECT_EQ(lv[1].offset, 160u);
  EXPECT_EQ(lv[2].width, 1u);
  EXPECT_EQ(lv[2].height, 1u);
  EXPECT_EQ(lv[2].data.size(), 16u);
  EXPECT_TRUE(d.warnings.empty());
  EXPECT_EQ(d.gl_format(), 0x83F3u);
  EXPECT_EQ(d.block_size(), 16u);
  MipChain c = decode_face(d, 0);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c.levels[0].pixels.size(), 5u * 3 * 4);
  EXPECT_EQ(c.levels[2].pixels.size(), 4u);
}

TEST(DdsReader, OneByOne) {
  Spec s;
  s.width = s.height = 1;
  s.mips = 1;
  auto f = with_payload(s, 8);
  f[128] = 0xFF;  // c0 = 0x00FF... just some colour, index 0
  MipChain c = read_dds(f);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c.top().width, 1u);
  EXPECT_EQ(c.top().pixels.size(), 4u);
}

TEST(DdsReader, KeepsTheCompleteLevelsOfAShortChain) {
  Spec s;
  s.width = s.height = 8;
  s.mips = 4;  // 32 + 8 + 8 + 8 bytes declared
  std::vector<uint8_t> d_bytes = with_payload(s, 32 + 8 + 5);
  DdsFile d = parse_dds(d_bytes);
  EXPECT_EQ(d.level_count(), 2u);
  EXPECT_EQ(d.declared_levels, 4u);
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_NE(d.warnings[0].find("keeping 2 of 4 levels"), std::string::npos) << d.warnings[0];
  EXPECT_NE(d.warnings[0].find("0xA8"), std::string::npos) << d.warnings[0];
  std::vector<std::string> w;
  EXPECT_EQ(read_dds(with_payload(s, 32 + 8 + 5), &w).size(), 2u);
  EXPECT_EQ(w.size(), 1u);
}

TEST(DdsReader, ClampsADeclaredCountLongerThanTheChain) {
  Spec s;
  s.width = s.height = 8;
  s.mips = 10;
  std::vector<uint8_t> d_bytes = with_payload(s, 32 + 8 + 8 + 8);
  DdsFile d = parse_dds(d_bytes);
  EXPECT_EQ(d.level_count(), 4u);
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_NE(d.warnings[0].find("dwMipMapCount 10"), std::string::npos);
}

TEST(DdsReader, DeclaredSingleLevelWithMoreBytesKeepsOneLevel) {
  Spec s;
  s.width = s.height = 8;
  s.mips = 1;
  std::vector<uint8_t> d_bytes = with_payload(s, 32 + 8 + 8 + 8);
  DdsFile d = parse_dds(d_bytes);
  EXPECT_EQ(d.level_count(), 1u);
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_NE(d.warnings[0].find("24 bytes after the last level"), std::string::npos);
}

TEST(DdsReader, DoesNotRelyOnTheMipMapCountFlag) {
  Spec s;
  s.width = s.height = 8;
  s.mips = 4;
  s.flags = 0x7;  // no MIPMAPCOUNT, no PIXELFORMAT, ...
  EXPECT_EQ(parse_dds(with_payload(s, 56)).level_count(), 4u);
  s.flags = 0x0;  // not even WIDTH / HEIGHT: read anyway, with a warning
  std::vector<uint8_t> d_bytes = with_payload(s, 56);
  DdsFile d = parse_dds(d_bytes);
  EXPECT_EQ(d.level_count(), 4u);
  EXPECT_EQ(d.warnings.size(), 1u);
}

TEST(DdsReader, FourCCWithoutTheFourCCFlag) {
  Spec s;
  s.pf_flags = 0;
  s.fourcc = dds::kDxt3;
  std::vector<uint8_t> d_bytes = with_payload(s, 16);
  DdsFile d = parse_dds(d_bytes);
  EXPECT_EQ(d.layout.name, "DXT3");
  EXPECT_EQ(d.warnings.size(), 1u);
}

TEST(DdsReader, Palette8) {
  Spec s = masked(dds::kPaletteIndexed8, 8, {});
  auto f = header(s);
  for (int i = 0; i < 256; ++i) {
    uint8_t e[4] = {static_cast<uint8_t>(i), static_cast<uint8_t>(255 - i), 7, static_cast<uint8_t>(i / 2)};
    f.insert(f.end(), e, e + 4);
  }
  f.push_back(3);
  f.push_back(250);
  MipChain c = read_dds(f);
  const uint8_t want[8] = {3, 252, 7, 1, 250, 5, 7, 125};
  EXPECT_EQ(0, std::memcmp(c.top().pixels.data(), want, 8));
  f.resize(128 + 1000);
  EXPECT_THROW(parse_dds(f), FormatError);  // palette cut short
}

// Cube faces in order +X -X +Y -Y +Z -Z, each with its chain; face k's
// blocks are filled with byte k so the face order can be seen.
std::vector<uint8_t> cube(uint32_t faces_mask, uint32_t levels, size_t cut_tail = 0) {
  Spec s;
  s.width = s.height = 8;
  s.mips = levels;
  s.caps2 = dds::kCaps2Cubemap | faces_mask;
  auto f = header(s);
  int k = 0;
  for (uint32_t face = 0; face < 6; ++face) {
    if (!(faces_mask & (0x400u << face))) continue;
    for (uint32_t i = 0; i < levels; ++i) f.insert(f.end(), compressed_size(BlockFormat::Dxt1, 8 >> i, 8 >> i), k * 16 + i);
    ++k;
  }
  f.resize(f.size() - cut_tail);
  return f;
}

TEST(DdsReader, CubeMapsReadAsSixChainsOrAreRefusedAsASingleImage) {
  auto f = cube(dds::kCaps2CubemapAllFaces, 2);
  try {
    read_dds(f);
    ADD_FAILURE() << "a cube map read as one image";
  } catch (const RefusedError& e) {
    EXPECT_NE(e.message().find("cube map"), std::string::npos);
  }
  DdsFile d = parse_dds(f);
  EXPECT_TRUE(d.cubemap);
  ASSERT_EQ(d.faces.size(), 6u);
  for (uint32_t k = 0; k < 6; ++k) {
    EXPECT_EQ(d.faces[k].face, k);
    ASSERT_EQ(d.faces[k].levels.size(), 2u);
    EXPECT_EQ(d.faces[k].levels[0].data[0], k * 16);
    EXPECT_EQ(d.faces[k].levels[1].data[0], k * 16 + 1);
  }
  auto chains = read_dds_faces(f);
  ASSERT_EQ(chains.size(), 6u);
  EXPECT_EQ(chains[5].levels[1].width, 4u);
}

TEST(DdsReader, PartialAndTruncatedCubeMaps) {
  std::vector<uint8_t> three_bytes = cube(0x400 | 0x1000 | 0x4000, 2);  // +X +Y +Z
  DdsFile three = parse_dds(three_bytes);
  ASSERT_EQ(three.faces.size(), 3u);
  EXPECT_EQ(three.faces[1].face, 2u);
  EXPECT_EQ(three.warnings.size(), 1u);

  // The last face loses its second level: every face keeps one.
  std::vector<uint8_t> cut_bytes = cube(dds::kCaps2CubemapAllFaces, 2, 1);
  DdsFile cut = parse_dds(cut_bytes);
  ASSERT_EQ(cut.faces.size(), 6u);
  for (const DdsFace& face : cut.faces) EXPECT_EQ(face.levels.size(), 1u);
  EXPECT_EQ(cut.warnings.size(), 1u);

  // The last face is missing altogether.
  FormatError e = format_error([&] { parse_dds(cube(dds::kCaps2CubemapAllFaces, 2, 40)); });
  EXPECT_NE(e.message().find("cube face -Z"), std::string::npos) << e.message();

  Spec s;
  s.caps2 = dds::kCaps2Cubemap;  // no faces named
  EXPECT_EQ(format_error([&] { parse_dds(with_payload(s, 48)); }).offset(), 112u);
}

}  // namespace
}  // namespace lx::image
