// The plugin index over arbitrary bytes, then every typed record it has a
// decoder for, and the look-ups the cell builder uses.
#include <cstddef>
#include <cstdint>

#include "core/error.h"
#include "formats/esm/decode.h"
#include "formats/esm/plugin.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace lx::esm;
  try {
    Plugin p = Plugin::view(lx::Bytes(data, size), "fuzz.esp");
    for (const RecordView& r : p) {
      try {
        (void)r.label();
        (void)r.index_id();
        (void)r.deleted();
        if (has_decoder(r.type())) (void)decode(r);
      } catch (const lx::Error&) {  // one bad record; the rest still load
      }
    }
    (void)find_object(p, "lx_box");
    (void)find_exterior_cell(p, 0, 0);
    (void)find_land(p, 0, 0);
  } catch (const lx::Error&) {
  }
  return 0;
}
