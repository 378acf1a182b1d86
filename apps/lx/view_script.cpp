#include "lx/view_script.h"

#include <map>
#include <sstream>

#include <fmt/format.h>

#include "core/error.h"
#include "core/mapped_file.h"

namespace lx::cli {

namespace {

std::string trim(const std::string& s) {
  size_t a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

}  // namespace

std::string Script::where(const ScriptLine& l) const { return fmt::format("{}:{}", file, l.line); }

Script parse_script(const std::string& text, const std::string& file) {
  // Argument counts; cell takes the rest of the line, since interior names have spaces.
  static const std::map<std::string, int> arity = {{"cell", -1},   {"camera", 2}, {"set", 2},        {"resize", 2},
                                                   {"key", 1},     {"wait", 1},   {"screenshot", 1}, {"quit", 0},
                                                   {"click", 2},   {"state", 1},  {"trace", 1}};
  Script s;
  s.file = file;
  std::istringstream in(text);
  std::string raw;
  for (int n = 1; std::getline(in, raw); ++n) {
    std::string t = trim(raw);
    if (t.empty() || t[0] == '#') continue;
    ScriptLine l;
    l.line = n;
    size_t sp = t.find_first_of(" \t");
    l.command = t.substr(0, sp);
    std::string rest = sp == std::string::npos ? "" : trim(t.substr(sp));
    auto it = arity.find(l.command);
    if (it == arity.end()) throw Error(fmt::format("{}:{}: unknown command '{}'", file, n, l.command));
    if (it->second < 0) {
      if (rest.empty()) throw Error(fmt::format("{}:{}: {} needs an argument", file, n, l.command));
      l.args.push_back(rest);
    } else {
      std::istringstream words(rest);
      for (std::string w; words >> w;) l.args.push_back(w);
      if (int(l.args.size()) != it->second)
        throw Error(fmt::format("{}:{}: {} takes {} argument{}, got {}", file, n, l.command, it->second,
                                it->second == 1 ? "" : "s", l.args.size()));
    }
    s.lines.push_back(std::move(l));
  }
  return s;
}

Script read_script(const std::string& path) {
  std::vector<uint8_t> bytes = read_file(path);
  return parse_script(std::string(bytes.begin(), bytes.end()), path);
}

}  // namespace lx::cli
