#include "lx/batch_sheet.h"

#include <algorithm>

#include <fmt/format.h>

#include "core/mapped_file.h"
#include "formats/image/raster_reader.h"
#include "formats/image/raster_writer.h"

namespace lx::cli {

namespace {

std::string html_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

}  // namespace

image::Image thumbnail(const image::Image& in, uint32_t width) {
  width = std::max<uint32_t>(1, std::min(width, in.width));
  uint32_t height = std::max<uint32_t>(1, uint32_t(uint64_t(in.height) * width / in.width));
  image::Image out(width, height);
  for (uint32_t y = 0; y < height; ++y) {
    uint32_t y0 = uint32_t(uint64_t(y) * in.height / height), y1 = std::max(y0 + 1, uint32_t(uint64_t(y + 1) * in.height / height));
    for (uint32_t x = 0; x < width; ++x) {
      uint32_t x0 = uint32_t(uint64_t(x) * in.width / width), x1 = std::max(x0 + 1, uint32_t(uint64_t(x + 1) * in.width / width));
      uint64_t sum[4] = {};
      for (uint32_t sy = y0; sy < y1; ++sy)
        for (uint32_t sx = x0; sx < x1; ++sx)
          for (int k = 0; k < 4; ++k) sum[k] += in.at(sx, sy)[k];
      uint64_t n = uint64_t(y1 - y0) * (x1 - x0);
      for (int k = 0; k < 4; ++k) out.at(x, y)[k] = uint8_t((sum[k] + n / 2) / n);
    }
  }
  return out;
}

nlohmann::json write_contact_sheet(const std::filesystem::path& root, const std::vector<SheetItem>& items) {
  constexpr uint32_t gap = 4;
  std::vector<image::Image> thumbs;
  uint32_t cell_h = 1;
  for (const SheetItem& it : items) {
    std::vector<uint8_t> bytes = read_file(it.png);
    thumbs.push_back(thumbnail(image::decode_png(bytes, it.png.string()), kThumbWidth));
    cell_h = std::max(cell_h, thumbs.back().height);
  }
  uint32_t n = uint32_t(thumbs.size());
  uint32_t cols = std::clamp<uint32_t>(n, 1, 8), rows = std::max<uint32_t>(1, (n + cols - 1) / cols);
  image::Image sheet(gap + cols * (kThumbWidth + gap), gap + rows * (cell_h + gap));
  for (size_t i = 0; i < sheet.pixels.size(); i += 4)
    sheet.pixels[i] = sheet.pixels[i + 1] = sheet.pixels[i + 2] = 32, sheet.pixels[i + 3] = 255;
  for (uint32_t i = 0; i < n; ++i) {
    uint32_t ox = gap + (i % cols) * (kThumbWidth + gap), oy = gap + (i / cols) * (cell_h + gap);
    for (uint32_t y = 0; y < thumbs[i].height; ++y)
      std::copy_n(thumbs[i].row(y), thumbs[i].row_bytes(), sheet.at(ox, oy + y));
  }
  write_file(root / "contact.png", image::encode_png(sheet));

  std::string html =
      "<!doctype html>\n<meta charset=\"utf-8\">\n<title>lx batch</title>\n"
      "<style>body{background:#202020;color:#ddd;font:13px sans-serif}figure{display:inline-block;margin:6px;"
      "width:" + std::to_string(kThumbWidth) + "px;vertical-align:top}img{width:100%}figcaption{word-wrap:break-word}</style>\n";
  for (const SheetItem& it : items) {
    std::string rel = std::filesystem::relative(it.png, root).generic_string();
    html += fmt::format("<figure><a href=\"{0}\"><img src=\"{0}\" alt=\"{1}\"></a><figcaption>{1}</figcaption></figure>\n",
                        html_escape(rel), html_escape(it.label));
  }
  write_file(root / "contact.html", std::span(reinterpret_cast<const uint8_t*>(html.data()), html.size()));
  return {{"png", "contact.png"}, {"html", "contact.html"}, {"columns", cols}, {"rows", rows},
          {"thumb_width", kThumbWidth}, {"cells", n}};
}

}  // namespace lx::cli
