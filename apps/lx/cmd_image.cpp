// lx image convert IN OUT [--mip N] [--format dxt1|dxt5|rgba]
//                          [--quality fast|normal|best] [--mips] [--json]
//
// IN's format comes from its bytes, OUT's from its extension. DDS output is
// one level unless --mips asks for a full gamma-correct chain; without
// --format it keeps a DXT input's block format (DXT3 becomes DXT5), an
// uncompressed DDS stays uncompressed, and other inputs become DXT5 when
// they have alpha, DXT1 otherwise.
#include <fmt/format.h>

#include "core/error.h"
#include "core/mapped_file.h"
#include "formats/image/dds_writer.h"
#include "formats/image/image_file.h"
#include "formats/image/raster_writer.h"
#include "lx/cli.h"

namespace lx::cli {
namespace {

using namespace lx::image;

struct ConvertArgs {
  std::string in, out;
  uint32_t mip = 0;
  std::string format, quality;
  bool mips = false;
  bool json = false;
};

DdsWriteFormat default_dds_format(const LoadedImage& li, const Image& src) {
  if (li.format == ImageFileFormat::Dds) {
    if (li.pixel_format == "DXT1") return DdsWriteFormat::Dxt1;
    if (li.pixel_format.rfind("DXT", 0) == 0) return DdsWriteFormat::Dxt5;
    return DdsWriteFormat::Bgra8;
  }
  return src.has_alpha() ? DdsWriteFormat::Dxt5 : DdsWriteFormat::Dxt1;
}

const char* dds_format_name(DdsWriteFormat f) {
  switch (f) {
    case DdsWriteFormat::Dxt1: return "DXT1";
    case DdsWriteFormat::Dxt5: return "DXT5";
    case DdsWriteFormat::Bgra8: return "BGRA8";
  }
  return "?";
}

void convert(Context& ctx, const ConvertArgs& a) {
  std::optional<ImageFileFormat> out_format = format_from_extension(a.out);
  if (!out_format)
    throw Error(fmt::format("{}: unknown output extension: expected .dds, .png, .tga or .bmp", a.out));
  const bool dds_out = *out_format == ImageFileFormat::Dds;
  if (!dds_out && (!a.format.empty() || !a.quality.empty() || a.mips))
    throw Error(fmt::format("{}: --format, --quality and --mips apply to .dds output only", a.out));

  MappedFile in = MappedFile::open(a.in);
  LoadedImage li = load_image(in.bytes(), a.in);
  for (const std::string& w : li.warnings) ctx.warn(a.in + ": " + w);
  if (a.mip >= li.chain.size())
    throw Error(fmt::format("{}: --mip {}: the file has {} level{} (0 to {})", a.in, a.mip, li.chain.size(),
                            li.chain.size() == 1 ? "" : "s", li.chain.size() - 1));
  const Image& src = li.chain.levels[a.mip];

  std::vector<uint8_t> bytes;
  std::string pixel_format;
  size_t levels = 1;
  if (dds_out) {
    DdsWriteOptions o;
    o.format = a.format.empty() ? default_dds_format(li, src) : *parse_dds_write_format(a.format);
    if (!a.quality.empty()) o.quality = *parse_dxt_quality(a.quality);
    if (a.mips) levels = full_chain_length(src.width, src.height);
    bytes = write_dds(src, o, a.mips);
    pixel_format = dds_format_name(o.format);
  } else {
    RasterFormat rf = *out_format == ImageFileFormat::Png ? RasterFormat::Png
                      : *out_format == ImageFileFormat::Tga ? RasterFormat::Tga
                                                            : RasterFormat::Bmp;
    bytes = encode_raster(rf, src);
    pixel_format = "RGBA8";
  }
  write_file(a.out, bytes);

  if (a.json) {
    ctx.print_json({{"input", a.in},
                    {"input_format", image_format_name(li.format)},
                    {"input_pixel_format", li.pixel_format},
                    {"input_mip", a.mip},
                    {"output", a.out},
                    {"format", image_format_name(*out_format)},
                    {"pixel_format", pixel_format},
                    {"width", src.width},
                    {"height", src.height},
                    {"mips", levels},
                    {"bytes", bytes.size()},
                    {"warnings", li.warnings}});
    return;
  }
  ctx.out << fmt::format("{} -> {}: {}x{} {}, {} level{}, {} bytes\n", a.in, a.out, src.width, src.height,
                         pixel_format, levels, levels == 1 ? "" : "s", bytes.size());
}

}  // namespace

void add_image(CLI::App& app, Context& ctx) {
  auto* image = app.add_subcommand("image", "Textures: DDS, TGA, BMP and PNG");
  image->require_subcommand(1);

  auto a = std::make_shared<ConvertArgs>();
  auto* conv = image->add_subcommand(
      "convert", "Convert between DDS, TGA, BMP and PNG (IN's format from its bytes, OUT's from its extension)");
  conv->add_option("IN", a->in, "Input texture")->required();
  conv->add_option("OUT", a->out, "Output file: .dds, .png, .tga or .bmp")->required();
  conv->add_option("--mip", a->mip, "Which level of IN to convert (default 0, the largest)");
  conv->add_option("--format", a->format, "DDS output: dxt1, dxt5 or rgba (uncompressed BGRA8)")
      ->check(CLI::IsMember({"dxt1", "dxt5", "rgba"}, CLI::ignore_case));
  conv->add_option("--quality", a->quality, "DXT compression: fast, normal (default) or best")
      ->check(CLI::IsMember({"fast", "normal", "best"}, CLI::ignore_case));
  conv->add_flag("--mips", a->mips, "DDS output: write a full mip chain (gamma-correct box filter)");
  conv->add_flag("--json", a->json, "Machine-readable output");
  conv->callback([&ctx, a] { convert(ctx, *a); });
}

}  // namespace lx::cli
