// Models through the Assimp path (Collada, OBJ, glTF), as ModelLibrary reads
// them: the format is told from the bytes (the seeds are whole files), the
// Collada text preparation runs here, the import in the worker process, and
// the worker's answer is rebuilt here. The same bytes also go to the
// decoder of the worker's answers, which must refuse anything it did not
// write. A crash of Assimp inside the worker is an error, not a finding.
//
// LX_FUZZ_MODEL_IN_PROCESS=1 imports in the fuzzer's own process instead, so
// that Assimp's own crashes are found and kept (run it with -fork=1
// -ignore_crashes=1 to collect many; docs/RELIABILITY.md).
// LX_FUZZ_MODEL_VERBOSE=1 prints each input's error, to tell a refusal
// from a worker that crashed or was stopped.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "tes3/collada_text.h"
#include "tes3/models_assimp.h"

namespace {
bool g_in_process = false;
bool g_verbose = false;

const char* name_for(std::string_view s) {
  if (s.substr(0, 4) == "glTF") return "fuzz.glb";
  if (s.find("<COLLADA") != std::string_view::npos || s.find("<?xml") != std::string_view::npos) return "fuzz.dae";
  size_t first = s.find_first_not_of(" \t\r\n");
  if (first != std::string_view::npos && s[first] == '{') return "fuzz.gltf";
  return "fuzz.obj";
}
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const char* env = std::getenv("LX_FUZZ_MODEL_IN_PROCESS");
  g_in_process = env && *env && *env != '0';
  const char* verbose = std::getenv("LX_FUZZ_MODEL_VERBOSE");
  g_verbose = verbose && *verbose && *verbose != '0';
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace lx::tes3;
  std::string_view text(reinterpret_cast<const char*>(data), size);
  (void)prepare_collada(text);
  (void)decode_model(text, "fuzz.wire");
  std::span<const uint8_t> bytes(data, size);
  // Under libFuzzer's 10 s -timeout, the worker's own limit must be shorter.
  ParsedModel m = g_in_process ? import_with_assimp(bytes, name_for(text))
                               : parse_with_assimp(bytes, name_for(text), {.timeout = std::chrono::seconds(5)});
  if (g_verbose) std::fprintf(stderr, "model: %s\n", m.ok() ? "ok" : m.error.c_str());
  if (m.ok())
    for (const ModelShape& s : m.shapes)
      for (uint32_t i : s.mesh.indices)
        if (i >= s.mesh.positions.size()) std::abort();  // an index past its vertices got through
  return 0;
}
