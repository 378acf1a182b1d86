// Reading a Morrowind BSA (version 0x100, FORMATS.md §2): the tables are
// parsed and checked once when the archive is opened; entry data stays in
// the mapped file and is handed out as spans or streams, never copied.
//
// An Archive is immutable after construction, so any number of threads may
// look up and read entries at the same time.
#pragma once

#include <cstdint>
#include <filesystem>
#include <istream>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/byte_reader.h"
#include "core/mapped_file.h"
#include "formats/bsa/hash.h"

namespace lx::bsa {

constexpr uint32_t kVersion = 0x100;
constexpr size_t kHeaderSize = 12;

struct Entry {
  std::string name;          // the name bytes as stored (normally already lower case)
  uint32_t size = 0;
  uint32_t offset = 0;       // relative to the start of the data section
  uint32_t name_offset = 0;  // relative to the start of the name table
  Hash hash;                 // as stored in the hash table
};

class Archive {
 public:
  // Maps the file; throws FormatError / IoError naming it.
  static Archive load(const std::filesystem::path& path);
  // Parses bytes already in memory; `name` is used in messages.
  static Archive from_bytes(std::vector<uint8_t> bytes, std::string name = {});
  static Archive from_file(std::shared_ptr<const MappedFile> file, std::string name = {});
  // Parses bytes someone else keeps alive (longer than this archive and
  // every stream and span it hands out).
  static Archive view(Bytes bytes, std::string name = {});

  Archive(Archive&&) noexcept = default;
  Archive& operator=(Archive&&) noexcept = default;

  const std::string& name() const { return name_; }
  // In table order (the hash order in a well-formed archive).
  const std::vector<Entry>& entries() const { return entries_; }
  // normalize_path of each entry's name, parallel to entries().
  const std::vector<std::string>& normalized_names() const { return normalized_; }
  size_t size() const { return entries_.size(); }
  uint32_t hash_offset() const { return hash_offset_; }
  // Absolute offset of the data section in the file.
  uint64_t data_start() const { return data_start_; }
  uint64_t file_size() const { return data_.size(); }
  // Absolute offset of an entry's first byte.
  uint64_t file_offset(const Entry& e) const { return data_start_ + e.offset; }

  // Things a reader can live with: stored hashes that match neither hash
  // convention, a table out of hash order, two entries with one name.
  const std::vector<std::string>& warnings() const { return warnings_; }
  // Entries whose stored hash is the unsigned-byte variant (only names with
  // bytes above 0x7F can show the difference).
  size_t unsigned_hash_entries() const { return unsigned_hashes_; }

  // The entry for `path` (any case, '/' or '\'), or nullptr. The query is
  // hashed and looked up by binary search, then the name is compared, so a
  // stored hash of either convention (or a wrong one) does not hide an entry.
  const Entry* find(std::string_view path) const;
  bool contains(std::string_view path) const { return find(path) != nullptr; }

  Bytes bytes(const Entry& e) const;
  // A stream over the entry's bytes alone (it keeps the mapping alive).
  std::unique_ptr<std::istream> open(const Entry& e) const;
  // Throws FormatError naming the archive when `path` is not in it.
  std::unique_ptr<std::istream> open(std::string_view path) const;

  // The whole file.
  Bytes file_bytes() const { return data_; }
  // What keeps the bytes alive (null for a view).
  const std::shared_ptr<const void>& storage() const { return owner_; }

 private:
  Archive() = default;
  static Archive make(Bytes bytes, std::shared_ptr<const void> owner, std::string name);
  void parse();
  void build_index();

  struct Slot {
    uint64_t key;    // Hash::value() of the normalised name
    uint32_t index;  // into entries_
  };

  Bytes data_;
  std::shared_ptr<const void> owner_;
  std::string name_;
  std::vector<Entry> entries_;
  std::vector<std::string> normalized_;  // normalize_path(entry.name), parallel to entries_
  std::vector<Slot> index_;              // sorted by (key, index)
  std::vector<std::string> warnings_;
  uint32_t hash_offset_ = 0;
  uint64_t data_start_ = kHeaderSize;
  size_t unsigned_hashes_ = 0;
};

}  // namespace lx::bsa
