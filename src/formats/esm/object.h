// Every placeable record type with a model (FORMATS.md 1.5), read by one
// generic decoder: ID, display name, model, script and icon, and every other
// subrecord kept as bytes in its order, so that save() loses nothing.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "formats/esm/record.h"
#include "formats/esm/record_writer.h"

namespace lx::esm {

// A subrecord a typed record keeps as it is.
struct Field {
  FourCC tag;
  std::vector<uint8_t> data;
  bool operator==(const Field&) const = default;
};

struct Object {
  FourCC type;  // STAT, DOOR, MISC, ... (see placeable_types())
  uint32_t record_flags = 0;
  std::string id;      // NAME
  std::string name;    // FNAM (for BODY: the race)
  std::string model;   // MODL, relative to meshes\ ; empty when absent
  std::string script;  // SCRI
  std::string icon;    // ITEX
  bool deleted = false;  // DELE
  std::vector<Field> other;  // everything else (MCDT, LHDT, NPDT, NPCO, AI packages...), in order

  // The first field with this tag among `other`, or nullptr.
  const Field* find(FourCC tag) const;

  // Throws FormatError when r is not a placeable type.
  static Object load(const RecordView& r);
  void save(RecordWriter& w) const;

  static bool is_placeable(FourCC type);
  // ACTI ALCH APPA ARMO BODY BOOK CLOT CONT CREA DOOR INGR LIGH LOCK MISC NPC_ PROB REPA STAT WEAP
  static std::span<const FourCC> placeable_types();

  bool operator==(const Object&) const = default;
};

}  // namespace lx::esm
