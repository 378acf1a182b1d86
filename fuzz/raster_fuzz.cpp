// The same bytes decoded as a TGA and as a BMP (TGA has no magic, so every
// input is a candidate for both).
#include <cstddef>
#include <cstdint>

#include "core/error.h"
#include "formats/image/raster_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace lx::image;
  const lx::Bytes bytes(data, size);
  for (RasterFormat f : {RasterFormat::Tga, RasterFormat::Bmp}) {
    try {
      RasterInfo info;
      (void)decode_raster(f, bytes, "fuzz", &info);
    } catch (const lx::Error&) {
    }
  }
  return 0;
}
