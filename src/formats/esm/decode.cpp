#include "formats/esm/decode.h"

namespace lx::esm {

bool has_decoder(FourCC type) {
  switch (type.value) {
    case Header::kType.value:
    case Cell::kType.value:
    case Land::kType.value:
    case Light::kType.value:
    case LandTexture::kType.value:
    case Region::kType.value:
    case GameSetting::kType.value:
    case Global::kType.value: return true;
    default: return Object::is_placeable(type);
  }
}

std::optional<TypedRecord> decode(const RecordView& r) {
  switch (r.type().value) {
    case Header::kType.value: return Header::load(r);
    case Cell::kType.value: return Cell::load(r);
    case Land::kType.value: return Land::load(r);
    case Light::kType.value: return Light::load(r);
    case LandTexture::kType.value: return LandTexture::load(r);
    case Region::kType.value: return Region::load(r);
    case GameSetting::kType.value: return GameSetting::load(r);
    case Global::kType.value: return Global::load(r);
    default:
      if (Object::is_placeable(r.type())) return Object::load(r);
      return std::nullopt;
  }
}

void save(const TypedRecord& record, RecordWriter& w) {
  std::visit([&](const auto& rec) { rec.save(w); }, record);
}

std::optional<Object> find_object(const Plugin& p, std::string_view id) {
  for (FourCC type : Object::placeable_types())
    if (auto r = p.find(type, id)) return p.load<Object>(*r);
  return std::nullopt;
}

std::optional<RecordView> find_exterior_cell(const Plugin& p, int32_t x, int32_t y) {
  std::optional<RecordView> found;
  p.for_each(Cell::kType, [&](const RecordView& r) {
    auto data = r.find("DATA");  // the header's DATA comes before any reference's
    if (!data || data->size() != 12) return;
    ByteReader b = data->reader();
    uint32_t flags = b.u32();
    int32_t gx = b.i32(), gy = b.i32();
    if (!(flags & cell_flags::kInterior) && gx == x && gy == y) found = r;
  });
  return found;
}

std::optional<RecordView> find_land(const Plugin& p, int32_t x, int32_t y) {
  std::optional<RecordView> found;
  p.for_each(Land::kType, [&](const RecordView& r) {
    auto intv = r.find("INTV");
    if (!intv || intv->size() < 8) return;
    ByteReader b = intv->reader();
    int32_t gx = b.i32(), gy = b.i32();
    if (gx == x && gy == y) found = r;
  });
  return found;
}

}  // namespace lx::esm
