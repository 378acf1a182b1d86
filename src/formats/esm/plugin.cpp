#include "formats/esm/plugin.h"

#include <bit>

#include <fmt/format.h>

#include "core/strings.h"
#include "formats/esm/scan.h"

namespace lx::esm {

Plugin Plugin::open(const std::filesystem::path& path, CodePage encoding) {
  return load(MappedFile::open(path), encoding);
}

Plugin Plugin::load(MappedFile file, CodePage encoding) {
  Plugin p;
  p.file_ = std::move(file);
  p.bytes_ = p.file_.bytes();
  std::string name = p.file_.name();
  p.build(std::move(name), encoding);
  return p;
}

Plugin Plugin::view(Bytes bytes, std::string name, CodePage encoding) {
  Plugin p;
  p.bytes_ = bytes;
  p.build(std::move(name), encoding);
  return p;
}

namespace {

[[noreturn]] void not_tes3(Bytes b) {
  if (b.empty()) throw FormatError("empty file: not a TES3 plugin", 0);
  std::string_view head(reinterpret_cast<const char*>(b.data()), b.size() < 4 ? b.size() : 4);
  std::string what = fmt::format("not a TES3 plugin: the file starts with '{}'", printable(head));
  if (head == "TES4") what += " (a plugin for Oblivion or a later game, not Morrowind)";
  throw FormatError(what + ", expected 'TES3'", 0);
}

// One record at `pos`: header checks, then the subrecord scan.
RecordEntry index_one(Bytes bytes, size_t pos) {
  const size_t left = bytes.size() - pos;
  if (left < kRecordHeaderSize)
    throw FormatError(fmt::format("record header: needs 16 bytes, {} remain", left), pos);
  const uint8_t* p = bytes.data() + pos;
  uint32_t type, size, flags;
  std::memcpy(&type, p, 4);
  std::memcpy(&size, p + 4, 4);
  std::memcpy(&flags, p + 12, 4);
  if (size > left - kRecordHeaderSize) {
    Bytes partial = bytes.subspan(pos + kRecordHeaderSize);
    FormatError e(fmt::format("record data: needs {} bytes, {} remain", size, left - kRecordHeaderSize), pos);
    e.add_context(record_label(FourCC(type), best_effort_id(FourCC(type), partial)), pos);
    throw e;
  }
  Bytes data = bytes.subspan(pos + kRecordHeaderSize, size);
  RecordScan scan = scan_record(FourCC(type), data, pos);
  RecordEntry e{};
  e.offset = pos;
  e.type = FourCC(type);
  e.size = size;
  e.flags = flags;
  e.subrecords = scan.subrecords;
  e.id_pos = RecordEntry::kNoId;
  if (scan.has_id) {
    uint64_t at = static_cast<uint64_t>(scan.id.data() - reinterpret_cast<const char*>(p));
    if (at < RecordEntry::kNoId) {
      e.id_pos = static_cast<uint32_t>(at);
      e.id_size = static_cast<uint32_t>(scan.id.size());
    }
  }
  return e;
}

size_t id_hash(FourCC type, std::string_view id) { return IHash{}(id) ^ (type.value * 0x9E3779B97F4A7C15ull); }

}  // namespace

void Plugin::build(std::string name, CodePage encoding) {
  name_ = std::move(name);
  encoding_ = encoding;
  with_file(name_, [&] {
    const Bytes b = bytes_;
    const bool short_tes3 = !b.empty() && b.size() < 4 && std::memcmp(b.data(), "TES3", b.size()) == 0;
    if (!short_tes3 && (b.size() < 4 || std::memcmp(b.data(), "TES3", 4) != 0)) not_tes3(b);
    header_entry_ = index_one(b, 0);
    header_ = Header::load(view_of(header_entry_));
    size_t pos = kRecordHeaderSize + header_entry_.size;
    // HEDR's count is only a hint (and may be a lie): never reserve more
    // than the bytes could hold.
    size_t hint = header_.record_count;
    size_t most = (b.size() - pos) / kRecordHeaderSize;
    entries_.reserve(hint < most ? hint : most);
    while (pos < b.size()) {
      entries_.push_back(index_one(b, pos));
      pos += kRecordHeaderSize + entries_.back().size;
    }
    if (entries_.capacity() > entries_.size() + entries_.size() / 8) entries_.shrink_to_fit();
  });
  build_id_table();
}

void Plugin::build_id_table() {
  size_t with_id = 0;
  for (const RecordEntry& e : entries_) with_id += e.id_pos != RecordEntry::kNoId && e.id_size > 0;
  if (with_id == 0) return;
  size_t cap = std::bit_ceil(with_id * 2);
  id_slots_.assign(cap, 0);
  const size_t mask = cap - 1;
  for (size_t i = 0; i < entries_.size(); ++i) {
    const RecordEntry& e = entries_[i];
    if (e.id_pos == RecordEntry::kNoId || e.id_size == 0) continue;
    std::string_view id(reinterpret_cast<const char*>(bytes_.data() + e.offset + e.id_pos), e.id_size);
    for (size_t s = id_hash(e.type, id) & mask;; s = (s + 1) & mask) {
      uint32_t& slot = id_slots_[s];
      if (slot == 0) {
        slot = static_cast<uint32_t>(i + 1);
        break;
      }
      const RecordEntry& o = entries_[slot - 1];
      std::string_view oid(reinterpret_cast<const char*>(bytes_.data() + o.offset + o.id_pos), o.id_size);
      if (o.type == e.type && iequals(oid, id)) {
        slot = static_cast<uint32_t>(i + 1);  // the later record wins
        break;
      }
    }
  }
}

std::optional<size_t> Plugin::find_index(FourCC type, std::string_view id) const {
  if (id_slots_.empty() || id.empty()) return std::nullopt;
  const size_t mask = id_slots_.size() - 1;
  for (size_t s = id_hash(type, id) & mask;; s = (s + 1) & mask) {
    uint32_t slot = id_slots_[s];
    if (slot == 0) return std::nullopt;
    const RecordEntry& o = entries_[slot - 1];
    std::string_view oid(reinterpret_cast<const char*>(bytes_.data() + o.offset + o.id_pos), o.id_size);
    if (o.type == type && iequals(oid, id)) return slot - 1;
  }
}

std::optional<RecordView> Plugin::find(FourCC type, std::string_view id) const {
  if (auto i = find_index(type, id)) return record(*i);
  return std::nullopt;
}

std::map<FourCC, size_t> Plugin::type_counts() const {
  std::map<FourCC, size_t> out;
  for (const RecordEntry& e : entries_) ++out[e.type];
  return out;
}

size_t Plugin::index_heap_bytes() const {
  return entries_.capacity() * sizeof(RecordEntry) + id_slots_.capacity() * sizeof(uint32_t);
}

RecordView Plugin::view_of(const RecordEntry& e) const {
  Bytes raw = bytes_.subspan(e.offset, kRecordHeaderSize + e.size);
  std::string_view id;
  bool has = e.id_pos != RecordEntry::kNoId;
  if (has) id = std::string_view(reinterpret_cast<const char*>(raw.data() + e.id_pos), e.id_size);
  return RecordView(raw, e.offset, id, has, e.subrecords);
}

}  // namespace lx::esm
