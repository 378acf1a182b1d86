#include "formats/bsa/archive.h"

#include <algorithm>
#include <cstring>

#include <fmt/format.h>

#include "core/error.h"
#include "core/strings.h"
#include "formats/bsa/byte_stream.h"

namespace lx::bsa {

namespace {

uint32_t u32_at(Bytes b, uint64_t at) {
  uint32_t v;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}

std::string_view family_of(uint32_t version) {
  switch (version) {
    case 0x67: return "Oblivion";
    case 0x68: return "Fallout 3 / New Vegas / Skyrim";
    case 0x69: return "Skyrim Special Edition";
    default: return "Oblivion-family";
  }
}

// Other games' archives get a message that says what they are, since the
// usual mistake is pointing the tool at the wrong game's data.
void check_version(Bytes b) {
  if (b.size() >= 4 && std::memcmp(b.data(), "BSA\0", 4) == 0) {
    if (b.size() < 8)
      throw FormatError("magic 'BSA\\0' (a later game's archive, not a Morrowind BSA); expected version 0x00000100", 0);
    uint32_t v = u32_at(b, 4);
    throw FormatError(fmt::format("magic 'BSA\\0' with version 0x{:X}: an {} archive, not a Morrowind BSA "
                                  "(expected version 0x00000100)",
                                  v, family_of(v)),
                      0);
  }
  if (b.size() >= 4 && std::memcmp(b.data(), "BTDX", 4) == 0)
    throw FormatError("magic 'BTDX': a Fallout 4 / Starfield BA2 archive, not a Morrowind BSA "
                      "(expected version 0x00000100)",
                      0);
  if (b.size() < kHeaderSize)
    throw FormatError(fmt::format("BSA header: needs {} bytes, the file has {}", kHeaderSize, b.size()), 0);
  uint32_t v = u32_at(b, 0);
  if (v != kVersion)
    throw FormatError(fmt::format("version field is 0x{:08X}, expected 0x00000100 (a Morrowind BSA)", v), 0);
}

// normalize_path into a caller's buffer (at least in.size() bytes), so a
// lookup needs no allocation.
size_t normalize_into(std::string_view in, char* out) {
  size_t n = 0;
  for (char c : in) {
    char d = c == '/' ? '\\' : ascii_lower(c);
    if (d == '\\' && (n == 0 || out[n - 1] == '\\')) continue;
    out[n++] = d;
  }
  return n;
}

}  // namespace

Archive Archive::load(const std::filesystem::path& path) {
  auto file = std::make_shared<const MappedFile>(MappedFile::open(path));
  return from_file(std::move(file), path.string());
}

Archive Archive::from_bytes(std::vector<uint8_t> bytes, std::string name) {
  return from_file(std::make_shared<const MappedFile>(MappedFile::from_bytes(std::move(bytes), name)), name);
}

Archive Archive::from_file(std::shared_ptr<const MappedFile> file, std::string name) {
  if (name.empty()) name = file->name();
  Bytes b = file->bytes();
  return make(b, std::move(file), std::move(name));
}

Archive Archive::view(Bytes bytes, std::string name) { return make(bytes, nullptr, std::move(name)); }

Archive Archive::make(Bytes bytes, std::shared_ptr<const void> owner, std::string name) {
  Archive a;
  a.data_ = bytes;
  a.owner_ = std::move(owner);
  a.name_ = std::move(name);
  with_file(a.name_, [&] { a.parse(); });
  a.build_index();
  return a;
}

void Archive::parse() {
  const Bytes b = data_;
  const uint64_t size = b.size();
  check_version(b);
  hash_offset_ = u32_at(b, 4);
  const uint64_t n = u32_at(b, 8);

  // Every file costs at least 21 bytes (record 8, name offset 4, hash 8,
  // one name byte), so this bounds what a count field can make us reserve.
  if (n * 21 > size)
    throw FormatError(fmt::format("file count {} needs at least {} bytes (21 per file), the file has {}", n,
                                  n * 21, size),
                      8);
  if (hash_offset_ < 12 * n)
    throw FormatError(fmt::format("hash table offset 0x{:X} is smaller than the {} bytes that the records and "
                                  "name offsets of {} files take (archives without a name table are not supported)",
                                  hash_offset_, 12 * n, n),
                      4);
  const uint64_t hash_start = kHeaderSize + uint64_t{hash_offset_};
  data_start_ = hash_start + 8 * n;
  if (data_start_ > size)
    throw FormatError(fmt::format("hash table offset 0x{:X} puts the hash table at 0x{:X}..0x{:X}, past the end "
                                  "of the {}-byte file",
                                  hash_offset_, hash_start, data_start_, size),
                      4);

  const uint64_t records = kHeaderSize;
  const uint64_t name_offsets = records + 8 * n;
  const uint64_t names_start = records + 12 * n;
  const uint64_t names_size = hash_start - names_start;

  entries_.resize(n);
  for (uint64_t i = 0; i < n; ++i) {
    Entry& e = entries_[i];
    const uint64_t no_at = name_offsets + 4 * i;
    e.name_offset = u32_at(b, no_at);
    if (e.name_offset >= names_size)
      throw FormatError(fmt::format("entry {}: name offset 0x{:X} lies outside the {}-byte name table", i,
                                    e.name_offset, names_size),
                        no_at);
    const uint64_t name_at = names_start + e.name_offset;
    const void* nul = std::memchr(b.data() + name_at, 0, names_start + names_size - name_at);
    if (!nul)
      throw FormatError(fmt::format("entry {}: name is not NUL-terminated inside the name table (which ends at 0x{:X})",
                                    i, names_start + names_size),
                        name_at);
    e.name.assign(reinterpret_cast<const char*>(b.data() + name_at), static_cast<const uint8_t*>(nul) - (b.data() + name_at));

    const uint64_t rec_at = records + 8 * i;
    e.size = u32_at(b, rec_at);
    e.offset = u32_at(b, rec_at + 4);
    const uint64_t start = data_start_ + e.offset;
    if (start + e.size > size)
      throw FormatError(fmt::format("entry {} '{}': data at 0x{:X} ({} bytes) ends at 0x{:X}, past the end of the "
                                    "{}-byte file",
                                    i, printable(e.name), start, e.size, start + e.size, size),
                        rec_at);
    const uint64_t hash_at = hash_start + 8 * i;
    e.hash = {u32_at(b, hash_at), u32_at(b, hash_at + 4)};
  }

  bool unsorted_reported = false;
  for (size_t i = 0; i < entries_.size(); ++i) {
    const Entry& e = entries_[i];
    Hash computed = hash_path(e.name);
    if (e.hash != computed) {
      if (e.hash == hash_path_unsigned(e.name))
        ++unsigned_hashes_;
      else
        warnings_.push_back(fmt::format("entry {} '{}': stored hash {} differs from the computed {}", i,
                                        printable(e.name), hash_hex(e.hash), hash_hex(computed)));
    }
    if (i > 0 && e.hash < entries_[i - 1].hash && !unsorted_reported) {
      warnings_.push_back(fmt::format("hash table is not sorted: entry {} '{}' comes after a larger hash; "
                                      "the game's binary search may miss entries",
                                      i, printable(e.name)));
      unsorted_reported = true;
    }
  }
}

void Archive::build_index() {
  normalized_.reserve(entries_.size());
  index_.reserve(entries_.size());
  for (size_t i = 0; i < entries_.size(); ++i) {
    normalized_.push_back(normalize_path(entries_[i].name));
    // Keyed by the hash of the name itself, not the stored hash: an entry
    // whose packer hashed differently is still found by name.
    index_.push_back({hash_path(normalized_.back()).value(), static_cast<uint32_t>(i)});
  }
  std::sort(index_.begin(), index_.end(),
            [](const Slot& a, const Slot& b) { return a.key != b.key ? a.key < b.key : a.index < b.index; });
  for (size_t k = 1; k < index_.size(); ++k) {
    const Slot& a = index_[k - 1];
    const Slot& s = index_[k];
    if (a.key == s.key && normalized_[a.index] == normalized_[s.index])
      warnings_.push_back(fmt::format("entries {} and {} are both named '{}'; lookups find entry {}", a.index,
                                      s.index, printable(normalized_[s.index]), a.index));
  }
}

const Entry* Archive::find(std::string_view path) const {
  char stack[512];
  std::string heap;
  char* buf = stack;
  if (path.size() > sizeof stack) {
    heap.resize(path.size());
    buf = heap.data();
  }
  std::string_view key(buf, normalize_into(path, buf));
  const uint64_t h = hash_path(key).value();
  auto it = std::lower_bound(index_.begin(), index_.end(), h, [](const Slot& s, uint64_t k) { return s.key < k; });
  for (; it != index_.end() && it->key == h; ++it)
    if (normalized_[it->index] == key) return &entries_[it->index];
  return nullptr;
}

Bytes Archive::bytes(const Entry& e) const { return data_.subspan(data_start_ + e.offset, e.size); }

std::unique_ptr<std::istream> Archive::open(const Entry& e) const { return make_stream(bytes(e), owner_); }

std::unique_ptr<std::istream> Archive::open(std::string_view path) const {
  const Entry* e = find(path);
  if (!e) {
    IoError err(fmt::format("no entry '{}' in the archive", printable(path)));
    err.set_file(name_);
    throw err;
  }
  return open(*e);
}

}  // namespace lx::bsa
