// Writes whole plugins: a header, then records, typed or raw, in the order
// given. The record count in HEDR is filled in at finish().
//
//   PluginWriter out(header);               // typed header
//   out.add(stat);                          // anything with save(RecordWriter&)
//   out.add_raw(plugin.record(7));          // a record copied byte for byte
//   std::vector<uint8_t> bytes = out.finish();
//
// A plugin written back from its own index (write_plugin) is byte for byte
// the file that was read: the header and every record are copied as they
// are, HEDR's count included, even where it is wrong.
//
// Order is the caller's: FORMATS.md 1.3 gives the order the Construction Set
// expects, and cs_type_rank() below ranks types by it.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "formats/esm/header.h"
#include "formats/esm/record.h"
#include "formats/esm/record_writer.h"

namespace lx::esm {

class Plugin;

class PluginWriter {
 public:
  // The header is written now; its record count is patched at finish().
  explicit PluginWriter(const Header& header);
  // The header copied as it is (its HEDR count is left alone).
  static PluginWriter with_raw_header(const RecordView& header);
  PluginWriter(PluginWriter&& o) noexcept;
  PluginWriter& operator=(PluginWriter&&) = delete;

  // A typed record: anything with `void save(RecordWriter&) const`.
  template <class T>
  void add(const T& record) {
    RecordWriter w(out_);
    record.save(w);
    ++count_;
  }
  // A record copied byte for byte.
  void add_raw(const RecordView& r) { add_raw(r.raw()); }
  // Bytes of one complete record (checked: one record, framing valid).
  void add_raw(Bytes record);
  // A record built in place: begin/subrecords/end on the writer returned.
  RecordWriter& begin(FourCC type, uint32_t flags = 0);
  void end();

  size_t record_count() const { return count_; }
  size_t size() const { return out_.size(); }
  // Reserve for a plugin of about n bytes.
  void reserve(size_t n) { out_.reserve(n); }

  // The finished plugin. The writer is empty afterwards.
  std::vector<uint8_t> finish();

 private:
  PluginWriter() : rw_(out_) {}
  std::vector<uint8_t> out_;
  RecordWriter rw_;
  size_t count_ = 0;
  size_t count_at_ = static_cast<size_t>(-1);
};

// The plugin as it was read: header and records copied unchanged.
std::vector<uint8_t> write_plugin(const Plugin& plugin);
// The same into `out` (cleared first), reusing its capacity.
void write_plugin(const Plugin& plugin, std::vector<uint8_t>& out);

// Rank of a record type in the Construction Set's order (FORMATS.md 1.3).
// CELL, LAND and PGRD share a rank (each CELL is followed by its own LAND and
// PGRD, so sort stably); DIAL and INFO share the next; unknown types come last.
int cs_type_rank(FourCC type);

}  // namespace lx::esm
