// Builds records into a byte buffer: begin() writes a header with a size to
// be filled in, subrecords are appended, end() patches the size. Typed
// records' save() functions write through it, and so does anything that
// builds raw records (tests, the synthetic plugin generator).
//
//   RecordWriter w(buf);
//   w.begin("STAT");
//   w.zstring("NAME", "ex_rock_01");
//   w.zstring("MODL", "x\\ex_rock_01.nif");
//   w.end();
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "core/byte_writer.h"
#include "formats/esm/fourcc.h"
#include "formats/esm/record.h"

namespace lx::esm {

class RecordWriter {
 public:
  explicit RecordWriter(std::vector<uint8_t>& out) : out_(out), w_(out) {}

  // Starts a record. Records do not nest: begin() inside a record throws
  // std::logic_error (a programming error, not bad input).
  void begin(FourCC type, uint32_t flags = 0, uint32_t header1 = 0);
  // Ends the record; throws RefusedError when its data exceeds 4 GiB - 1.
  void end();
  bool in_record() const { return record_start_ != kNone; }

  // Whole subrecords.
  void raw(FourCC tag, Bytes data);
  void zstring(FourCC tag, std::string_view s);  // s and a NUL
  void chars(FourCC tag, std::string_view s);    // s without a NUL
  void fixed(FourCC tag, std::string_view s, size_t n);  // s padded (or cut) to n bytes
  template <class T>
  void value(FourCC tag, const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    begin_sub(tag);
    w_.put(v);
    end_sub();
  }
  void u8(FourCC tag, uint8_t v) { value(tag, v); }
  void u32(FourCC tag, uint32_t v) { value(tag, v); }
  void i32(FourCC tag, int32_t v) { value(tag, v); }
  void f32(FourCC tag, float v) { value(tag, v); }

  // A subrecord written piece by piece through bytes().
  void begin_sub(FourCC tag);
  void end_sub();
  ByteWriter& bytes() { return w_; }

  // A complete record copied as it is (for instance a RecordView's raw()).
  void copy_record(Bytes raw);

  size_t size() const { return out_.size(); }
  std::vector<uint8_t>& buffer() { return out_; }

 private:
  static constexpr size_t kNone = static_cast<size_t>(-1);
  std::vector<uint8_t>& out_;
  ByteWriter w_;
  size_t record_start_ = kNone;
  size_t sub_start_ = kNone;
};

}  // namespace lx::esm
