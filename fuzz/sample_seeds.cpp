// lx_fuzz_sample DIR: writes the sample data set into DIR (lxsample.esm,
// lxsample_patch.esp, lxsample.bsa, openmw.cfg) and every archive entry as a
// loose file under DIR/entries/ (path separators made '_'), the seeds of the
// nif and dds fuzzers.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "formats/bsa/archive.h"
#include "sample/sample.h"

int main(int argc, char** argv) {
  using namespace lx;
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s DIR\n", argv[0]);
    return 2;
  }
  try {
    const std::filesystem::path dir = argv[1];
    sample::Generated g = sample::generate();
    sample::write_generated(g, dir, {.force = true});
    bsa::Archive a = bsa::Archive::view(g.file(sample::kBsaName)->bytes, std::string(sample::kBsaName));
    std::filesystem::create_directories(dir / "entries");
    for (const bsa::Entry& e : a.entries()) {
      std::string name = e.name;
      for (char& c : name)
        if (c == '\\' || c == '/') c = '_';
      Bytes b = a.bytes(e);
      std::ofstream(dir / "entries" / name, std::ios::binary)
          .write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
    }
  } catch (const Error& e) {
    std::fprintf(stderr, "lx_fuzz_sample: %s\n", e.what());
    return 1;
  }
  return 0;
}
