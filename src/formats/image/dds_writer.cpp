#include "formats/image/dds_writer.h"

#include <squish.h>

#include <fmt/format.h>

#include "core/byte_writer.h"
#include "core/error.h"
#include "core/strings.h"
#include "formats/image/dds_header.h"
#include "formats/image/dxt.h"
#include "formats/image/mipmap.h"

namespace lx::image {
namespace {

int squish_flags(const DdsWriteOptions& o) {
  int f = o.format == DdsWriteFormat::Dxt1 ? squish::kDxt1 : squish::kDxt5;
  switch (o.quality) {
    case DxtQuality::Fast: f |= squish::kColourRangeFit; break;
    case DxtQuality::Normal: f |= squish::kColourClusterFit; break;
    case DxtQuality::Best: f |= squish::kColourIterativeClusterFit; break;
  }
  return f;
}

void check_chain(const MipChain& chain) {
  if (chain.empty()) throw Error("DDS writer: the mip chain is empty");
  const Image& top = chain.top();
  check_dimensions(top.width, top.height, "DDS writer");
  if (chain.size() > full_chain_length(top.width, top.height))
    throw Error(fmt::format("DDS writer: {} levels is more than a {}x{} chain has", chain.size(), top.width,
                            top.height));
  for (uint32_t i = 0; i < chain.size(); ++i) {
    const Image& lv = chain.levels[i];
    uint32_t w = mip_size(top.width, i), h = mip_size(top.height, i);
    if (lv.width != w || lv.height != h || lv.pixels.size() != static_cast<size_t>(w) * h * 4)
      throw Error(fmt::format("DDS writer: level {} is {}x{}, expected {}x{}", i, lv.width, lv.height, w, h));
  }
}

}  // namespace

std::vector<uint8_t> write_dds(const MipChain& chain, const DdsWriteOptions& o) {
  check_chain(chain);
  const Image& top = chain.top();
  const bool compressed = o.format != DdsWriteFormat::Bgra8;
  const BlockFormat bf = o.format == DdsWriteFormat::Dxt1 ? BlockFormat::Dxt1 : BlockFormat::Dxt5;
  const uint32_t levels = static_cast<uint32_t>(chain.size());

  size_t total = dds::kDataOffset;
  for (const Image& lv : chain.levels)
    total += compressed ? compressed_size(bf, lv.width, lv.height) : lv.pixels.size();
  std::vector<uint8_t> out;
  out.reserve(total);
  ByteWriter w(out);
  w.u32(dds::kMagic);
  w.u32(dds::kHeaderSize);
  uint32_t flags = dds::kCaps | dds::kHeight | dds::kWidth | dds::kPixelFormat |
                   (compressed ? dds::kLinearSize : dds::kPitch) | (levels > 1 ? dds::kMipMapCount : 0);
  w.u32(flags);
  w.u32(top.height);
  w.u32(top.width);
  w.u32(compressed ? static_cast<uint32_t>(compressed_size(bf, top.width, top.height)) : top.width * 4);
  w.u32(0);  // depth
  w.u32(levels);
  w.fixed("LXENGINE", 44);  // reserved1: the writer's tag, as other tools do
  w.u32(dds::kPixelFormatSize);
  if (compressed) {
    w.u32(dds::kFourCC);
    w.u32(bf == BlockFormat::Dxt1 ? dds::kDxt1 : dds::kDxt5);
    w.zeros(20);  // bit count and masks
  } else {
    w.u32(dds::kRgb | dds::kAlphaPixels);
    w.u32(0);
    w.u32(32);
    w.u32(0x00FF0000);
    w.u32(0x0000FF00);
    w.u32(0x000000FF);
    w.u32(0xFF000000);
  }
  w.u32(dds::kCapsTexture | (levels > 1 ? dds::kCapsComplex | dds::kCapsMipMap : 0));
  w.zeros(16);  // caps2, caps3, caps4, reserved2

  for (const Image& lv : chain.levels) {
    size_t at = out.size();
    if (compressed) {
      const int flags_sq = squish_flags(o);
      out.resize(at + static_cast<size_t>(squish::GetStorageRequirements(lv.width, lv.height, flags_sq)));
      squish::CompressImage(lv.pixels.data(), static_cast<int>(lv.width), static_cast<int>(lv.height),
                            out.data() + at, flags_sq);
    } else {
      out.resize(at + lv.pixels.size());
      uint8_t* d = out.data() + at;
      for (size_t i = 0; i < lv.pixels.size(); i += 4) {
        d[i] = lv.pixels[i + 2];
        d[i + 1] = lv.pixels[i + 1];
        d[i + 2] = lv.pixels[i];
        d[i + 3] = lv.pixels[i + 3];
      }
    }
  }
  return out;
}

std::vector<uint8_t> write_dds(const Image& image, const DdsWriteOptions& o, bool mips) {
  if (mips) return write_dds(generate_mips(image), o);
  MipChain one;
  one.levels.push_back(image);
  return write_dds(one, o);
}

std::optional<DdsWriteFormat> parse_dds_write_format(std::string_view s) {
  if (iequals(s, "dxt1")) return DdsWriteFormat::Dxt1;
  if (iequals(s, "dxt5")) return DdsWriteFormat::Dxt5;
  if (iequals(s, "rgba") || iequals(s, "bgra8")) return DdsWriteFormat::Bgra8;
  return std::nullopt;
}

std::optional<DxtQuality> parse_dxt_quality(std::string_view s) {
  if (iequals(s, "fast")) return DxtQuality::Fast;
  if (iequals(s, "normal")) return DxtQuality::Normal;
  if (iequals(s, "best")) return DxtQuality::Best;
  return std::nullopt;
}

}  // namespace lx::image
