// The TES3 plugin codec (.esm, .esp, .omwgame), all of it. FORMATS.md
// section 1 is the format reference; this is the map of the code.
//
// Reading
//   Plugin (plugin.h)       a zero-copy index over a mapped file: every
//                           record's type, flags, offset, size and ID,
//                           framing checked at open; find(type, id); the
//                           decoded TES3 Header (header.h).
//   RecordView (record.h)   one record's bytes; subrecords() iterates its
//                           fields; for_each_subrecord() adds error context.
//
// Typed records (one file pair each, load() and save() side by side)
//   Header  header.h        TES3: HEDR, MAST/DATA
//   Cell    cell.h          CELL with CellRef (cellref.h): RefNum, every
//                           reference field, NAM0, MVRF/CNDT/CNAM, DELE
//   Land    land.h          LAND: heights (VHGT deltas <-> absolute), VNML,
//                           VCLR, WNAM, VTEX (swizzle undone), DATA flags
//   Light   light.h         LIGH with LHDT and its flags
//   Object  object.h        every placeable type with a model (STAT, DOOR,
//                           MISC, NPC_, ...): ID, FNAM, MODL, SCRI, ITEX,
//                           and the rest of its fields as bytes
//   LandTexture, Region, GameSetting, Global   ltex/regn/gmst/glob
//   decode.h                decode() any record to its typed form, and the
//                           look-ups: find_object (a model by ID),
//                           find_exterior_cell, find_land
//
// Writing
//   RecordWriter (record_writer.h)  builds one record
//   PluginWriter (plugin_writer.h)  a whole plugin from a header and typed
//                                   or raw records; HEDR's count filled in;
//                                   write_plugin() copies a Plugin byte for byte
//   generate_synthetic_plugin (synthetic.h)  a Morrowind-sized test plugin
//
// Strings everywhere are the plugin's code-page bytes (Windows-1252 unless
// the user says otherwise); convert with lx::to_utf8 for display or JSON.
// Errors are lx::FormatError naming the file, record, ID, subrecord and
// offset: "x.esp: CELL 'Balmora' at 0x1A2B0: subrecord FRMR at 0x1A2C8: needs
// 4 bytes, 2 remain".
#pragma once

#include "formats/esm/decode.h"
#include "formats/esm/plugin.h"
#include "formats/esm/plugin_writer.h"
#include "formats/esm/record.h"
#include "formats/esm/record_writer.h"
#include "formats/esm/synthetic.h"
