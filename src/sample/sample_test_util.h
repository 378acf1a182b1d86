// Shared by the sample's tests: one generated data set per test binary (the
// tests only read it), and small lookups into it.
#pragma once

#include <string>
#include <string_view>

#include "core/byte_reader.h"
#include "core/strings.h"
#include "sample/sample.h"

namespace lx::sample::test {

inline const Generated& shared() {
  static const Generated g = generate();
  return g;
}

inline Bytes file_bytes(std::string_view name) {
  const GeneratedFile* f = shared().file(name);
  return f ? Bytes(f->bytes) : Bytes();
}

// A texture name from a NIF or an LTEX record, as the game resolves it
// (FORMATS.md 3.4): everything before a "textures\" directory dropped, or
// "textures\" prepended; the extension replaced by .dds.
inline std::string resolve_texture(std::string_view name) {
  std::string p = normalize_path(name);
  if (size_t at = p.find("textures\\"); at != std::string::npos)
    p = p.substr(at);
  else
    p = "textures\\" + p;
  size_t dot = p.rfind('.');
  if (dot != std::string::npos && p.find('\\', dot) == std::string::npos) p.resize(dot);
  return p + ".dds";
}

}  // namespace lx::sample::test
