#include "formats/esm/record_writer.h"

#include <stdexcept>

#include <fmt/format.h>

namespace lx::esm {

void RecordWriter::begin(FourCC type, uint32_t flags, uint32_t header1) {
  if (in_record()) throw std::logic_error("RecordWriter::begin inside a record");
  record_start_ = out_.size();
  w_.u32(type.value);
  w_.u32(0);
  w_.u32(header1);
  w_.u32(flags);
}

void RecordWriter::end() {
  if (!in_record() || sub_start_ != kNone) throw std::logic_error("RecordWriter::end outside a record or inside a subrecord");
  size_t size = out_.size() - record_start_ - kRecordHeaderSize;
  if (size > UINT32_MAX)
    throw RefusedError(fmt::format("record of {} bytes: the format's limit is 4 GiB - 1", size));
  w_.patch_u32(record_start_ + 4, static_cast<uint32_t>(size));
  record_start_ = kNone;
}

void RecordWriter::begin_sub(FourCC tag) {
  if (!in_record() || sub_start_ != kNone) throw std::logic_error("RecordWriter: subrecord outside a record or nested");
  sub_start_ = out_.size();
  w_.u32(tag.value);
  w_.u32(0);
}

void RecordWriter::end_sub() {
  if (sub_start_ == kNone) throw std::logic_error("RecordWriter::end_sub without begin_sub");
  size_t size = out_.size() - sub_start_ - kSubrecordHeaderSize;
  if (size > UINT32_MAX)
    throw RefusedError(fmt::format("subrecord of {} bytes: the format's limit is 4 GiB - 1", size));
  w_.patch_u32(sub_start_ + 4, static_cast<uint32_t>(size));
  sub_start_ = kNone;
}

void RecordWriter::raw(FourCC tag, Bytes data) {
  begin_sub(tag);
  w_.bytes(data);
  end_sub();
}

void RecordWriter::zstring(FourCC tag, std::string_view s) {
  begin_sub(tag);
  w_.chars(s);
  w_.u8(0);
  end_sub();
}

void RecordWriter::chars(FourCC tag, std::string_view s) {
  begin_sub(tag);
  w_.chars(s);
  end_sub();
}

void RecordWriter::fixed(FourCC tag, std::string_view s, size_t n) {
  begin_sub(tag);
  w_.fixed(s, n);
  end_sub();
}

void RecordWriter::copy_record(Bytes raw) {
  if (in_record()) throw std::logic_error("RecordWriter::copy_record inside a record");
  w_.bytes(raw);
}

}  // namespace lx::esm
