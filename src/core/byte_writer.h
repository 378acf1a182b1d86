// Appends little-endian values to a byte vector: the writers' counterpart of
// ByteReader. patch_u32 fills in a size once the bytes it counts exist.
#pragma once

#include <cstdint>
#include <cstring>
#include <span>
#include <string_view>
#include <type_traits>
#include <vector>

namespace lx {

class ByteWriter {
 public:
  explicit ByteWriter(std::vector<uint8_t>& out) : out_(out) {}

  size_t size() const { return out_.size(); }
  std::vector<uint8_t>& buffer() { return out_; }

  template <class T>
  void put(T v) {
    static_assert(std::is_trivially_copyable_v<T>);
    size_t at = out_.size();
    out_.resize(at + sizeof(T));
    std::memcpy(out_.data() + at, &v, sizeof(T));
  }
  void u8(uint8_t v) { put(v); }
  void i8(int8_t v) { put(v); }
  void u16(uint16_t v) { put(v); }
  void i16(int16_t v) { put(v); }
  void u32(uint32_t v) { put(v); }
  void i32(int32_t v) { put(v); }
  void u64(uint64_t v) { put(v); }
  void f32(float v) { put(v); }

  void bytes(std::span<const uint8_t> b) { out_.insert(out_.end(), b.begin(), b.end()); }
  void chars(std::string_view s) { out_.insert(out_.end(), s.begin(), s.end()); }
  // s padded with NULs (or cut) to exactly n bytes.
  void fixed(std::string_view s, size_t n) {
    size_t k = s.size() < n ? s.size() : n;
    out_.insert(out_.end(), s.begin(), s.begin() + k);
    out_.insert(out_.end(), n - k, 0);
  }
  void zeros(size_t n) { out_.insert(out_.end(), n, 0); }

  void patch_u32(size_t at, uint32_t v) { std::memcpy(out_.data() + at, &v, 4); }

 private:
  std::vector<uint8_t>& out_;
};

}  // namespace lx
