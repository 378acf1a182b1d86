// lx info for textures. A DDS is summarised from its header and level
// layout without decoding; TGA, BMP and PNG are decoded, so that a bad file
// is reported as one.
#include <fmt/format.h>

#include "core/error.h"
#include "core/strings.h"
#include "formats/image/dds_reader.h"
#include "formats/image/image_file.h"
#include "lx/info.h"

namespace lx::cli {
namespace {

using namespace lx::image;

nlohmann::json dds_info(Bytes bytes) {
  DdsHeader h = read_dds_header(bytes);
  if (h.dx10) {
    // Described, though not readable: say what it is rather than fail.
    return {{"format", "dds"},
            {"width", h.width},
            {"height", h.height},
            {"mips", std::max(1u, h.mip_map_count)},
            {"pixel_format", "DX10"},
            {"dxgi_format", h.dx10->dxgi_format},
            {"cubemap", (h.caps2 & dds::kCaps2Cubemap) != 0},
            {"supported", false}};
  }
  DdsFile f = parse_dds(bytes);
  nlohmann::json j = {{"format", "dds"},
                      {"width", f.width()},
                      {"height", f.height()},
                      {"mips", f.level_count()},
                      {"declared_mips", f.declared_levels},
                      {"pixel_format", f.layout.name},
                      {"compressed", f.layout.compressed()},
                      {"cubemap", f.cubemap},
                      {"faces", f.faces.size()},
                      {"supported", true}};
  if (f.layout.compressed()) {
    j["gl_format"] = fmt::format("0x{:04X}", f.gl_format());
    j["block_size"] = f.block_size();
  }
  if (std::string tag = h.reserved1_tag(); !tag.empty()) j["writer_tag"] = printable(tag);
  if (!f.warnings.empty()) j["warnings"] = f.warnings;
  return j;
}

}  // namespace

nlohmann::json info_image(Bytes bytes, const std::string& name, std::string_view format) {
  return with_file(name, [&]() -> nlohmann::json {
    if (format == "dds") return dds_info(bytes);
    LoadedImage li = load_image(bytes, name);
    const Image& top = li.chain.top();
    return {{"format", image_format_name(li.format)},
            {"width", top.width},
            {"height", top.height},
            {"mips", 1},
            {"pixel_format", li.pixel_format},
            {"cubemap", false},
            {"has_alpha", top.has_alpha()}};
  });
}

}  // namespace lx::cli
