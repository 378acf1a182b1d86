// The TES3 archive hash (FORMATS.md §2.3): two u32 halves computed from the
// path bytes. The game folds ASCII case itself and treats '/' like '\', so
// both functions do the same before hashing.
//
// Packers disagree on bytes above 0x7F: the game and OpenMW widen them as
// signed chars (0xE9 -> 0xFFFFFFE9), some other packers as unsigned. The
// writer uses the signed form; the reader knows both so that it can tell a
// packer's convention from real corruption.
#pragma once

#include <compare>
#include <cstdint>
#include <string>
#include <string_view>

namespace lx::bsa {

struct Hash {
  uint32_t lo = 0;
  uint32_t hi = 0;

  // The 64-bit form (lo << 32) | hi: ordering by it is the archive's order
  // (unsigned lo first, then hi).
  constexpr uint64_t value() const { return (static_cast<uint64_t>(lo) << 32) | hi; }
  static constexpr Hash from_value(uint64_t v) {
    return {static_cast<uint32_t>(v >> 32), static_cast<uint32_t>(v)};
  }
  friend constexpr bool operator==(Hash a, Hash b) { return a.value() == b.value(); }
  friend constexpr auto operator<=>(Hash a, Hash b) { return a.value() <=> b.value(); }
};

// The hash the game computes (bytes above 0x7F widened as signed chars).
Hash hash_path(std::string_view path);
// The variant some third-party packers write (bytes widened as unsigned).
Hash hash_path_unsigned(std::string_view path);

// "1C3C1149920D5F0C": the 64-bit form as 16 upper-case hex digits.
std::string hash_hex(Hash h);

}  // namespace lx::bsa
