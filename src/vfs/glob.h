// Shell-style patterns over archive-style paths, as `lx bsa extract --match`
// and `lx vfs ls` take them: '*' any run of bytes (across '\' too, so that
// "meshes\*" means everything under meshes), '?' one byte, everything else
// literal. The pattern is normalised as paths are (lower case, '/' as '\'),
// so "Meshes/*.NIF" matches "meshes\f\chair.nif".
#pragma once

#include <string>
#include <string_view>

namespace lx::vfs {

class Glob {
 public:
  explicit Glob(std::string_view pattern);
  // `path` is compared ASCII case-insensitively, with '/' taken as '\'.
  bool matches(std::string_view path) const;
  const std::string& pattern() const { return pattern_; }

 private:
  std::string pattern_;
};

inline bool glob_match(std::string_view pattern, std::string_view path) { return Glob(pattern).matches(path); }

}  // namespace lx::vfs
