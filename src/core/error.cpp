#include "core/error.h"

#include <fmt/format.h>

namespace lx {

Error::Error(std::string message, std::optional<uint64_t> offset)
    : message_(std::move(message)), offset_(offset) {
  format();
}

Error& Error::add_context(std::string text, std::optional<uint64_t> offset) {
  frames_.insert(frames_.begin(), Frame{std::move(text), offset});
  format();
  return *this;
}

Error& Error::set_file(std::string file) {
  if (file_.empty()) {
    file_ = std::move(file);
    format();
  }
  return *this;
}

Error& Error::set_offset(uint64_t offset) {
  if (!offset_) {
    offset_ = offset;
    format();
  }
  return *this;
}

std::string hex_offset(uint64_t offset) { return fmt::format("0x{:X}", offset); }

void Error::format() {
  std::string s;
  if (!file_.empty()) s += file_ + ": ";
  for (const Frame& f : frames_) {
    s += f.text;
    if (f.offset) s += " at " + hex_offset(*f.offset);
    s += ": ";
  }
  // The failure offset is printed when no frame already names a position
  // (or when it is more precise than the innermost frame's).
  bool shown = !frames_.empty() && frames_.back().offset && frames_.back().offset == offset_;
  if (offset_ && !shown) s += "at " + hex_offset(*offset_) + ": ";
  s += message_;
  formatted_ = std::move(s);
}

}  // namespace lx
