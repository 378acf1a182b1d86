// A BSA opened from arbitrary bytes: every entry looked up by name, read as a
// span and through its stream.
#include <cstddef>
#include <cstdint>
#include <istream>

#include "core/error.h"
#include "formats/bsa/archive.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    lx::bsa::Archive a = lx::bsa::Archive::view(lx::Bytes(data, size), "fuzz.bsa");
    char buf[4096];
    for (const lx::bsa::Entry& e : a.entries()) {
      (void)a.find(e.name);
      lx::Bytes b = a.bytes(e);
      volatile uint8_t sink = b.empty() ? 0 : b[b.size() - 1];
      (void)sink;
      auto in = a.open(e);
      while (in->read(buf, sizeof buf) || in->gcount() > 0) {
      }
    }
  } catch (const lx::Error&) {
  }
  return 0;
}
