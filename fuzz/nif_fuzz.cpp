// A NIF parsed (links checked), written back, and turned into the
// renderer's model view.
#include <cstddef>
#include <cstdint>

#include "core/error.h"
#include "formats/nif/file.h"
#include "formats/nif/model.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    lx::nif::File f = lx::nif::File::read(lx::Bytes(data, size));
    (void)f.write();
    (void)lx::nif::build_model(f);
  } catch (const lx::Error&) {
  }
  return 0;
}
