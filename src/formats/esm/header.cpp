#include "formats/esm/header.h"

#include <fmt/format.h>

namespace lx::esm {

std::string_view file_type_name(uint32_t type) {
  switch (type) {
    case file_type::kEsp: return "esp";
    case file_type::kEsm: return "esm";
    case file_type::kEss: return "ess";
    default: return "unknown";
  }
}

Header Header::load(const RecordView& r) {
  Header h;
  h.flags = r.flags();
  bool have_hedr = false;
  for_each_subrecord(r, [&](const Subrecord& s) {
    switch (s.tag.value) {
      case FourCC("HEDR").value: {
        ByteReader b = s.reader();
        b.require(300, "HEDR");
        h.version = b.f32();
        h.file_type = b.u32();
        h.author = std::string(b.zstring(kAuthorSize));
        h.description = std::string(b.zstring(kDescriptionSize));
        h.record_count = b.u32();
        have_hedr = true;
        break;
      }
      case FourCC("MAST").value: h.masters.push_back({s.string(), 0}); break;
      case FourCC("DATA").value:
        // A DATA belongs to the MAST before it; a stray one says nothing.
        if (!h.masters.empty()) h.masters.back().size = s.get<uint64_t>();
        break;
      case FourCC("FORM").value: h.form = s.get<uint32_t>(); break;
      default: break;  // saved games add GMDT, SCRD, SCRS: not ours
    }
  });
  if (!have_hedr) {
    FormatError e("no HEDR subrecord", r.offset());
    e.add_context(r.label(), r.offset());
    throw e;
  }
  return h;
}

void Header::save(RecordWriter& w, size_t* count_at) const {
  if (author.size() > kAuthorSize)
    throw RefusedError(fmt::format("header author is {} bytes; HEDR holds {}", author.size(), kAuthorSize));
  if (description.size() > kDescriptionSize)
    throw RefusedError(
        fmt::format("header description is {} bytes; HEDR holds {}", description.size(), kDescriptionSize));
  w.begin(kType, flags);
  if (form) w.u32("FORM", *form);
  w.begin_sub("HEDR");
  ByteWriter& b = w.bytes();
  b.f32(version);
  b.u32(file_type);
  b.fixed(author, kAuthorSize);
  b.fixed(description, kDescriptionSize);
  if (count_at) *count_at = b.size();
  b.u32(record_count);
  w.end_sub();
  for (const Master& m : masters) {
    w.zstring("MAST", m.name);
    w.value<uint64_t>("DATA", m.size);
  }
  w.end();
}

}  // namespace lx::esm
