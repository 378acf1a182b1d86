// A DDS header and layout parsed, then every level of every face decoded.
#include <cstddef>
#include <cstdint>

#include "core/error.h"
#include "formats/image/dds_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    lx::image::DdsFile f = lx::image::parse_dds(lx::Bytes(data, size));
    (void)f.gl_format();
    for (size_t i = 0; i < f.faces.size(); ++i) (void)lx::image::decode_face(f, i);
  } catch (const lx::Error&) {
  }
  return 0;
}
