// write_sample and openmw_cfg: the sample as a Data Files folder.
#include <fmt/format.h>

#include <algorithm>
#include <span>
#include <system_error>

#include "core/error.h"
#include "core/mapped_file.h"
#include "core/safe_path.h"
#include "core/strings.h"
#include "formats/bsa/archive.h"
#include "formats/esm/plugin.h"
#include "sample/sample.h"

namespace lx::sample {

namespace {

namespace fs = std::filesystem;

// Is the file at `path` (named `name` in the sample) one that an earlier
// run wrote? Anything unreadable or malformed counts as someone else's.
bool is_sample_file(const fs::path& path, std::string_view name) {
  try {
    std::vector<uint8_t> bytes = read_file(path);
    if (name == kConfigName) {
      std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
      return text.starts_with(kConfigMarker);
    }
    if (name == kBsaName) {
      bsa::Archive a = bsa::Archive::view(bytes, std::string(name));
      for (const std::string& n : a.normalized_names())
        if (!n.starts_with("meshes\\lx\\") && !n.starts_with("textures\\lx\\")) return false;
      return true;
    }
    esm::Plugin p = esm::Plugin::view(bytes, std::string(name));
    return p.header().author == kAuthor;
  } catch (const Error&) {
    return false;
  }
}

std::string quote_cfg_path(const std::string& path) {
  // OpenMW's quoting: '&' escapes the character after it.
  std::string out = "\"";
  for (char c : path) {
    if (c == '&' || c == '"') out.push_back('&');
    out.push_back(c);
  }
  return out + "\"";
}

}  // namespace

std::string openmw_cfg(const fs::path& data_dir) {
  std::string dir = fs::absolute(data_dir).lexically_normal().string();
  while (dir.size() > 1 && (dir.back() == '/' || dir.back() == '\\')) dir.pop_back();
  return fmt::format("{}\ndata={}\nfallback-archive={}\ncontent={}\ncontent={}\n", kConfigMarker, quote_cfg_path(dir),
                     kBsaName, kEsmName, kPatchName);
}

namespace {

// Creates `dir` and checks that every file the sample writes there may be
// written, before anything is generated or written, so that a refusal is
// quick and leaves the folder as it was.
void prepare_folder(const fs::path& dir, const WriteOptions& options) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    IoError e("cannot create the output folder: " + (ec ? ec.message() : std::string("not a folder")));
    e.set_file(dir.string());
    throw e;
  }
  for (std::string_view name : {kEsmName, kPatchName, kBsaName, kConfigName}) {
    fs::path path = safe_join(dir, name);
    fs::file_status st = fs::symlink_status(path, ec);
    if (!fs::exists(st)) continue;
    if (!fs::is_regular_file(st)) {
      RefusedError e(fmt::format("{} exists and is not a regular file; not replaced", name));
      e.set_file(path.string());
      throw e;
    }
    if (!options.force && !is_sample_file(path, name)) {
      RefusedError e(fmt::format("{} exists and is not a sample file; use --force to overwrite it", name));
      e.set_file(path.string());
      throw e;
    }
  }
}

Manifest write_files(const Generated& g, const fs::path& dir) {
  for (const GeneratedFile& f : g.files) write_file(safe_join(dir, f.name), f.bytes);
  std::string cfg = openmw_cfg(dir);
  write_file(safe_join(dir, kConfigName), std::span(reinterpret_cast<const uint8_t*>(cfg.data()), cfg.size()));
  Manifest m = g.manifest;
  m.files.push_back({std::string(kConfigName), cfg.size()});
  return m;
}

}  // namespace

Manifest write_sample(const fs::path& dir, const WriteOptions& options) {
  prepare_folder(dir, options);
  return write_files(generate(), dir);
}

Manifest write_generated(const Generated& g, const fs::path& dir, const WriteOptions& options) {
  prepare_folder(dir, options);
  return write_files(g, dir);
}

Manifest ensure_sample(const fs::path& dir) {
  prepare_folder(dir, {});
  Generated g = generate();
  std::string cfg = openmw_cfg(dir);
  auto same = [&](std::string_view name, std::span<const uint8_t> bytes) {
    std::error_code ec;
    fs::path path = safe_join(dir, name);
    if (!fs::is_regular_file(path, ec)) return false;
    if (fs::file_size(path, ec) != bytes.size() || ec) return false;
    std::vector<uint8_t> have = read_file(path);
    return std::equal(have.begin(), have.end(), bytes.begin(), bytes.end());
  };
  bool current = same(kConfigName, std::span(reinterpret_cast<const uint8_t*>(cfg.data()), cfg.size()));
  for (const GeneratedFile& f : g.files) current = current && same(f.name, f.bytes);
  if (!current) return write_files(g, dir);
  Manifest m = g.manifest;
  m.files.push_back({std::string(kConfigName), cfg.size()});
  return m;
}

}  // namespace lx::sample
