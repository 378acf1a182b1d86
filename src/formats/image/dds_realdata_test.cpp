// Every DDS in realdata/dds against EXPECTED_dds.json: the parsed header,
// the decoded top level against its reference image, every level's blocks
// against libsquish, and a truncation sweep.
//
// Tolerances: DXT decodes within 1 per channel of the references (Pillow
// truncates interpolated values, lxengine rounds, see the realdata README);
// uncompressed formats exactly.
#include <gtest/gtest.h>
#include <squish.h>
#include <stb/stb_image.h>

#include <cstring>
#include <fstream>
#include <memory>
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/test_support.h"
#include "formats/image/dds_reader.h"
#include "formats/image/image_test_util.h"

namespace lx::image {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json expected(const fs::path& root) {
  std::ifstream in(root / "dds" / "EXPECTED_dds.json");
  return json::parse(in);
}

// decode_png refuses anything but PNG; the one GIF reference is read with
// stb directly.
Image load_gif(const std::vector<uint8_t>& bytes) {
  int w = 0, h = 0, c = 0;
  unsigned char* p = stbi_load_from_memory(bytes.data(), static_cast<int>(bytes.size()), &w, &h, &c, 4);
  if (!p) throw FormatError(stbi_failure_reason());
  Image img(static_cast<uint32_t>(w), static_cast<uint32_t>(h));
  std::memcpy(img.pixels.data(), p, img.pixels.size());
  stbi_image_free(p);
  return img;
}

uint32_t hex(const json& j) { return static_cast<uint32_t>(std::stoul(j.get<std::string>(), nullptr, 16)); }

TEST(DdsRealdata, HeadersMatchExpected) {
  LX_REQUIRE_REALDATA(root);
  json all = expected(root);
  ASSERT_GE(all.size(), 20u);
  for (auto& [rel, e] : all.items()) {
    SCOPED_TRACE(rel);
    std::vector<uint8_t> bytes = test::read_bytes(root / "dds" / rel);
    EXPECT_EQ(bytes.size(), e["size"].get<size_t>());
    DdsHeader h = read_dds_header(bytes);
    const json& x = e["header"];
    EXPECT_EQ(h.width, x["width"].get<uint32_t>());
    EXPECT_EQ(h.height, x["height"].get<uint32_t>());
    EXPECT_EQ(h.flags, hex(x["flags"]));
    EXPECT_EQ(h.mip_map_count, x["mipmapcount"].get<uint32_t>());
    EXPECT_EQ(h.pf.flags, hex(x["pf_flags"]));
    if (x["fourcc"].is_null())
      EXPECT_EQ(h.pf.fourcc, 0u);
    else
      EXPECT_EQ(fourcc_name(h.pf.fourcc), x["fourcc"].get<std::string>());
    EXPECT_EQ(h.pf.rgb_bit_count, x["rgb_bitcount"].get<uint32_t>());
    for (int i = 0; i < 4; ++i) EXPECT_EQ(h.pf.masks[i], hex(x["masks"][i])) << "mask " << i;
    EXPECT_EQ(h.caps, hex(x["caps1"]));
    EXPECT_EQ(h.caps2, hex(x["caps2"]));
    if (x.contains("dxgi_format")) {
      ASSERT_TRUE(h.dx10.has_value());
      EXPECT_EQ(h.dx10->dxgi_format, x["dxgi_format"].get<uint32_t>());
    } else {
      EXPECT_FALSE(h.dx10.has_value());
    }
    if (x.contains("reserved1_tag")) {
      EXPECT_EQ(h.reserved1_tag(), x["reserved1_tag"].get<std::string>());
    }
  }
}

// The reference comparison. palette.dds's reference is a GIF: stb_image
// zeroes the colour of transparent GIF pixels where the DDS palette keeps
// white, so RGB is compared where alpha is not 0, alpha everywhere.
TEST(DdsRealdata, EveryDdsDecodesToItsReference) {
  LX_REQUIRE_REALDATA(root);
  json all = expected(root);
  int compared = 0;
  for (auto& [rel, e] : all.items()) {
    SCOPED_TRACE(rel);
    fs::path path = root / "dds" / rel;
    std::vector<uint8_t> bytes = test::read_bytes(path);
    if (e["header"]["fourcc"] == "DX10") {
      // Refused on purpose (DX10 is never used by Morrowind): the refusal
      // must say why.
      try {
        read_dds(bytes);
        ADD_FAILURE() << "DX10 file was read";
      } catch (const FormatError& err) {
        EXPECT_NE(err.message().find("DX10"), std::string::npos);
        EXPECT_NE(err.message().find("28"), std::string::npos);
      }
      continue;
    }
    std::vector<std::string> warnings;
    MipChain chain = read_dds(bytes, &warnings);
    DdsFile f = parse_dds(bytes);
    uint32_t want_levels = std::min(std::max(1u, f.header.mip_map_count),
                                    full_chain_length(f.header.width, f.header.height));
    if (rel != "pillow/palette.dds") {  // every other file is complete
      EXPECT_EQ(chain.size(), want_levels);
    }
    for (size_t i = 0; i < chain.size(); ++i) {
      EXPECT_EQ(chain.levels[i].width, mip_size(f.header.width, static_cast<uint32_t>(i)));
      EXPECT_EQ(chain.levels[i].height, mip_size(f.header.height, static_cast<uint32_t>(i)));
    }
    if (!e.contains("reference")) continue;
    fs::path ref_path = path.parent_path() / e["reference"]["file"].get<std::string>();
    Image got = chain.top();
    if (ref_path.extension() == ".gif") {
      Image ref = load_gif(test::read_bytes(ref_path));
      ASSERT_EQ(got.width, ref.width);
      ASSERT_EQ(got.height, ref.height);
      size_t transparent = 0;
      for (size_t i = 0; i < got.pixels.size(); i += 4) {
        ASSERT_EQ(got.pixels[i + 3], ref.pixels[i + 3]) << "alpha of pixel " << i / 4;
        if (ref.pixels[i + 3] == 0) {
          ++transparent;
          continue;
        }
        for (int k = 0; k < 3; ++k) ASSERT_EQ(got.pixels[i + k], ref.pixels[i + k]) << "pixel " << i / 4;
      }
      EXPECT_GT(transparent, 0u);
      ++compared;
      continue;
    }
    Image ref = test::load_png(ref_path);
    test::Diff d = test::compare(got, ref);
    const int tolerance = f.layout.compressed() ? 1 : 0;
    EXPECT_LE(d.max, tolerance) << d.channels_differing << " channels differ";
    ++compared;
  }
  EXPECT_GE(compared, 22);
}

TEST(DdsRealdata, Dxt5ColourBlockIgnoresEndpointOrder) {
  LX_REQUIRE_REALDATA(root);
  std::vector<uint8_t> bytes = test::read_bytes(root / "dds/pillow/dxt5-colorblock-alpha-issue-4142.dds");
  Image img = read_dds(bytes).top();
  for (uint32_t x : {0u, 1u})
    for (int c = 0; c < 3; ++c) EXPECT_NE(img.at(x, 0)[c], 0) << "pixel (" << x << ",0) channel " << c;
}

// Real blocks at every level of every DXT file, against libsquish.
TEST(DdsRealdata, EveryDxtLevelMatchesSquish) {
  LX_REQUIRE_REALDATA(root);
  int levels = 0;
  for (auto& entry : fs::recursive_directory_iterator(root / "dds")) {
    if (entry.path().extension() != ".dds") continue;
    std::vector<uint8_t> bytes = test::read_bytes(entry.path());
    DdsFile f;
    try {
      f = parse_dds(bytes);
    } catch (const Error&) {
      continue;  // DX10: covered above
    }
    if (!f.layout.compressed()) continue;
    int flag = f.layout.block == BlockFormat::Dxt1 ? squish::kDxt1
               : f.layout.block == BlockFormat::Dxt3 ? squish::kDxt3
                                                     : squish::kDxt5;
    for (const DdsLevel& lv : f.faces[0].levels) {
      Image ours = decode_level(f, lv);
      Image theirs(lv.width, lv.height);
      squish::DecompressImage(theirs.pixels.data(), static_cast<int>(lv.width), static_cast<int>(lv.height),
                              lv.data.data(), flag);
      EXPECT_LE(test::compare(ours, theirs).max, 1) << entry.path() << " level " << lv.width << "x" << lv.height;
      ++levels;
    }
  }
  EXPECT_GT(levels, 60);
}

TEST(DdsRealdata, KnownOddities) {
  LX_REQUIRE_REALDATA(root);
  auto warnings_of = [&](const char* rel) { return parse_dds(test::read_bytes(root / "dds" / rel)).warnings; };
  auto has = [](const std::vector<std::string>& w, std::string_view s) {
    for (const auto& x : w)
      if (x.find(s) != std::string::npos) return true;
    return false;
  };
  // Declares 8 levels, holds 1.
  auto p = warnings_of("pillow/palette.dds");
  EXPECT_TRUE(has(p, "keeping 1 of 8 levels"));
  // A stray bit count beside a FourCC.
  EXPECT_TRUE(has(warnings_of("tool_made/blender_niftools_bump_dxt5.dds"), "dwRGBBitCount 8"));
  // An 8-bit luminance mask of 0xFF000000.
  EXPECT_TRUE(has(warnings_of("pillow/uncompressed_l.dds"), "luminance mask 0xFF000000"));
  // 240 bytes past a 4x4 DXT5.
  EXPECT_TRUE(has(warnings_of("pillow/dxt5-colorblock-alpha-issue-4142.dds"), "240 bytes after"));
  EXPECT_TRUE(warnings_of("tool_made/omwtemplate_land_default_gimp_dxt1_1024.dds").empty());
  DdsFile f = parse_dds(test::read_bytes(root / "dds/tool_made/omwtemplate_land_default_gimp_dxt1_1024.dds"));
  EXPECT_EQ(f.layout.name, "DXT1");
  EXPECT_EQ(f.gl_format(), 0x83F1u);
  EXPECT_EQ(f.block_size(), 8u);
  EXPECT_EQ(f.level_count(), 11u);
  EXPECT_EQ(f.faces[0].levels[10].data.size(), 8u);
}

// Cut every file at up to 200 offsets (every level boundary and its
// neighbours, then evenly spread), ending where its buffer ends so that
// ASan sees any read past the end. Each cut gives an lx::Error or a
// chain of complete levels, inside the cut, no longer than the whole
// file's.
TEST(DdsRealdata, TruncationSweep) {
  LX_REQUIRE_REALDATA(root);
  int files = 0;
  for (auto& entry : fs::recursive_directory_iterator(root / "dds")) {
    if (entry.path().extension() != ".dds") continue;
    SCOPED_TRACE(entry.path().string());
    std::vector<uint8_t> whole = test::read_bytes(entry.path());
    size_t full_levels = 0;
    std::set<size_t> cuts;
    try {
      DdsFile f = parse_dds(whole);
      full_levels = f.level_count();
      for (const DdsLevel& lv : f.faces[0].levels)
        for (size_t d : {size_t{0}, size_t{1}, lv.data.size() - 1, lv.data.size(), lv.data.size() + 1})
          cuts.insert(std::min(whole.size() - 1, static_cast<size_t>(lv.offset) + d));
    } catch (const Error&) {
      full_levels = 0;  // DX10: every cut must fail too
    }
    for (size_t c : {0, 1, 3, 4, 76, 80, 127, 128}) cuts.insert(std::min(c, whole.size() - 1));
    for (size_t i = 0; cuts.size() < 200 && i < 400; ++i) cuts.insert(whole.size() * i / 400);
    int errors = 0, shorter = 0;
    // Each cut is copied to the end of one buffer, so that its last byte is
    // the allocation's last byte and one byte further is outside it.
    std::vector<uint8_t> buffer(whole.size());
    for (size_t cut : cuts) {
      uint8_t* start = buffer.data() + buffer.size() - cut;
      std::memcpy(start, whole.data(), cut);
      Bytes b(start, cut);
      try {
        DdsFile f = parse_dds(b);
        ASSERT_LE(f.level_count(), full_levels) << "cut " << cut;
        if (f.level_count() < full_levels) ++shorter;
        for (const DdsLevel& lv : f.faces[0].levels) ASSERT_LE(lv.offset + lv.data.size(), cut);
        // The last kept level ends nearest the cut, where a decoder reading
        // too far would run off the buffer (decoding the others again at
        // every cut would only repeat EveryDdsDecodesToItsReference).
        decode_level(f, f.faces[0].levels.back());
      } catch (const Error&) {
        ++errors;
      }
    }
    EXPECT_GT(errors, 0);
    if (full_levels > 1) {
      EXPECT_GT(shorter, 0);
    }
    ++files;
  }
  EXPECT_GE(files, 25);
}

}  // namespace
}  // namespace lx::image
