#include "formats/image/dds_header.h"

#include <cstring>

#include <fmt/format.h>

#include "core/error.h"

namespace lx::image {

std::string DdsHeader::reserved1_tag() const {
  char raw[44];
  std::memcpy(raw, reserved1.data(), sizeof raw);
  std::string tag;
  for (char ch : raw)
    if (ch != '\0' && tag.size() < 8) tag.push_back(ch);
  return tag;
}

std::string fourcc_name(uint32_t fourcc) {
  std::string s;
  for (int i = 0; i < 4; ++i) {
    char c = static_cast<char>((fourcc >> (8 * i)) & 0xFF);
    if (c < 0x20 || c > 0x7E) return fmt::format("0x{:08X}", fourcc);
    s.push_back(c);
  }
  return s;
}

DdsHeader read_dds_header(Bytes bytes) {
  ByteReader r(bytes);
  r.require(dds::kDataOffset, "DDS header");
  uint32_t magic = r.u32();
  if (magic != dds::kMagic)
    throw FormatError(fmt::format("DDS magic: expected \"DDS \" (0x{:08X}), found 0x{:08X}", dds::kMagic, magic), 0);
  DdsHeader h;
  h.size = r.u32();
  if (h.size != dds::kHeaderSize)
    throw FormatError(fmt::format("DDS header size (dwSize): expected {}, found {}", dds::kHeaderSize, h.size),
                      dds::kOffSize);
  h.flags = r.u32();
  h.height = r.u32();
  h.width = r.u32();
  h.pitch_or_linear_size = r.u32();
  h.depth = r.u32();
  h.mip_map_count = r.u32();
  for (uint32_t& v : h.reserved1) v = r.u32();
  h.pf.size = r.u32();
  if (h.pf.size != dds::kPixelFormatSize)
    throw FormatError(fmt::format("DDS pixel format size (ddspf.dwSize): expected {}, found {}",
                                  dds::kPixelFormatSize, h.pf.size),
                      dds::kOffPfSize);
  h.pf.flags = r.u32();
  h.pf.fourcc = r.u32();
  h.pf.rgb_bit_count = r.u32();
  for (uint32_t& m : h.pf.masks) m = r.u32();
  h.caps = r.u32();
  h.caps2 = r.u32();
  h.caps3 = r.u32();
  h.caps4 = r.u32();
  h.reserved2 = r.u32();
  if ((h.pf.flags & dds::kFourCC) && h.pf.fourcc == dds::kDx10) {
    r.require(dds::kDx10Size, "DX10 extension header");
    DdsDx10Header x;
    x.dxgi_format = r.u32();
    x.resource_dimension = r.u32();
    x.misc_flag = r.u32();
    x.array_size = r.u32();
    x.misc_flags2 = r.u32();
    h.dx10 = x;
  }
  return h;
}

}  // namespace lx::image
