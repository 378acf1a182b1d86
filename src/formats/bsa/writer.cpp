#include "formats/bsa/writer.h"

#include <algorithm>
#include <cstring>

#include <fmt/format.h>

#include "core/byte_writer.h"
#include "core/error.h"
#include "core/mapped_file.h"
#include "core/strings.h"

namespace lx::bsa {

namespace {

constexpr uint64_t kU32Max = 0xFFFFFFFFull;

RefusedError refuse(std::string_view name, std::string_view why) {
  return RefusedError(fmt::format("entry '{}': {}", printable(name), why));
}

void check_name(std::string_view original, std::string_view normalized) {
  if (normalized.empty()) throw refuse(original, "empty name");
  if (normalized.find('\0') != std::string_view::npos) throw refuse(original, "name contains a NUL byte");
  if (normalized.size() >= 2 && normalized[1] == ':') throw refuse(original, "name starts with a drive letter");
  size_t start = 0;
  while (start <= normalized.size()) {
    size_t end = normalized.find('\\', start);
    if (end == std::string_view::npos) end = normalized.size();
    if (normalized.substr(start, end - start) == "..") throw refuse(original, "name has a '..' component");
    start = end + 1;
  }
}

}  // namespace

std::vector<uint8_t> write_layout(std::span<const LayoutEntry> entries) {
  const uint64_t n = entries.size();
  uint64_t names_size = 0, data_size = 0;
  for (const LayoutEntry& e : entries) {
    if (e.name.find('\0') != std::string::npos) throw refuse(e.name, "name contains a NUL byte");
    if (e.data.size() > kU32Max) throw refuse(e.name, "larger than 4 GiB");
    names_size += e.name.size() + 1;
    data_size = std::max<uint64_t>(data_size, uint64_t{e.offset} + e.data.size());
  }
  const uint64_t hash_offset = 12 * n + names_size;
  if (hash_offset > kU32Max)
    throw RefusedError(fmt::format("{} files with {} bytes of names do not fit the u32 hash table offset", n, names_size));
  if (n > kU32Max) throw RefusedError("more than 2^32 files");

  std::vector<uint8_t> out;
  out.reserve(kHeaderSize + hash_offset + 8 * n + data_size);
  ByteWriter w(out);
  w.u32(kVersion);
  w.u32(static_cast<uint32_t>(hash_offset));
  w.u32(static_cast<uint32_t>(n));
  for (const LayoutEntry& e : entries) {
    w.u32(static_cast<uint32_t>(e.data.size()));
    w.u32(e.offset);
  }
  uint64_t name_at = 0;
  for (const LayoutEntry& e : entries) {
    w.u32(static_cast<uint32_t>(name_at));
    name_at += e.name.size() + 1;
  }
  for (const LayoutEntry& e : entries) {
    w.chars(e.name);
    w.u8(0);
  }
  for (const LayoutEntry& e : entries) {
    w.u32(e.hash.lo);
    w.u32(e.hash.hi);
  }
  const size_t data_start = out.size();
  out.resize(data_start + data_size, 0);
  for (const LayoutEntry& e : entries)
    if (!e.data.empty()) std::memcpy(out.data() + data_start + e.offset, e.data.data(), e.data.size());
  return out;
}

std::vector<uint8_t> pack(std::span<const PackEntry> entries) {
  struct Item {
    std::string name;
    Hash hash;
    Bytes data;
    uint32_t offset = 0;
  };
  std::vector<Item> items;
  items.reserve(entries.size());
  for (const PackEntry& e : entries) {
    std::string name = normalize_path(e.name);
    check_name(e.name, name);
    if (e.data.size() > kU32Max) throw refuse(e.name, "larger than 4 GiB");
    Hash h = hash_path(name);
    items.push_back({std::move(name), h, e.data});
  }

  // Data in name order, as the CS writes it.
  std::vector<size_t> by_name(items.size());
  for (size_t i = 0; i < by_name.size(); ++i) by_name[i] = i;
  std::sort(by_name.begin(), by_name.end(), [&](size_t a, size_t b) { return items[a].name < items[b].name; });
  uint64_t at = 0;
  for (size_t i : by_name) {
    if (at > kU32Max) throw refuse(items[i].name, "data section passes 4 GiB (u32 offsets)");
    items[i].offset = static_cast<uint32_t>(at);
    at += items[i].data.size();
  }

  std::sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.hash < b.hash; });
  for (size_t i = 1; i < items.size(); ++i)
    if (items[i].hash == items[i - 1].hash) {
      if (items[i].name == items[i - 1].name) throw refuse(items[i].name, "duplicate name");
      throw refuse(items[i].name, fmt::format("same hash {} as '{}' (the format allows no collisions)",
                                              hash_hex(items[i].hash), printable(items[i - 1].name)));
    }

  std::vector<LayoutEntry> layout;
  layout.reserve(items.size());
  for (Item& it : items) layout.push_back({std::move(it.name), it.hash, it.offset, it.data});
  return write_layout(layout);
}

std::vector<uint8_t> rewrite(const Archive& archive) {
  std::vector<LayoutEntry> layout;
  layout.reserve(archive.size());
  for (const Entry& e : archive.entries()) layout.push_back({e.name, e.hash, e.offset, archive.bytes(e)});
  return write_layout(layout);
}

std::vector<uint8_t> pack_folder(const std::filesystem::path& dir, CodePage cp, const std::filesystem::path& skip) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    IoError e("not a folder");
    e.set_file(dir.string());
    throw e;
  }
  std::vector<fs::path> files;
  fs::recursive_directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec), end;
  if (ec) {
    IoError e("cannot list: " + ec.message());
    e.set_file(dir.string());
    throw e;
  }
  for (; it != end; it.increment(ec)) {
    if (ec) {
      IoError e("cannot list: " + ec.message());
      e.set_file(dir.string());
      throw e;
    }
    if (!it->is_regular_file(ec)) continue;
    if (!skip.empty() && fs::equivalent(it->path(), skip, ec)) continue;
    files.push_back(it->path());
  }
  std::sort(files.begin(), files.end());

  std::vector<MappedFile> mapped;
  std::vector<PackEntry> entries;
  mapped.reserve(files.size());
  entries.reserve(files.size());
  for (const fs::path& f : files) {
    mapped.push_back(MappedFile::open(f));
    entries.push_back({from_utf8(f.lexically_relative(dir).generic_string(), cp), mapped.back().bytes()});
  }
  return pack(entries);
}

}  // namespace lx::bsa
