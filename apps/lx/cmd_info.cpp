// lx info FILE [--json]: what a file is, from its bytes.
#include <fmt/format.h>

#include "core/error.h"
#include "core/mapped_file.h"
#include "lx/cli.h"
#include "lx/info.h"

namespace lx::cli {

std::string detect_format(Bytes b) {
  auto starts = [&](std::string_view magic) {
    return b.size() >= magic.size() && std::equal(magic.begin(), magic.end(), b.begin(),
                                                  [](char c, uint8_t u) { return static_cast<uint8_t>(c) == u; });
  };
  if (starts("TES3")) return "esm";
  // Oblivion-to-Skyrim BSAs and Fallout 4 BA2s go to the BSA reader too:
  // it names the game they belong to instead of "unknown format".
  if (starts(std::string_view("\x00\x01\x00\x00", 4)) || starts(std::string_view("BSA\0", 4)) || starts("BTDX"))
    return "bsa";
  if (starts("NetImmerse File Format") || starts("Gamebryo File Format")) return "nif";
  if (starts("DDS ")) return "dds";
  if (starts("\x89PNG\r\n\x1a\n")) return "png";
  if (starts("BM") && b.size() >= 26) return "bmp";
  // TGA has no magic: check the header fields that must be sane.
  if (b.size() >= 18) {
    uint8_t cmap = b[1], type = b[2], bpp = b[16];
    bool type_ok = type == 1 || type == 2 || type == 3 || type == 9 || type == 10 || type == 11;
    bool bpp_ok = bpp == 8 || bpp == 15 || bpp == 16 || bpp == 24 || bpp == 32;
    uint16_t w = static_cast<uint16_t>(b[12] | (b[13] << 8)), h = static_cast<uint16_t>(b[14] | (b[15] << 8));
    if (cmap <= 1 && type_ok && bpp_ok && w > 0 && h > 0) return "tga";
  }
  return "";
}

void add_info(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand("info", "Tell what a file is (from its bytes) and summarise it");
  auto file = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  cmd->add_option("FILE", *file, "Any file: ESM/ESP, BSA, NIF, DDS, TGA, BMP, PNG")->required();
  cmd->add_flag("--json", *json, "Machine-readable output");
  cmd->callback([&ctx, file, json] {
    MappedFile f = MappedFile::open(*file);
    std::string format = detect_format(f.bytes());
    nlohmann::json info;
    with_file(*file, [&] {
      if (format == "esm")
        info = info_esm(f.bytes(), *file);
      else if (format == "bsa")
        info = info_bsa(f.bytes(), *file);
      else if (format == "nif")
        info = info_nif(f.bytes(), *file);
      else if (!format.empty())
        info = info_image(f.bytes(), *file, format);
      else
        throw FormatError("unknown format (no known magic at the start of the file)", 0);
    });
    info["file"] = *file;
    if (*json) {
      ctx.print_json(info);
      return;
    }
    for (auto& [k, v] : info.items()) {
      if (k == "file") continue;
      ctx.out << fmt::format("{:<12} {}\n", k + ":", v.is_string() ? v.get<std::string>() : v.dump());
    }
  });
}

}  // namespace lx::cli
