// lx batch's contact sheet: every cell's picture as a thumbnail on one PNG
// (contact.png, in batch order, row by row) and the same pictures with their
// names on a page (contact.html, which needs no font to draw names).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "formats/image/image.h"

namespace lx::cli {

struct SheetItem {
  std::filesystem::path png;
  std::string label;  // UTF-8
};

inline constexpr uint32_t kThumbWidth = 192;

// A picture scaled to `width` (height in proportion, at least 1), each
// output pixel the mean of the source pixels under it.
image::Image thumbnail(const image::Image& in, uint32_t width);

// Writes root/contact.png and root/contact.html; returns what batch.json
// says of them.
nlohmann::json write_contact_sheet(const std::filesystem::path& root, const std::vector<SheetItem>& items);

}  // namespace lx::cli
