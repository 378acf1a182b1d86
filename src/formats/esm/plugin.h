// A TES3 plugin (.esm, .esp, .omwgame) opened as a zero-copy index.
//
// Opening walks the file once: every record header and every subrecord
// header is checked against the bytes that remain, so a bad size fails at
// once with the record's offset, type and ID in the message, and nothing is
// ever allocated from a size the file claims. What stays in memory is one
// 32-byte entry per record (offset, type, size, flags, where its ID lies,
// how many subrecords) plus an ID hash table of 4-byte slots; records and IDs
// are views into the mapped bytes, never copies.
//
//   Plugin p = Plugin::open("Morrowind.esm");
//   for (const RecordView& r : p)                    // every record after TES3
//     if (r.type() == Cell::kType) Cell c = p.load<Cell>(r);
//   if (auto r = p.find("STAT", "ex_rock_01")) ...   // case-insensitive ID
//
// Unknown record types are indexed like any other. The first record must be
// TES3; anything else (an Oblivion TES4 file, say) is refused with a message
// saying what the file starts with.
#pragma once

#include <cstdint>
#include <filesystem>
#include <iterator>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/encoding.h"
#include "core/mapped_file.h"
#include "formats/esm/header.h"
#include "formats/esm/record.h"

namespace lx::esm {

// One record in the index. Offsets into the file, not pointers, so that the
// index stays valid when the Plugin (and its mapping) moves.
struct RecordEntry {
  static constexpr uint32_t kNoId = UINT32_MAX;
  uint64_t offset;     // of the 16-byte record header
  FourCC type;
  uint32_t size;       // data size after the header
  uint32_t flags;
  uint32_t id_pos;     // the ID's first byte, from the record header; kNoId when none
  uint32_t id_size;
  uint32_t subrecords;
};
static_assert(sizeof(RecordEntry) == 32);

class Plugin {
 public:
  // Maps the file (read fallback) and indexes it. Errors name the path.
  static Plugin open(const std::filesystem::path& path, CodePage encoding = CodePage::Win1252);
  // Indexes a file already in memory; the Plugin owns it.
  static Plugin load(MappedFile file, CodePage encoding = CodePage::Win1252);
  // Indexes bytes the caller keeps alive for as long as the Plugin and every
  // view taken from it. `name` is used in messages.
  static Plugin view(Bytes bytes, std::string name, CodePage encoding = CodePage::Win1252);

  Plugin(Plugin&&) noexcept = default;
  Plugin& operator=(Plugin&&) noexcept = default;

  const std::string& name() const { return name_; }
  Bytes bytes() const { return bytes_; }
  // The code page strings are in (only the CLI and JSON output use it: the
  // library hands out the bytes as they are).
  CodePage encoding() const { return encoding_; }

  const Header& header() const { return header_; }
  RecordView header_record() const { return view_of(header_entry_); }

  // Records after the TES3 header, in file order.
  size_t size() const { return entries_.size(); }
  bool empty() const { return entries_.empty(); }
  RecordView record(size_t i) const { return view_of(entries_[i]); }  // i < size()
  const RecordEntry& entry(size_t i) const { return entries_[i]; }

  class iterator {
   public:
    using value_type = RecordView;
    using difference_type = std::ptrdiff_t;
    iterator() = default;
    iterator(const Plugin* p, size_t i) : p_(p), i_(i) {}
    RecordView operator*() const { return p_->record(i_); }
    iterator& operator++() {
      ++i_;
      return *this;
    }
    iterator operator++(int) {
      iterator t = *this;
      ++i_;
      return t;
    }
    bool operator==(const iterator& o) const { return i_ == o.i_; }
    size_t index() const { return i_; }

   private:
    const Plugin* p_ = nullptr;
    size_t i_ = 0;
  };
  iterator begin() const { return {this, 0}; }
  iterator end() const { return {this, entries_.size()}; }

  // Calls fn(const RecordView&) for each record of one type, in file order.
  template <class Fn>
  void for_each(FourCC type, Fn&& fn) const {
    for (const RecordEntry& e : entries_)
      if (e.type == type) fn(static_cast<const RecordView&>(view_of(e)));
  }

  // The record of this type and ID (ASCII case-insensitive); when a file
  // holds the same one twice, the later wins, as in the game. Records with
  // an empty ID (most exterior cells) or none (LAND) are not found this way:
  // see find_exterior_cell and find_land in decode.h.
  std::optional<RecordView> find(FourCC type, std::string_view id) const;
  std::optional<size_t> find_index(FourCC type, std::string_view id) const;

  // Records per type.
  std::map<FourCC, size_t> type_counts() const;
  // Heap bytes held by the index (entries and ID table), for the budget of
  // at most 64 bytes per record.
  size_t index_heap_bytes() const;

  // T::load(r) with errors attributed to this file.
  template <class T>
  T load(const RecordView& r) const {
    return with_file(name_, [&] { return T::load(r); });
  }

 private:
  Plugin() = default;
  void build(std::string name, CodePage encoding);
  void build_id_table();
  RecordView view_of(const RecordEntry& e) const;

  MappedFile file_;  // empty for view()
  Bytes bytes_;
  std::string name_;
  CodePage encoding_ = CodePage::Win1252;
  Header header_;
  RecordEntry header_entry_{};
  std::vector<RecordEntry> entries_;
  std::vector<uint32_t> id_slots_;  // open addressing: entry index + 1, 0 = empty
};

}  // namespace lx::esm
