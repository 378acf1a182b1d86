#include "tes3/textures.h"

#include <fmt/format.h>

#include <cstring>
#include <iterator>

#include "core/error.h"
#include "core/strings.h"
#include "formats/image/dds_header.h"
#include "formats/image/dds_pixel_format.h"
#include "formats/image/image.h"
#include "formats/image/image_file.h"
#include "vfs/vfs.h"

namespace lx::tes3 {

scene::TextureFormat format_from_name(std::string_view path) {
  std::string p = to_lower(path);
  if (p.ends_with(".dds")) return scene::TextureFormat::Dds;
  if (p.ends_with(".tga")) return scene::TextureFormat::Tga;
  if (p.ends_with(".bmp")) return scene::TextureFormat::Bmp;
  if (p.ends_with(".png")) return scene::TextureFormat::Png;
  return scene::TextureFormat::Unknown;
}

namespace {

std::optional<scene::PixelFormat> block_format(uint32_t fourcc) {
  using namespace image::dds;
  if (fourcc == kDxt1) return scene::PixelFormat::BC1;
  if (fourcc == kDxt2 || fourcc == kDxt3) return scene::PixelFormat::BC2;
  if (fourcc == kDxt4 || fourcc == kDxt5) return scene::PixelFormat::BC3;
  return std::nullopt;
}

std::vector<uint8_t> read_rest(std::istream& in, std::vector<uint8_t> head) {
  head.insert(head.end(), std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return head;
}

scene::TextureData rgba_levels(const image::MipChain& chain) {
  scene::TextureData out;
  out.format = scene::PixelFormat::RGBA8;
  for (const image::Image& im : chain.levels) out.levels.push_back({im.width, im.height, im.pixels});
  return out;
}

}  // namespace

scene::TextureData decode_texture(const scene::TextureHandle& handle, bool keep_compressed) {
  return with_file(handle.name, [&]() -> scene::TextureData {
    if (!handle.acquire) throw IoError("texture has no source");
    std::unique_ptr<std::istream> in = handle.acquire();
    if (!in || !*in) throw IoError("cannot open texture");
    std::vector<uint8_t> head(image::dds::kDataOffset);
    in->read(reinterpret_cast<char*>(head.data()), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<size_t>(in->gcount()));

    bool is_dds = head.size() >= 4 && std::memcmp(head.data(), "DDS ", 4) == 0;
    if (is_dds && keep_compressed && head.size() == image::dds::kDataOffset) {
      image::DdsHeader h = image::read_dds_header(head);
      auto fmt = block_format(h.pf.fourcc);
      bool cube = h.caps2 & image::dds::kCaps2Cubemap;
      if (fmt && !h.dx10 && !cube && (h.pf.flags & image::dds::kFourCC)) {
        image::check_dimensions(h.width, h.height, "DDS");
        std::vector<std::string> warnings;
        image::DdsLayout layout = image::classify_pixel_format(h, warnings);
        scene::TextureData out;
        out.format = *fmt;
        uint32_t declared = std::max<uint32_t>(1, h.mip_map_count);
        declared = std::min(declared, image::full_chain_length(h.width, h.height));
        for (uint32_t level = 0; level < declared; ++level) {
          uint32_t w = image::mip_size(h.width, level), hh = image::mip_size(h.height, level);
          uint64_t size = layout.level_size(w, hh);
          scene::TextureLevel lv{w, hh, std::vector<uint8_t>(size)};
          in->read(reinterpret_cast<char*>(lv.bytes.data()), static_cast<std::streamsize>(size));
          if (static_cast<uint64_t>(in->gcount()) != size) break;  // keep the complete levels
          out.levels.push_back(std::move(lv));
        }
        if (out.levels.empty())
          throw FormatError(fmt::format("needs {} bytes for the first level", layout.level_size(h.width, h.height)),
                            image::dds::kDataOffset);
        return out;
      }
    }
    std::vector<uint8_t> bytes = read_rest(*in, std::move(head));
    image::LoadedImage img = image::load_image(bytes, handle.name);
    return rgba_levels(img.chain);
  });
}

scene::TextureDecoder texture_decoder() { return decode_texture; }

scene::TextureHandle vfs_texture(const vfs::Vfs& vfs, const std::string& path) {
  scene::TextureHandle h;
  h.name = path;
  h.format = format_from_name(path);
  const vfs::Vfs* v = &vfs;
  h.acquire = [v, path]() -> std::unique_ptr<std::istream> {
    try {
      return v->open(path);
    } catch (const Error&) {
      return nullptr;
    }
  };
  return h;
}

}  // namespace lx::tes3
