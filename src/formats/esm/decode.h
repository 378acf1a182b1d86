// The typed decoders as one set: which record types have one, decoding any
// record to its typed form, and the look-ups later layers need (an object's
// model by ID, a cell's terrain by grid, an exterior cell by grid).
#pragma once

#include <optional>
#include <string_view>
#include <variant>

#include "formats/esm/cell.h"
#include "formats/esm/gamesetting.h"
#include "formats/esm/global.h"
#include "formats/esm/header.h"
#include "formats/esm/land.h"
#include "formats/esm/landtexture.h"
#include "formats/esm/light.h"
#include "formats/esm/object.h"
#include "formats/esm/plugin.h"
#include "formats/esm/region.h"

namespace lx::esm {

using TypedRecord = std::variant<Header, Cell, Land, Light, Object, LandTexture, Region, GameSetting, Global>;

// TES3, CELL, LAND, LIGH, LTEX, REGN, GMST, GLOB and every placeable type.
bool has_decoder(FourCC type);
// The typed form of r, or nullopt when its type has no decoder. LIGH gives
// a Light; the other placeable types an Object. Throws FormatError.
std::optional<TypedRecord> decode(const RecordView& r);
// Writes any typed record.
void save(const TypedRecord& record, RecordWriter& w);

// The placeable object with this ID, of whichever type (IDs share one
// namespace across types), as an Object (a LIGH too: its model is MODL).
std::optional<Object> find_object(const Plugin& p, std::string_view id);
// The last CELL of this plugin that is the exterior cell (x, y).
std::optional<RecordView> find_exterior_cell(const Plugin& p, int32_t x, int32_t y);
// The last LAND of this plugin for cell (x, y).
std::optional<RecordView> find_land(const Plugin& p, int32_t x, int32_t y);

}  // namespace lx::esm
