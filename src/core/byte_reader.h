// A bounds-checked little-endian cursor over bytes that someone else owns
// (usually a MappedFile). Every read checks what remains first and throws
// FormatError naming the offset in the file: the cursor knows the offset of
// its first byte within the file, so sub-readers report file offsets too.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>

#include "core/error.h"

namespace lx {

using Bytes = std::span<const uint8_t>;

static_assert(std::endian::native == std::endian::little, "lxengine assumes a little-endian host");

class ByteReader {
 public:
  ByteReader() = default;
  explicit ByteReader(Bytes data, uint64_t base_offset = 0) : data_(data), base_(base_offset) {}

  size_t size() const { return data_.size(); }
  size_t position() const { return pos_; }
  size_t remaining() const { return data_.size() - pos_; }
  bool at_end() const { return pos_ == data_.size(); }
  // Offset in the file of the next byte to be read.
  uint64_t file_offset() const { return base_ + pos_; }
  uint64_t base_offset() const { return base_; }
  Bytes data() const { return data_; }
  Bytes rest() const { return data_.subspan(pos_); }

  // Throws "needs N bytes, M remain" (prefixed by `what` when given).
  void require(size_t n, std::string_view what = {}) const {
    if (n > remaining()) fail_short(n, what);
  }

  // Checks that `count` elements of `elem_size` bytes each fit in what
  // remains, before anything is allocated for them, and returns count.
  size_t require_count(uint64_t count, size_t elem_size, std::string_view what = {}) const;

  template <class T>
  T read() {
    static_assert(std::is_trivially_copyable_v<T>);
    require(sizeof(T));
    T v;
    std::memcpy(&v, data_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }

  uint8_t u8() { return read<uint8_t>(); }
  int8_t i8() { return read<int8_t>(); }
  uint16_t u16() { return read<uint16_t>(); }
  int16_t i16() { return read<int16_t>(); }
  uint32_t u32() { return read<uint32_t>(); }
  int32_t i32() { return read<int32_t>(); }
  uint64_t u64() { return read<uint64_t>(); }
  float f32() { return read<float>(); }

  Bytes bytes(size_t n) {
    require(n);
    Bytes b = data_.subspan(pos_, n);
    pos_ += n;
    return b;
  }
  std::string_view chars(size_t n) {
    Bytes b = bytes(n);
    return {reinterpret_cast<const char*>(b.data()), b.size()};
  }
  // n bytes cut at the first NUL (a zstring or a NUL-padded char[n]).
  std::string_view zstring(size_t n) {
    std::string_view s = chars(n);
    size_t nul = s.find('\0');
    return nul == std::string_view::npos ? s : s.substr(0, nul);
  }
  // Reads n elements of T into out (resized); checks size first.
  template <class T, class Vec>
  void array(size_t n, Vec& out) {
    require_count(n, sizeof(T));
    out.resize(n);
    if (n == 0) return;  // out.data() may be null, and memcpy from/to null is undefined even for 0 bytes
    std::memcpy(out.data(), data_.data() + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
  }

  void skip(size_t n) {
    require(n);
    pos_ += n;
  }
  void seek(size_t pos) {
    if (pos > data_.size()) throw FormatError(seek_message(pos), base_ + data_.size());
    pos_ = pos;
  }
  // A reader over the next n bytes; this one moves past them.
  ByteReader sub(size_t n) {
    uint64_t off = file_offset();
    return ByteReader(bytes(n), off);
  }

 private:
  [[noreturn]] void fail_short(size_t n, std::string_view what) const;
  std::string seek_message(size_t pos) const;

  Bytes data_;
  uint64_t base_ = 0;
  size_t pos_ = 0;
};

}  // namespace lx
