// ASCII case folding and archive-style path normalisation. Morrowind IDs and
// paths compare ASCII case-insensitively; bytes above 0x7F are left as they
// are (the game does not fold them either).
#pragma once

#include <string>
#include <string_view>

namespace lx {

constexpr char ascii_lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c + 32) : c; }

inline std::string to_lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = ascii_lower(c);
  return out;
}

inline bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (ascii_lower(a[i]) != ascii_lower(b[i])) return false;
  return true;
}

inline bool istarts_with(std::string_view s, std::string_view prefix) {
  return s.size() >= prefix.size() && iequals(s.substr(0, prefix.size()), prefix);
}

// "Meshes/F/Chair.NIF" -> "meshes\f\chair.nif": lower-case, '/' as '\',
// no leading separators, runs of separators collapsed.
inline std::string normalize_path(std::string_view path) {
  std::string out;
  out.reserve(path.size());
  for (char c : path) {
    char d = c == '/' ? '\\' : ascii_lower(c);
    if (d == '\\' && (out.empty() || out.back() == '\\')) continue;
    out.push_back(d);
  }
  return out;
}

// Case-insensitive hash and equality for unordered containers keyed by ID.
struct IHash {
  size_t operator()(std::string_view s) const noexcept {
    size_t h = 1469598103934665603ull;
    for (char c : s) h = (h ^ static_cast<unsigned char>(ascii_lower(c))) * 1099511628211ull;
    return h;
  }
};
struct IEqual {
  bool operator()(std::string_view a, std::string_view b) const noexcept { return iequals(a, b); }
};

// For a C string printed in a message: control and non-ASCII bytes as \xNN.
std::string printable(std::string_view bytes);

}  // namespace lx
