#include "formats/image/dds_reader.h"

#include <algorithm>

#include <fmt/format.h>

#include "core/error.h"
#include "formats/image/dds_uncompressed.h"
#include "formats/image/dxt.h"

namespace lx::image {
namespace {

void check_header_dimensions(const DdsHeader& h) {
  if (h.width == 0) throw FormatError("dwWidth is 0: expected at least 1", dds::kOffWidth);
  if (h.height == 0) throw FormatError("dwHeight is 0: expected at least 1", dds::kOffHeight);
  if (h.width > kMaxDimension)
    throw RefusedError(fmt::format("dwWidth {} is above the {} limit", h.width, kMaxDimension), dds::kOffWidth);
  if (h.height > kMaxDimension)
    throw RefusedError(fmt::format("dwHeight {} is above the {} limit", h.height, kMaxDimension), dds::kOffHeight);
}

std::vector<uint32_t> face_list(const DdsHeader& h, std::vector<std::string>& warnings) {
  if (!(h.caps2 & dds::kCaps2Cubemap)) return {0};
  std::vector<uint32_t> faces;
  for (uint32_t f = 0; f < 6; ++f)
    if (h.caps2 & (0x400u << f)) faces.push_back(f);
  if (faces.empty())
    throw FormatError(fmt::format("dwCaps2 0x{:X} marks a cube map but names none of its faces (0x400-0x8000)", h.caps2),
                      dds::kOffCaps2);
  if (faces.size() < 6) warnings.push_back(fmt::format("cube map holds {} of its 6 faces", faces.size()));
  return faces;
}

}  // namespace

const char* cube_face_name(uint32_t face) {
  static const char* const names[6] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};
  return face < 6 ? names[face] : "?";
}

uint32_t DdsFile::gl_format() const { return layout.compressed() ? gl_compressed_format(layout.block) : 0; }

size_t DdsFile::block_size() const { return layout.compressed() ? block_bytes(layout.block) : 0; }

DdsFile parse_dds(Bytes bytes) {
  DdsFile f;
  f.header = read_dds_header(bytes);
  const DdsHeader& h = f.header;
  check_header_dimensions(h);
  if (h.depth > 1 && ((h.caps2 & dds::kCaps2Volume) || (h.flags & dds::kDepth)))
    throw FormatError(fmt::format("volume texture (depth {}): only 2D textures and cube maps are supported", h.depth),
                      dds::kOffDepth);
  if ((h.flags & (dds::kWidth | dds::kHeight)) != (dds::kWidth | dds::kHeight))
    f.warnings.push_back(fmt::format("dwFlags 0x{:X} lacks WIDTH or HEIGHT; using the fields anyway", h.flags));
  f.layout = classify_pixel_format(h, f.warnings);

  const uint32_t full = full_chain_length(h.width, h.height);
  f.declared_levels = h.mip_map_count > 1 ? h.mip_map_count : 1;
  uint32_t wanted = f.declared_levels;
  if (wanted > full) {
    f.warnings.push_back(fmt::format("dwMipMapCount {} is more than the {} levels of a {}x{} chain; reading {}",
                                     h.mip_map_count, full, h.width, h.height, full));
    wanted = full;
  }

  f.cubemap = (h.caps2 & dds::kCaps2Cubemap) != 0;
  std::vector<uint32_t> face_ids = face_list(h, f.warnings);

  ByteReader r(bytes);
  r.seek(h.data_offset());
  if (f.layout.encoding == DdsEncoding::Palette8) f.palette = r.bytes(r.require_count(256, 4, "P8 palette") * 4);

  // Levels are checked against what remains before any is kept, so a
  // header that claims more than the file holds costs nothing.
  bool truncated = false;
  uint32_t kept = wanted;
  for (uint32_t id : face_ids) {
    DdsFace face;
    face.face = id;
    for (uint32_t i = 0; i < wanted && !truncated; ++i) {
      DdsLevel lv;
      lv.width = mip_size(h.width, i);
      lv.height = mip_size(h.height, i);
      lv.offset = r.file_offset();
      uint64_t size = f.layout.level_size(lv.width, lv.height);
      if (size > r.remaining()) {
        std::string where = f.cubemap ? fmt::format("cube face {} level {}", cube_face_name(id), i)
                                      : fmt::format("level {}", i);
        std::string level = fmt::format("{} ({}x{} {})", where, lv.width, lv.height, f.layout.name);
        std::string need = fmt::format("needs {} bytes, {} remain", size, r.remaining());
        if (i == 0) throw FormatError(level + " " + need, lv.offset);
        f.warnings.push_back(fmt::format("file is short: {} at {} {}; keeping {} of {} levels", level,
                                         hex_offset(lv.offset), need, i, f.declared_levels));
        truncated = true;
        kept = i;
        break;
      }
      lv.data = r.bytes(static_cast<size_t>(size));
      face.levels.push_back(lv);
    }
    if (face.levels.empty())
      throw FormatError(fmt::format("cube face {} is missing: the file ends before it", cube_face_name(id)),
                        r.file_offset());
    f.faces.push_back(std::move(face));
  }
  // A cube map's faces must agree on their chain, so a short last face
  // shortens them all.
  for (DdsFace& face : f.faces)
    if (face.levels.size() > kept) face.levels.resize(kept);
  if (!truncated && !r.at_end())
    f.warnings.push_back(fmt::format("{} bytes after the last level at {} ignored", r.remaining(),
                                     hex_offset(r.file_offset())));
  return f;
}

Image decode_level(const DdsFile& file, const DdsLevel& level) {
  return with_context(fmt::format("level {}x{}", level.width, level.height), level.offset, [&] {
    switch (file.layout.encoding) {
      case DdsEncoding::Block: return decode_blocks(file.layout.block, level.data, level.width, level.height);
      case DdsEncoding::Masked: return decode_masked(file.layout, level.data, level.width, level.height);
      case DdsEncoding::Palette8: return decode_palette8(file.palette, level.data, level.width, level.height);
    }
    throw FormatError("unknown encoding");
  });
}

MipChain decode_face(const DdsFile& file, size_t face_index) {
  MipChain chain;
  for (const DdsLevel& lv : file.faces.at(face_index).levels) chain.levels.push_back(decode_level(file, lv));
  return chain;
}

MipChain read_dds(Bytes bytes, std::vector<std::string>* warnings) {
  DdsFile f = parse_dds(bytes);
  if (f.cubemap)
    throw RefusedError(fmt::format("cube map ({} faces): this reads 2D textures only; cube maps need the "
                                   "per-face reader",
                                   f.faces.size()),
                       dds::kOffCaps2);
  if (warnings) warnings->insert(warnings->end(), f.warnings.begin(), f.warnings.end());
  return decode_face(f, 0);
}

std::vector<MipChain> read_dds_faces(Bytes bytes, std::vector<std::string>* warnings) {
  DdsFile f = parse_dds(bytes);
  if (warnings) warnings->insert(warnings->end(), f.warnings.begin(), f.warnings.end());
  std::vector<MipChain> out;
  for (size_t i = 0; i < f.faces.size(); ++i) out.push_back(decode_face(f, i));
  return out;
}

}  // namespace lx::image
