// TGA, BMP and PNG through stb_image, against realdata's references.
//
// TGA: every GIMP file (both origins, raw and RLE, L/LA/P/RGB/RGBA) equals
// its {size}_{mode}.png exactly.
//
// BMP (bmpsuite): pal1, pal1bg, pal1wb, pal4, pal4rle, rgb24, rgb24pal,
// rgb32 and rgb32bf equal their references exactly. The 8-bit and 16-bit files do
// not: bmpsuite's reference PNGs were made with slightly different colour
// values (pal8.png has green 42 where pal8.bmp's palette says 43; the
// 16-bit references round v * 255 / 31, stb widens 5-bit fields by bit
// replication, (v << 3) | (v >> 2), and the two differ by at most 1). For those the
// decode is checked exactly against the file itself (each pixel is the
// palette entry its index names, or the 5/6-bit fields widened by bit
// replication) and within 1 of the reference.
//
// rgb16-565pal and rgb24pal keep an unused palette between header and
// pixels, which stb_image 2.27 refuses ("bad offset"); the reader hands stb a
// copy without the gap. stb has no RLE decoder: pal4rle and pal8rle are
// expanded by bmp_rle first, and must decode exactly like pal4 and pal8.
#include <gtest/gtest.h>

#include <cstring>
#include <map>
#include <set>

#include "core/error.h"
#include "core/test_support.h"
#include "formats/image/image_test_util.h"
#include "formats/image/raster_reader.h"
#include "formats/image/raster_writer.h"

