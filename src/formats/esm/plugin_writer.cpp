#include "formats/esm/plugin_writer.h"

#include <array>
#include <stdexcept>

#include <fmt/format.h>

#include "formats/esm/plugin.h"

namespace lx::esm {

PluginWriter::PluginWriter(const Header& header) : rw_(out_) { header.save(rw_, &count_at_); }

PluginWriter PluginWriter::with_raw_header(const RecordView& header) {
  if (header.type() != Header::kType)
    throw FormatError(fmt::format("{} is not a TES3 header record", header.label()), header.offset());
  PluginWriter p;
  p.out_.assign(header.raw().begin(), header.raw().end());
  return p;
}

PluginWriter::PluginWriter(PluginWriter&& o) noexcept
    : out_(std::move(o.out_)), rw_(out_), count_(o.count_), count_at_(o.count_at_) {}

void PluginWriter::add_raw(Bytes record) {
  RecordView r = parse_record(record);
  if (r.raw().size() != record.size())
    throw FormatError(fmt::format("{}: {} bytes given for a record of {}", r.label(), record.size(), r.raw().size()));
  rw_.copy_record(record);
  ++count_;
}

RecordWriter& PluginWriter::begin(FourCC type, uint32_t flags) {
  rw_.begin(type, flags);
  return rw_;
}

void PluginWriter::end() {
  rw_.end();
  ++count_;
}

std::vector<uint8_t> PluginWriter::finish() {
  if (rw_.in_record()) throw std::logic_error("PluginWriter::finish inside a record");
  if (count_at_ != static_cast<size_t>(-1)) {
    if (count_ > UINT32_MAX) throw RefusedError(fmt::format("{} records: HEDR counts at most 2^32 - 1", count_));
    ByteWriter(out_).patch_u32(count_at_, static_cast<uint32_t>(count_));
  }
  count_ = 0;
  count_at_ = static_cast<size_t>(-1);
  return std::move(out_);
}

std::vector<uint8_t> write_plugin(const Plugin& plugin) {
  std::vector<uint8_t> out;
  write_plugin(plugin, out);
  return out;
}

void write_plugin(const Plugin& plugin, std::vector<uint8_t>& out) {
  out.clear();
  out.reserve(plugin.bytes().size());
  RecordWriter w(out);
  w.copy_record(plugin.header_record().raw());
  for (const RecordView& r : plugin) w.copy_record(r.raw());
}

int cs_type_rank(FourCC type) {
  static constexpr std::array<FourCC, 38> kOrder = {
      "TES3", "GMST", "GLOB", "CLAS", "FACT", "RACE", "SOUN", "SKIL", "MGEF", "SCPT",
      "REGN", "BSGN", "SSCR", "LTEX", "SPEL", "STAT", "DOOR", "MISC", "WEAP", "CONT",
      "CREA", "BODY", "LIGH", "ENCH", "NPC_", "ARMO", "CLOT", "REPA", "ACTI", "APPA",
      "LOCK", "PROB", "INGR", "BOOK", "ALCH", "LEVI", "LEVC", "CELL"};
  const int n = static_cast<int>(kOrder.size());
  if (type == FourCC("LAND") || type == FourCC("PGRD")) return n - 1;  // with their CELL
  for (int i = 0; i < n; ++i)
    if (kOrder[static_cast<size_t>(i)] == type) return i;
  if (type == FourCC("SNDG")) return n;
  if (type == FourCC("DIAL") || type == FourCC("INFO")) return n + 1;
  return n + 2;
}

}  // namespace lx::esm
