#include "vfs/config.h"

#include <algorithm>
#include <charconv>

#include <fmt/format.h>

#include "core/mapped_file.h"
#include "core/strings.h"
#include "vfs/folder_index.h"

namespace lx::vfs {

namespace fs = std::filesystem;

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r' || s.front() == '\n'))
    s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r' || s.back() == '\n'))
    s.remove_suffix(1);
  return s;
}

template <class Fn>
void for_each_line(std::string_view text, Fn&& fn) {
  size_t line_no = 0;
  while (!text.empty()) {
    size_t nl = text.find('\n');
    std::string_view line = text.substr(0, nl);
    text = nl == std::string_view::npos ? std::string_view{} : text.substr(nl + 1);
    fn(++line_no, trim(line));
  }
}

std::string read_text(const fs::path& file) {
  std::vector<uint8_t> bytes = read_file(file);
  return std::string(bytes.begin(), bytes.end());
}

}  // namespace

void Config::append(const Config& later) {
  data_dirs.insert(data_dirs.end(), later.data_dirs.begin(), later.data_dirs.end());
  archives.insert(archives.end(), later.archives.begin(), later.archives.end());
  content.insert(content.end(), later.content.begin(), later.content.end());
  if (later.encoding) encoding = later.encoding;
  warnings.insert(warnings.end(), later.warnings.begin(), later.warnings.end());
}

std::string unquote_cfg_path(std::string_view value, std::string* trailing) {
  if (trailing) trailing->clear();
  if (value.empty() || value.front() != '"') return std::string(value);
  std::string out;
  size_t i = 1;
  for (; i < value.size(); ++i) {
    char c = value[i];
    if (c == '&' && i + 1 < value.size()) {
      out.push_back(value[++i]);
    } else if (c == '"') {
      ++i;
      break;
    } else {
      out.push_back(c);
    }
  }
  if (trailing && i < value.size()) *trailing = std::string(value.substr(i));
  return out;
}

Config parse_openmw_cfg(std::string_view text, const fs::path& dir, std::string_view name) {
  Config cfg;
  std::vector<fs::path> data_local;
  for_each_line(text, [&](size_t line_no, std::string_view line) {
    if (line.empty() || line.front() == '#') return;
    auto warn = [&](const std::string& what) { cfg.warnings.push_back(fmt::format("{} line {}: {}", name, line_no, what)); };
    size_t eq = line.find('=');
    if (eq == std::string_view::npos) {
      warn(fmt::format("'{}' is not a key=value line; ignored", printable(line)));
      return;
    }
    std::string_view key = trim(line.substr(0, eq)), value = trim(line.substr(eq + 1));
    if (key == "data" || key == "data-local") {
      std::string trailing;
      std::string path = unquote_cfg_path(value, &trailing);
      if (!trailing.empty())
        warn(fmt::format("'{}' after the closing quote of {}= is ignored", printable(trailing), key));
      if (path.size() > 1 && path.front() == '?' && path.find('?', 1) != std::string::npos) {
        warn(fmt::format("{}={} uses the token {}, which lxengine does not resolve; folder skipped", key,
                         printable(value), path.substr(0, path.find('?', 1) + 1)));
        return;
      }
      if (path.empty()) {
        warn(fmt::format("empty {}= ignored", key));
        return;
      }
      fs::path p(path);
      if (p.is_relative()) p = dir / p;
      (key == "data" ? cfg.data_dirs : data_local).push_back(p.lexically_normal());
    } else if (key == "content") {
      if (!value.empty()) cfg.content.emplace_back(value);
    } else if (key == "fallback-archive") {
      if (!value.empty()) cfg.archives.emplace_back(value);
    } else if (key == "encoding") {
      if (auto cp = parse_code_page(value))
        cfg.encoding = cp;
      else
        warn(fmt::format("unknown encoding '{}' ignored", printable(value)));
    } else if (key == "replace") {
      // Clears what earlier lines (of this file) set, as in a chain of configs.
      std::string_view rest = value;
      while (!rest.empty()) {
        size_t comma = rest.find(',');
        std::string_view item = trim(rest.substr(0, comma));
        rest = comma == std::string_view::npos ? std::string_view{} : rest.substr(comma + 1);
        if (item == "data") cfg.data_dirs.clear();
        else if (item == "data-local") data_local.clear();
        else if (item == "content") cfg.content.clear();
        else if (item == "fallback-archive") cfg.archives.clear();
      }
    } else if (key == "config") {
      warn("config= (a further configuration folder) is not followed");
    }
  });
  // OpenMW puts data-local after every data= folder, whatever the line order.
  cfg.data_dirs.insert(cfg.data_dirs.end(), data_local.begin(), data_local.end());
  return cfg;
}

Config read_openmw_cfg(const fs::path& file) {
  return parse_openmw_cfg(read_text(file), file.parent_path(), file.filename().string());
}

Config read_morrowind_ini(const fs::path& file) { return parse_morrowind_ini(read_text(file), file); }

Config parse_morrowind_ini(std::string_view text, const fs::path& file) {
  const std::string name = file.filename().string();
  Config cfg;
  std::vector<std::pair<long, std::string>> games, archives;
  std::string section;
  for_each_line(text, [&](size_t line_no, std::string_view line) {
    if (line.empty() || line.front() == ';') return;
    if (line.front() == '[') {
      size_t close = line.find(']');
      section = to_lower(trim(line.substr(1, close == std::string_view::npos ? std::string_view::npos : close - 1)));
      return;
    }
    size_t eq = line.find('=');
    if (eq == std::string_view::npos) return;
    std::string key = to_lower(trim(line.substr(0, eq)));
    std::string_view value = trim(line.substr(eq + 1));
    std::string_view prefix = section == "game files" ? "gamefile" : section == "archives" ? "archive" : "";
    if (prefix.empty() || !key.starts_with(prefix)) return;
    std::string_view digits = trim(std::string_view(key).substr(prefix.size()));
    long n = 0;
    auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), n);
    if (ec != std::errc() || end != digits.data() + digits.size()) {
      cfg.warnings.push_back(fmt::format("{} line {}: key '{}' has no index; ignored", name, line_no, printable(key)));
      return;
    }
    if (value.empty()) return;
    (section == "game files" ? games : archives).emplace_back(n, std::string(value));
  });
  auto by_index = [](const auto& a, const auto& b) { return a.first < b.first; };
  std::stable_sort(games.begin(), games.end(), by_index);
  std::stable_sort(archives.begin(), archives.end(), by_index);

  const fs::path beside = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  fs::path data = find_child_icase(beside, "Data Files").value_or(beside / "Data Files");
  cfg.data_dirs.push_back(data);
  bool lists_morrowind_bsa =
      std::any_of(archives.begin(), archives.end(), [](const auto& a) { return iequals(a.second, "Morrowind.bsa"); });
  if (!lists_morrowind_bsa) {
    if (find_child_icase(data, "Morrowind.bsa"))
      cfg.archives.emplace_back("Morrowind.bsa");
    else
      cfg.warnings.push_back(fmt::format("{}: no Morrowind.bsa in {}", name, data.string()));
  }
  for (auto& [n, a] : archives) cfg.archives.push_back(a);
  for (auto& [n, g] : games) cfg.content.push_back(g);
  return cfg;
}

}  // namespace lx::vfs
