#include "core/byte_reader.h"

#include <fmt/format.h>

namespace lx {

void ByteReader::fail_short(size_t n, std::string_view what) const {
  std::string msg = fmt::format("needs {} byte{}, {} remain", n, n == 1 ? "" : "s", remaining());
  if (!what.empty()) msg = std::string(what) + ": " + msg;
  throw FormatError(std::move(msg), file_offset());
}

size_t ByteReader::require_count(uint64_t count, size_t elem_size, std::string_view what) const {
  // Compare by division so that a huge count cannot overflow the product.
  if (elem_size != 0 && count > remaining() / elem_size) {
    std::string msg = fmt::format("{} element{} of {} bytes need {} bytes, {} remain", count,
                                  count == 1 ? "" : "s", elem_size,
                                  static_cast<unsigned __int128>(count) * elem_size > UINT64_MAX
                                      ? std::string("more than 2^64")
                                      : fmt::format("{}", count * elem_size),
                                  remaining());
    if (!what.empty()) msg = std::string(what) + ": " + msg;
    throw FormatError(std::move(msg), file_offset());
  }
  return static_cast<size_t>(count);
}

std::string ByteReader::seek_message(size_t pos) const {
  return fmt::format("seek to {} past the end ({} bytes)", pos, data_.size());
}

}  // namespace lx
