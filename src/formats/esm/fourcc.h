// Record and subrecord tags ("CELL", "FRMR") as the u32 they are on disk, so
// that comparing a tag is one integer compare in the index's inner loop.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

namespace lx::esm {

struct FourCC {
  uint32_t value = 0;

  constexpr FourCC() = default;
  constexpr explicit FourCC(uint32_t v) : value(v) {}
  // FourCC("CELL"); the literal must be exactly four characters.
  constexpr FourCC(const char (&s)[5])  // NOLINT: implicit on purpose, tags read like "CELL"
      : value(static_cast<uint32_t>(static_cast<uint8_t>(s[0])) |
              static_cast<uint32_t>(static_cast<uint8_t>(s[1])) << 8 |
              static_cast<uint32_t>(static_cast<uint8_t>(s[2])) << 16 |
              static_cast<uint32_t>(static_cast<uint8_t>(s[3])) << 24) {}

  // From text typed by a user ("cell" is not "CELL": tags are case-sensitive).
  // Returns false when s is not exactly four bytes.
  static bool parse(std::string_view s, FourCC& out) {
    if (s.size() != 4) return false;
    uint32_t v;
    std::memcpy(&v, s.data(), 4);
    out = FourCC(v);
    return true;
  }

  // The four bytes as they are on disk (may hold non-printable bytes).
  std::string str() const { return std::string(reinterpret_cast<const char*>(&value), 4); }

  constexpr bool operator==(const FourCC&) const = default;
  constexpr auto operator<=>(const FourCC&) const = default;
};

struct FourCCHash {
  size_t operator()(FourCC t) const noexcept { return t.value * 0x9E3779B97F4A7C15ull >> 32; }
};

}  // namespace lx::esm
