#include "formats/esm/region.h"

#include <fmt/format.h>

namespace lx::esm {

Region Region::load(const RecordView& r) {
  Region g;
  g.record_flags = r.flags();
  for_each_subrecord(r, [&](const Subrecord& s) {
    switch (s.tag.value) {
      case FourCC("NAME").value: g.id = s.string(); break;
      case FourCC("FNAM").value: g.name = s.string(); break;
      case FourCC("WEAT").value: g.weather.assign(s.data.begin(), s.data.end()); break;
      case FourCC("BNAM").value: g.sleep_creature = s.string(); break;
      case FourCC("CNAM").value: g.map_color = s.get<uint32_t>(); break;
      case FourCC("SNAM").value: {
        ByteReader b = s.reader();
        b.require(33, "SNAM");
        RegionSound snd;
        snd.sound = std::string(b.zstring(32));
        snd.chance = b.u8();
        g.sounds.push_back(std::move(snd));
        break;
      }
      case FourCC("DELE").value: g.deleted = true; break;
      default: break;
    }
  });
  return g;
}

void Region::save(RecordWriter& w) const {
  w.begin(kType, record_flags);
  w.zstring("NAME", id);
  if (deleted) w.u32("DELE", 0);
  if (!name.empty()) w.zstring("FNAM", name);
  if (!weather.empty()) w.raw("WEAT", weather);
  if (!sleep_creature.empty()) w.zstring("BNAM", sleep_creature);
  if (map_color) w.u32("CNAM", *map_color);
  for (const RegionSound& s : sounds) {
    if (s.sound.size() > 32)
      throw RefusedError(fmt::format("region sound '{}' is longer than SNAM's 32 bytes", s.sound));
    w.begin_sub("SNAM");
    w.bytes().fixed(s.sound, 32);
    w.bytes().u8(s.chance);
    w.end_sub();
  }
  w.end();
}

}  // namespace lx::esm
