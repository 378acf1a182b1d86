#include "vfs/glob.h"

#include "core/strings.h"

namespace lx::vfs {

namespace {
inline char fold(char c) { return c == '/' ? '\\' : ascii_lower(c); }
}  // namespace

Glob::Glob(std::string_view pattern) {
  // Like normalize_path, but '*' and '?' pass through and an empty pattern
  // stays empty (it matches only the empty path).
  for (char c : pattern) {
    char d = fold(c);
    if (d == '\\' && (pattern_.empty() || pattern_.back() == '\\')) continue;
    pattern_.push_back(d);
  }
}

bool Glob::matches(std::string_view path) const {
  // Greedy match with one backtrack point (the last '*'): linear in practice
  // and never exponential, whatever the pattern.
  const std::string& p = pattern_;
  size_t pi = 0, si = 0, star = std::string::npos, resume = 0;
  while (si < path.size()) {
    if (pi < p.size() && (p[pi] == '?' || (p[pi] != '*' && p[pi] == fold(path[si])))) {
      ++pi, ++si;
    } else if (pi < p.size() && p[pi] == '*') {
      star = pi++;
      resume = si;
    } else if (star != std::string::npos) {
      pi = star + 1;
      si = ++resume;
    } else {
      return false;
    }
  }
  while (pi < p.size() && p[pi] == '*') ++pi;
  return pi == p.size();
}

}  // namespace lx::vfs
