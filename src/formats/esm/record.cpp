#include "formats/esm/record.h"

#include <fmt/format.h>

#include "core/strings.h"
#include "formats/esm/scan.h"

namespace lx::esm {

std::string_view Subrecord::str() const {
  std::string_view s(reinterpret_cast<const char*>(data.data()), data.size());
  size_t nul = s.find('\0');
  return nul == std::string_view::npos ? s : s.substr(0, nul);
}

bool SubrecordCursor::next(Subrecord& out) {
  size_t left = data_.size() - pos_;
  if (left == 0) return false;
  if (left < kSubrecordHeaderSize)
    throw FormatError(fmt::format("subrecord header: needs 8 bytes, {} remain", left), file_offset());
  const uint8_t* p = data_.data() + pos_;
  uint32_t tag, size;
  std::memcpy(&tag, p, 4);
  std::memcpy(&size, p + 4, 4);
  left -= kSubrecordHeaderSize;
  if (size > left) {
    uint64_t at = file_offset() + kSubrecordHeaderSize;
    FormatError e(fmt::format("needs {} bytes, {} remain", size, left), at);
    e.add_context(subrecord_label(FourCC(tag)), at);
    throw e;
  }
  out.tag = FourCC(tag);
  out.offset = file_offset();
  out.data = data_.subspan(pos_ + kSubrecordHeaderSize, size);
  pos_ += kSubrecordHeaderSize + size;
  skip_stray_nul(data_, pos_, size);
  return true;
}

std::optional<int32_t> RecordView::index_id() const {
  std::optional<Subrecord> s = find("INDX");
  if (!s || s->size() < 4) return std::nullopt;
  return s->get<int32_t>();
}

std::optional<Subrecord> RecordView::find(FourCC tag) const {
  for (const Subrecord& s : subrecords())
    if (s.tag == tag) return s;
  return std::nullopt;
}

bool RecordView::deleted() const {
  if (flags() & record_flags::kDeleted) return true;
  // Only the record's own DELE: in a CELL, one after the first reference
  // block deletes that reference, not the cell.
  for (const Subrecord& s : subrecords()) {
    if (s.tag == FourCC("DELE")) return true;
    if (s.tag == FourCC("FRMR") || s.tag == FourCC("MVRF") || s.tag == FourCC("NAM0")) return false;
  }
  return false;
}

std::string RecordView::label() const { return record_label(type(), has_id_ ? std::optional(id_) : std::nullopt); }

std::string record_label(FourCC type, std::optional<std::string_view> id) {
  std::string s = printable(type.str());
  if (id) s += " '" + printable(*id) + "'";
  return s;
}

std::string subrecord_label(FourCC tag) { return "subrecord " + printable(tag.str()); }

FourCC id_tag(FourCC type) {
  switch (type.value) {
    case FourCC("INFO").value: return "INAM";
    case FourCC("SCPT").value: return "SCHD";
    case FourCC("TES3").value:
    case FourCC("LAND").value:
    case FourCC("SKIL").value:
    case FourCC("MGEF").value: return FourCC();
    default: return "NAME";
  }
}

std::string_view id_from_field(FourCC tag, Bytes field) {
  size_t n = field.size();
  if (tag == FourCC("SCHD") && n > 32) n = 32;
  const char* p = reinterpret_cast<const char*>(field.data());
  const void* nul = n ? std::memchr(p, 0, n) : nullptr;
  return {p, nul ? static_cast<size_t>(static_cast<const char*>(nul) - p) : n};
}

RecordScan scan_record(FourCC type, Bytes data, uint64_t record_offset) {
  RecordScan out;
  const FourCC want = id_tag(type);
  const uint8_t* p = data.data();
  const size_t end = data.size();
  size_t q = 0;
  uint32_t count = 0;
  auto fail = [&](FormatError e) {
    e.add_context(record_label(type, out.has_id ? std::optional(id_from_field(want, out.id_field)) : std::nullopt),
                  record_offset);
    throw e;
  };
  while (q < end) {
    if (end - q < kSubrecordHeaderSize) {
      fail(FormatError(fmt::format("subrecord header: needs 8 bytes, {} remain", end - q),
                       record_offset + kRecordHeaderSize + q));
    }
    uint32_t tag, size;
    std::memcpy(&tag, p + q, 4);
    std::memcpy(&size, p + q + 4, 4);
    const size_t left = end - q - kSubrecordHeaderSize;
    if (size > left) {
      uint64_t at = record_offset + kRecordHeaderSize + q + kSubrecordHeaderSize;
      FormatError e(fmt::format("needs {} bytes, {} remain", size, left), at);
      e.add_context(subrecord_label(FourCC(tag)), at);
      fail(std::move(e));
    }
    if (!out.has_id && tag == want.value && want.value != 0) {
      out.has_id = true;
      out.id_field = data.subspan(q + kSubrecordHeaderSize, size);
    }
    q += kSubrecordHeaderSize + size;
    skip_stray_nul(data, q, size);
    ++count;
  }
  out.subrecords = count;
  if (out.has_id) out.id = id_from_field(want, out.id_field);
  return out;
}

std::optional<std::string_view> best_effort_id(FourCC type, Bytes partial) {
  const FourCC want = id_tag(type);
  if (want.value == 0) return std::nullopt;
  size_t q = 0;
  while (partial.size() - q >= kSubrecordHeaderSize) {
    uint32_t tag, size;
    std::memcpy(&tag, partial.data() + q, 4);
    std::memcpy(&size, partial.data() + q + 4, 4);
    if (size > partial.size() - q - kSubrecordHeaderSize) return std::nullopt;
    if (tag == want.value) return id_from_field(want, partial.subspan(q + kSubrecordHeaderSize, size));
    q += kSubrecordHeaderSize + size;
    skip_stray_nul(partial, q, size);
  }
  return std::nullopt;
}

RecordView parse_record(Bytes bytes, uint64_t offset) {
  if (bytes.size() < kRecordHeaderSize)
    throw FormatError(fmt::format("record header: needs 16 bytes, {} remain", bytes.size()), offset);
  uint32_t type, size;
  std::memcpy(&type, bytes.data(), 4);
  std::memcpy(&size, bytes.data() + 4, 4);
  size_t left = bytes.size() - kRecordHeaderSize;
  if (size > left) {
    FormatError e(fmt::format("needs {} bytes, {} remain", size, left), offset);
    e.add_context(record_label(FourCC(type), best_effort_id(FourCC(type), bytes.subspan(kRecordHeaderSize))),
                  offset);
    throw e;
  }
  Bytes raw = bytes.subspan(0, kRecordHeaderSize + size);
  RecordScan scan = scan_record(FourCC(type), raw.subspan(kRecordHeaderSize), offset);
  return RecordView(raw, offset, scan.id, scan.has_id, scan.subrecords);
}

}  // namespace lx::esm