namespace lx::image {
namespace {

namespace fs = std::filesystem;

Image load(RasterFormat f, const fs::path& p) { return decode_raster(f, test::read_bytes(p), p.string()); }

TEST(Tga, EveryGimpFileEqualsItsReference) {
  LX_REQUIRE_REALDATA(root);
  int compared = 0;
  std::map<std::string, Image> by_name;
  for (auto& e : fs::directory_iterator(root / "tga" / "pillow_common")) {
    if (e.path().extension() != ".tga") continue;
    // {w}x{h}_{mode}_{origin}_{compression}.tga -> {w}x{h}_{mode}.png
    std::string stem = e.path().stem().string();
    std::string base = stem.substr(0, stem.rfind('_'));
    base = base.substr(0, base.rfind('_'));
    SCOPED_TRACE(stem);
    Image got = load(RasterFormat::Tga, e.path());
    Image ref = test::load_png(e.path().parent_path() / (base + ".png"));
    test::Diff d = test::compare(got, ref);
    EXPECT_EQ(d.max, 0) << d.channels_differing << " channels differ";
    by_name[stem] = got;
    ++compared;
  }
  EXPECT_EQ(compared, 24);
  // Bottom-left and top-left origin files hold their rows in opposite
  // orders, yet decode the same.
  for (const char* mode : {"l", "la", "p", "rgb", "rgba"}) {
    std::string bl = std::string("200x32_") + mode + "_bl_raw", tl = std::string("200x32_") + mode + "_tl_rle";
    EXPECT_EQ(by_name[bl], by_name[tl]) << mode;
  }
}

std::vector<uint8_t> tiny_tga(uint8_t descriptor) {
  // 2x2, 24-bit raw; stored pixels (B, G, R): red, green, blue, white.
  const uint8_t file[30] = {0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, 0, 2, 0, 24, descriptor,
                            0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255};
  return std::vector<uint8_t>(file, file + 30);
}

TEST(Tga, OriginBitsAreHonoured) {
  const uint8_t red[4] = {255, 0, 0, 255}, green[4] = {0, 255, 0, 255}, blue[4] = {0, 0, 255, 255},
                white[4] = {255, 255, 255, 255};
  auto expect = [](const Image& img, const uint8_t* tl, const uint8_t* tr, const uint8_t* bl, const uint8_t* br) {
    EXPECT_EQ(0, std::memcmp(img.at(0, 0), tl, 4));
    EXPECT_EQ(0, std::memcmp(img.at(1, 0), tr, 4));
    EXPECT_EQ(0, std::memcmp(img.at(0, 1), bl, 4));
    EXPECT_EQ(0, std::memcmp(img.at(1, 1), br, 4));
  };
  expect(decode_tga(tiny_tga(0x20), "tl.tga"), red, green, blue, white);  // top-left: as stored
  expect(decode_tga(tiny_tga(0x00), "bl.tga"), blue, white, red, green);  // bottom-left: rows flipped
  expect(decode_tga(tiny_tga(0x30), "tr.tga"), green, red, white, blue);  // top-right: columns flipped
  expect(decode_tga(tiny_tga(0x10), "br.tga"), white, blue, green, red);  // bottom-right: both
}

TEST(Tga, TruncatedFilesFailCleanly) {
  auto t = tiny_tga(0x20);
  t.pop_back();
  try {
    decode_tga(t, "short.tga");
    ADD_FAILURE() << "decoded a short TGA";
  } catch (const FormatError& e) {
    EXPECT_EQ(e.file(), "short.tga");
    EXPECT_NE(e.message().find("need 12 bytes, 11 remain"), std::string::npos) << e.what();
  }
  LX_REQUIRE_REALDATA(root);
  // Every cut of the RLE files (whose packets are followed) must fail.
  for (const char* name : {"200x32_rgba_bl_rle.tga", "200x32_p_tl_rle.tga", "200x32_la_bl_rle.tga"}) {
    std::vector<uint8_t> whole = test::read_bytes(root / "tga" / "pillow_common" / name);
    int errors = 0;
    for (size_t i = 0; i < 50; ++i) {
      size_t cut = whole.size() * i / 50;
      std::vector<uint8_t> part(whole.begin(), whole.begin() + static_cast<ptrdiff_t>(cut));
      try {
        decode_tga(part, name);
      } catch (const FormatError&) {
        ++errors;
      }
    }
    EXPECT_EQ(errors, 50) << name;
  }
}

struct BmpCase {
  const char* file;
  const char* reference;
  int tolerance;  // see the file comment
};

const BmpCase kGoodBmps[] = {
    {"pal1.bmp", "pal1.png", 0},        {"pal1bg.bmp", "pal1bg.png", 0},
    {"pal1wb.bmp", "pal1.png", 0},      {"pal4.bmp", "pal4.png", 0},        {"pal4rle.bmp", "pal4.png", 0},
    {"pal8.bmp", "pal8.png", 1},        {"pal8rle.bmp", "pal8.png", 1},        {"pal8-0.bmp", "pal8.png", 1},
    {"pal8os2.bmp", "pal8.png", 1},     {"pal8topdown.bmp", "pal8.png", 1},
    {"pal8v4.bmp", "pal8.png", 1},      {"pal8v5.bmp", "pal8.png", 1},
    {"pal8w124.bmp", "pal8w124.png", 1}, {"pal8w125.bmp", "pal8w125.png", 1},
    {"pal8w126.bmp", "pal8w126.png", 1}, {"pal8nonsquare.bmp", "pal8nonsquare-e.png", 1},
    {"rgb16.bmp", "rgb16.png", 1},      {"rgb16-565.bmp", "rgb16-565.png", 1},
    {"rgb16-565pal.bmp", "rgb16-565.png", 1}, {"rgb24.bmp", "rgb24.png", 0},
    {"rgb24pal.bmp", "rgb24.png", 0},   {"rgb32.bmp", "rgb24.png", 0},
    {"rgb32bf.bmp", "rgb24.png", 0},
};

// What the file itself says each pixel is, read without stb: palette
// entries for 8-bit files, bit-replicated 5/6-bit fields for 16-bit ones.
Image independent_bmp_decode(const std::vector<uint8_t>& b) {
  auto u16 = [&](size_t o) { return static_cast<uint32_t>(b[o] | b[o + 1] << 8); };
  auto u32 = [&](size_t o) { return static_cast<uint32_t>(b[o] | b[o + 1] << 8 | b[o + 2] << 16 | b[o + 3] << 24); };
  uint32_t data = u32(10), hs = u32(14);
  int32_t w = hs == 12 ? static_cast<int32_t>(u16(18)) : static_cast<int32_t>(u32(18));
  int32_t h = hs == 12 ? static_cast<int16_t>(u16(20)) : static_cast<int32_t>(u32(22));
  uint32_t bpp = hs == 12 ? u16(24) : u16(28), comp = hs == 12 ? 0 : u32(30);
  uint32_t rows = static_cast<uint32_t>(h < 0 ? -h : h);
  Image img(static_cast<uint32_t>(w), rows);
  size_t stride = (static_cast<size_t>(w) * bpp + 31) / 32 * 4;
  size_t entry = hs == 12 ? 3 : 4, pal = 14 + hs;
  uint32_t masks[3] = {0x7C00, 0x3E0, 0x1F};
  if (comp == 3) masks[0] = u32(54), masks[1] = u32(58), masks[2] = u32(62);
  for (uint32_t y = 0; y < rows; ++y) {
    size_t src = data + (h < 0 ? y : rows - 1 - y) * stride;
    for (uint32_t x = 0; x < static_cast<uint32_t>(w); ++x) {
      uint8_t* p = img.at(x, y);
      p[3] = 255;
      if (bpp == 8) {
        const uint8_t* e = &b[pal + b[src + x] * entry];
        p[0] = e[2], p[1] = e[1], p[2] = e[0];
      } else {
        uint32_t v = u16(src + 2 * x);
        for (int c = 0; c < 3; ++c) {
          uint32_t m = masks[c], shift = static_cast<uint32_t>(__builtin_ctz(m)), bits = static_cast<uint32_t>(__builtin_popcount(m));
          uint32_t f = (v & m) >> shift;
          p[c] = static_cast<uint8_t>((f << (8 - bits)) | (f >> (2 * bits - 8)));
        }
      }
    }
  }
  return img;
}

TEST(Bmp, GoodFilesEqualTheirReferences) {
  LX_REQUIRE_REALDATA(root);
  for (const BmpCase& c : kGoodBmps) {
    SCOPED_TRACE(c.file);
    fs::path p = root / "bmp" / "bmpsuite_g" / c.file;
    Image got = load(RasterFormat::Bmp, p);
    test::Diff d = test::compare(got, test::load_png(root / "bmp" / "bmpsuite_ref" / c.reference));
    EXPECT_LE(d.max, c.tolerance) << d.channels_differing << " channels differ";
    // (The RLE files are held to their uncompressed twins instead, below.)
    if (c.tolerance != 0 && std::string_view(c.file).find("rle") == std::string_view::npos) {
      test::Diff self = test::compare(got, independent_bmp_decode(test::read_bytes(p)));
      EXPECT_EQ(self.max, 0) << "decode differs from the file's own palette / bit fields";
    }
  }
}

TEST(Bmp, RleFilesDecodeLikeTheirUncompressedTwins) {
  LX_REQUIRE_REALDATA(root);
  fs::path g = root / "bmp" / "bmpsuite_g";
  EXPECT_EQ(load(RasterFormat::Bmp, g / "pal8rle.bmp"), load(RasterFormat::Bmp, g / "pal8.bmp"));
  EXPECT_EQ(load(RasterFormat::Bmp, g / "pal4rle.bmp"), load(RasterFormat::Bmp, g / "pal4.bmp"));
  // Cut anywhere before its end-of-bitmap code, an RLE file fails cleanly.
  std::vector<uint8_t> whole = test::read_bytes(g / "pal8rle.bmp");
  for (size_t i = 0; i < 40; ++i) {
    std::vector<uint8_t> part(whole.begin(), whole.begin() + static_cast<ptrdiff_t>(whole.size() * i / 40));
    EXPECT_THROW(decode_bmp(part, "cut.bmp"), FormatError) << i;
  }
}

// bmpsuite's bad files. lxengine's own checks (raster_checks.h, bmp_rle.h)
// run before stb_image and catch all of them, with the offset of the
// offending field; several stb would have decoded leniently (a cut-short
// file, a huge biSizeImage or bfSize, biClrUsed above 256, an index past
// the palette). None is left to stb's own checks. baddens1/2 only
// carry absurd pixels-per-metre values, a field no decoder uses: they are
// decoded best-effort and must equal pal1.png, the picture they hold.
TEST(Bmp, BadFilesFailCleanly) {
  LX_REQUIRE_REALDATA(root);
  const std::map<std::string, std::string> refused_by_us = {
      {"badbitcount.bmp", "bit count 30000"},    {"badbitssize.bmp", "biSizeImage"},
      {"badfilesize.bmp", "bfSize"},             {"badheadersize.bmp", "info header size 66"},
      {"badpalettesize.bmp", "biClrUsed"},       {"badplanes.bmp", "planes 30000"},
      {"badwidth.bmp", "width -127"},            {"pal8badindex.bmp", "palette index 10"},
      {"reallybig.bmp", "3000000x2000000"},      {"shortfile.bmp", "needs 1024 bytes, 211 remain"},
      {"badrle.bmp", "runs outside"},            {"rletopdown.bmp", "top-down"},
  };
  const std::set<std::string> best_effort = {"baddens1.bmp", "baddens2.bmp"};
  Image pal1 = test::load_png(root / "bmp" / "bmpsuite_ref" / "pal1.png");
  int seen = 0;
  for (auto& e : fs::directory_iterator(root / "bmp" / "bmpsuite_b")) {
    std::string name = e.path().filename().string();
    SCOPED_TRACE(name);
    ++seen;
    if (best_effort.count(name)) {
      EXPECT_EQ(test::compare(load(RasterFormat::Bmp, e.path()), pal1).max, 0);
      continue;
    }
    try {
      load(RasterFormat::Bmp, e.path());
      ADD_FAILURE() << "decoded";
    } catch (const FormatError& err) {
      EXPECT_EQ(err.file(), e.path().string());
      EXPECT_NE(std::string(err.what()).find(name), std::string::npos);
      if (auto it = refused_by_us.find(name); it != refused_by_us.end()) {
        EXPECT_NE(err.message().find(it->second), std::string::npos) << err.what();
        EXPECT_TRUE(err.offset().has_value()) << err.what();
      } else {
        ADD_FAILURE() << "unlisted bad file: " << err.what();
      }
    }
  }
  EXPECT_EQ(seen, 14);
}

// bmpsuite's questionable files: no expectation beyond a clean result. Two
// are left to stb_image's own checks (pal8offs: a palette offset stb
// rejects; pal8os2v2: an OS/2 2.x header stb does not read), and their
// errors carry stb's reason.
TEST(Bmp, QuestionableFilesDecodeOrFailCleanly) {
  LX_REQUIRE_REALDATA(root);
  int decoded = 0, failed = 0;
  for (auto& e : fs::directory_iterator(root / "bmp" / "bmpsuite_q")) {
    try {
      Image img = load(RasterFormat::Bmp, e.path());
      EXPECT_EQ(img.width, 127u) << e.path();
      ++decoded;
    } catch (const FormatError& err) {
      EXPECT_EQ(err.file(), e.path().string());
      EXPECT_NE(err.message().find("stb_image cannot decode it"), std::string::npos) << err.what();
      ++failed;
    }
  }
  EXPECT_EQ(decoded, 8);
  EXPECT_EQ(failed, 2);
}

TEST(Raster, WritersRoundTripLosslessly) {
  Image src = test::smooth_image(37, 21);
  for (RasterFormat f : {RasterFormat::Png, RasterFormat::Tga, RasterFormat::Bmp}) {
    SCOPED_TRACE(raster_format_name(f));
    RasterInfo info;
    Image back = decode_raster(f, encode_raster(f, src), "mem", &info);
    EXPECT_EQ(back, src);
    EXPECT_EQ(info.channels, 4);
  }
}

TEST(Raster, RefusesOtherFormatsBytes) {
  std::vector<uint8_t> tga = tiny_tga(0x20);
  EXPECT_THROW(decode_png(tga, "x.png"), FormatError);
  EXPECT_THROW(decode_bmp(tga, "x.bmp"), FormatError);
  std::vector<uint8_t> png = encode_png(test::smooth_image(4, 4));
  EXPECT_THROW(decode_tga(png, "x.tga"), FormatError);
  png.resize(png.size() / 2);
  try {
    decode_png(png, "cut.png");
    ADD_FAILURE() << "decoded half a PNG";
  } catch (const FormatError& e) {
    EXPECT_EQ(e.file(), "cut.png");
    EXPECT_NE(e.message().find("stb_image"), std::string::npos);
  }
}

}  // namespace
}  // namespace lx::image
