// Views of one record and its subrecords, pointing into bytes someone else
// owns (a Plugin's mapped file, or a buffer a RecordWriter filled). Nothing
// here copies or allocates; a view lives as long as the bytes behind it.
//
// On disk (FORMATS.md 1.1): a record is a 16-byte header (type, data size,
// an unused u32, flags) followed by subrecords, each an 8-byte header (tag,
// size) and its bytes. There is no nesting and no compression.
#pragma once

#include <cstdint>
#include <cstring>
#include <iterator>
#include <optional>
#include <string>
#include <string_view>

#include "core/byte_reader.h"
#include "core/error.h"
#include "formats/esm/fourcc.h"

namespace lx::esm {

// Record header flags (FORMATS.md 1.1).
namespace record_flags {
constexpr uint32_t kDeleted = 0x20;
constexpr uint32_t kPersistent = 0x400;
constexpr uint32_t kIgnored = 0x1000;
constexpr uint32_t kBlocked = 0x2000;
}  // namespace record_flags

constexpr size_t kRecordHeaderSize = 16;
constexpr size_t kSubrecordHeaderSize = 8;

struct Subrecord {
  FourCC tag;
  Bytes data;
  uint64_t offset = 0;  // file offset of the subrecord's 8-byte header

  uint64_t data_offset() const { return offset + kSubrecordHeaderSize; }
  size_t size() const { return data.size(); }
  // A reader whose errors name file offsets.
  ByteReader reader() const { return ByteReader(data, data_offset()); }
  // The bytes cut at the first NUL: a zstring, an unterminated string or a
  // NUL-padded char[N] all read the same way.
  std::string_view str() const;
  std::string string() const { return std::string(str()); }
  // A fixed-size value from the start of the field. Needs sizeof(T) bytes;
  // extra bytes are ignored (some editors pad fields).
  template <class T>
  T get() const {
    ByteReader r = reader();
    return r.read<T>();
  }
};

// Walks the subrecords of a record's data, checking each header and size
// against what remains (the Plugin index already did, so for its records
// this never throws; records from elsewhere get the same checks).
class SubrecordCursor {
 public:
  SubrecordCursor() = default;
  SubrecordCursor(Bytes data, uint64_t data_offset) : data_(data), base_(data_offset) {}

  // The next subrecord into `out`; false at the end of the record. Throws
  // FormatError ("subrecord FRMR at 0x..: needs 4 bytes, 2 remain") when a
  // header or a size runs past the end of the record.
  bool next(Subrecord& out);
  uint64_t file_offset() const { return base_ + pos_; }

 private:
  Bytes data_;
  uint64_t base_ = 0;
  size_t pos_ = 0;
};

// Range-for over subrecords: `for (const Subrecord& s : record.subrecords())`.
class SubrecordRange {
 public:
  class iterator {
   public:
    using value_type = Subrecord;
    using difference_type = std::ptrdiff_t;
    iterator() = default;
    explicit iterator(SubrecordCursor c) : cursor_(c) { advance(); }
    const Subrecord& operator*() const { return cur_; }
    const Subrecord* operator->() const { return &cur_; }
    iterator& operator++() {
      advance();
      return *this;
    }
    void operator++(int) { advance(); }
    bool operator==(std::default_sentinel_t) const { return done_; }

   private:
    void advance() { done_ = !cursor_.next(cur_); }
    SubrecordCursor cursor_;
    Subrecord cur_;
    bool done_ = true;
  };

  explicit SubrecordRange(SubrecordCursor c) : cursor_(c) {}
  iterator begin() const { return iterator(cursor_); }
  std::default_sentinel_t end() const { return {}; }

 private:
  SubrecordCursor cursor_;
};

class RecordView {
 public:
  RecordView() = default;
  // `raw` is the 16-byte header and the data, already checked to hold
  // exactly the size the header gives; `id` points into raw (or is empty).
  RecordView(Bytes raw, uint64_t offset, std::string_view id, bool has_id, uint32_t subrecord_count)
      : raw_(raw), offset_(offset), id_(id), has_id_(has_id), subrecords_(subrecord_count) {}

