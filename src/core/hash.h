// Content hashes for "has this input changed?" (lx map and lx batch skip
// work whose inputs hash as before). XXH3-64 from Debian's libxxhash: fast
// enough to hash every model and texture a cell uses on each run, and
// stable across machines and versions (its output is specified).
// Not for security.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>

namespace lx {

class Hasher {
 public:
  Hasher();
  ~Hasher();
  Hasher(const Hasher&) = delete;
  Hasher& operator=(const Hasher&) = delete;

  Hasher& bytes(std::span<const uint8_t> b);
  // A string with its length first, so that ("ab", "c") and ("a", "bc") differ.
  Hasher& text(std::string_view s);
  // A value's bytes. Only for types without padding (integers, floats).
  template <class T>
  Hasher& value(const T& v) {
    static_assert(std::is_arithmetic_v<T>);
    return bytes({reinterpret_cast<const uint8_t*>(&v), sizeof v});
  }
  uint64_t digest() const;
  std::string hex() const;  // 16 lower-case hex digits

 private:
  void* state_;  // XXH3_state_t, kept out of this header
};

uint64_t hash_bytes(std::span<const uint8_t> b);
std::string hash_hex(uint64_t h);

}  // namespace lx
