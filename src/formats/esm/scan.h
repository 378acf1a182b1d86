// The framing check shared by the Plugin index and parse_record: one pass
// over a record's subrecords that validates every size and notes the ID.
// Internal to the esm layer.
#pragma once

#include <optional>
#include <string_view>

#include "formats/esm/record.h"

namespace lx::esm {

// MultiMark.esp (and OpenMW, which tolerates it) has empty strings written
// as a size-0 field followed by a stray NUL. No tag starts with a NUL, so
// skipping that byte after an empty field cannot misread a valid record.
inline void skip_stray_nul(Bytes data, size_t& pos, uint32_t size) {
  if (size == 0 && pos < data.size() && data[pos] == 0) ++pos;
}

struct RecordScan {
  uint32_t subrecords = 0;
  bool has_id = false;
  Bytes id_field;       // the whole ID subrecord's bytes
  std::string_view id;  // the ID within them
};

// Checks every subrecord header and size in `data` (a record's bytes after
// its 16-byte header at `record_offset`). Throws FormatError naming the
// record (with its ID when it was read before the failure) and the subrecord.
RecordScan scan_record(FourCC type, Bytes data, uint64_t record_offset);

// The ID of a record whose bytes are cut short, for an error message: what
// the intact subrecords at the start give, or nullopt.
std::optional<std::string_view> best_effort_id(FourCC type, Bytes partial);

}  // namespace lx::esm
