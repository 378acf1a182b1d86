// The Assimp path (models.h: parse_with_assimp) in its pieces, for the tests
// and the fuzz target.
//
// parse_with_assimp runs import_with_assimp in a worker process
// (assimp_worker.h) and rebuilds the model here from encode_model's bytes:
// Debian's Assimp 5.2.5 has memory errors on malformed files, and one bad
// model must become an error, not the end of the process.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "tes3/assimp_worker.h"
#include "tes3/models.h"

namespace lx::tes3 {

// parse_with_assimp (models.h) with the worker's limits given.
ParsedModel parse_with_assimp(std::span<const uint8_t> bytes, const std::string& name, const WorkerLimits& limits);

// Imports in this process: a crash inside Assimp is this process's crash.
ParsedModel import_with_assimp(std::span<const uint8_t> bytes, const std::string& name);

// What parse_with_assimp sends from the worker: the shapes' fields that
// import_with_assimp sets (mesh, the material's colours, alpha and sidedness,
// texture file names), the texture names of
// every material, and the error. A field the importer starts to set must
// be added here too.
std::string encode_model(const ParsedModel& model);
// The model back; bounds are computed afresh. Bytes that are not what
// encode_model wrote give a model with error set (never a throw, never an
// allocation larger than the bytes can hold).
ParsedModel decode_model(std::string_view bytes, const std::string& name);

}  // namespace lx::tes3
