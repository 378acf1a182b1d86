#include "formats/bsa/hash.h"

#include <bit>

#include <fmt/format.h>

namespace lx::bsa {

namespace {

// Case and separator folding happen byte by byte (no collapsing of "\\"),
// so that a stored name hashes exactly as the game hashes it.
inline uint8_t fold(char c) {
  if (c >= 'A' && c <= 'Z') return static_cast<uint8_t>(c + 32);
  if (c == '/') return '\\';
  return static_cast<uint8_t>(c);
}

template <bool Signed>
inline uint32_t widen(char c) {
  uint8_t b = fold(c);
  if constexpr (Signed)
    return static_cast<uint32_t>(static_cast<int32_t>(static_cast<int8_t>(b)));
  else
    return b;
}

template <bool Signed>
Hash compute(std::string_view path) {
  const size_t half = path.size() / 2;
  Hash h;
  for (size_t i = 0; i < half; ++i) h.lo ^= widen<Signed>(path[i]) << ((i % 4) * 8);
  for (size_t j = 0; half + j < path.size(); ++j) {
    uint32_t t = widen<Signed>(path[half + j]) << ((j % 4) * 8);
    // std::rotr is defined for a count of 0, unlike a hand-written shift pair.
    h.hi = std::rotr(h.hi ^ t, static_cast<int>(t & 31));
  }
  return h;
}

}  // namespace

Hash hash_path(std::string_view path) { return compute<true>(path); }
Hash hash_path_unsigned(std::string_view path) { return compute<false>(path); }

std::string hash_hex(Hash h) { return fmt::format("{:016X}", h.value()); }

}  // namespace lx::bsa