  FourCC type() const { return FourCC(u32_at(0)); }
  // Size of the data after the 16-byte header.
  uint32_t size() const { return u32_at(4); }
  uint32_t header1() const { return u32_at(8); }
  uint32_t flags() const { return u32_at(12); }
  // File offset of the record header.
  uint64_t offset() const { return offset_; }
  uint64_t data_offset() const { return offset_ + kRecordHeaderSize; }

  // The record exactly as it is on disk, header included.
  Bytes raw() const { return raw_; }
  Bytes data() const { return raw_.subspan(kRecordHeaderSize); }

  // The record's ID, in the plugin's code page: the first NAME (INAM for
  // INFO, the name in SCHD for SCPT). Empty when the record has none (LAND,
  // SKIL, MGEF, TES3) or when the NAME is empty (most exterior cells).
  std::string_view id() const { return id_; }
  bool has_id() const { return has_id_; }
  // SKIL and MGEF are keyed by an INDX number instead of a NAME.
  std::optional<int32_t> index_id() const;

  uint32_t subrecord_count() const { return subrecords_; }
  SubrecordRange subrecords() const { return SubrecordRange(cursor()); }
  SubrecordCursor cursor() const { return SubrecordCursor(data(), data_offset()); }
  // The first subrecord with this tag.
  std::optional<Subrecord> find(FourCC tag) const;

  // The Deleted flag or the record's DELE subrecord (OpenMW reads only the
  // latter); a CELL's reference-level DELE does not count.
  bool deleted() const;
  bool persistent() const { return flags() & record_flags::kPersistent; }
  bool blocked() const { return flags() & record_flags::kBlocked; }

  // "CELL 'Balmora, Guild of Mages'" (or "LAND"), for messages.
  std::string label() const;

 private:
  uint32_t u32_at(size_t at) const {
    uint32_t v;
    std::memcpy(&v, raw_.data() + at, 4);
    return v;
  }

  Bytes raw_;
  uint64_t offset_ = 0;
  std::string_view id_;
  bool has_id_ = false;
  uint32_t subrecords_ = 0;
};

// Which subrecord holds a record type's ID (NAME, INAM, SCHD), or an empty
// FourCC for types keyed otherwise.
FourCC id_tag(FourCC type);
// The ID inside that subrecord's bytes (SCHD keeps it in its first 32).
std::string_view id_from_field(FourCC tag, Bytes field);

// One record from the start of `bytes` (which may continue past it), with
// its framing checked; `offset` is where bytes[0] is in the file. For
// records built in memory; a Plugin makes its views itself.
RecordView parse_record(Bytes bytes, uint64_t offset = 0);

// "CELL 'Balmora'" (or just "LAND" without an ID), printable, for messages.
std::string record_label(FourCC type, std::optional<std::string_view> id);
// "subrecord FRMR" with the tag made printable.
std::string subrecord_label(FourCC tag);

// Calls fn(const Subrecord&) for each subrecord of r. An Error escaping
// (from fn or from the framing) gets the subrecord and the record as
// context frames: "CELL 'X' at 0x1A2B0: subrecord DATA at 0x1A2C8: ...".
template <class Fn>
void for_each_subrecord(const RecordView& r, Fn&& fn) {
  SubrecordCursor cursor = r.cursor();
  Subrecord sub;
  bool inside = false;
  try {
    for (;;) {
      inside = false;
      if (!cursor.next(sub)) break;
      inside = true;
      fn(static_cast<const Subrecord&>(sub));
    }
  } catch (Error& e) {
    if (inside) e.add_context(subrecord_label(sub.tag), sub.data_offset());
    e.add_context(r.label(), r.offset());
    throw;
  }
}

}  // namespace lx::esm
