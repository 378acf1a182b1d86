// A file that several processes may write at once, all with the same bytes
// (the shards of lx map and lx batch writing their plan): nothing is written
// when the file holds these bytes already, and otherwise through a
// temporary file of this process's own, so that two writers never share
// one (write_file's temporary name is the same for every process).
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>

namespace lx {

// Throws IoError naming the path.
void write_file_shared(const std::filesystem::path& path, std::span<const uint8_t> bytes);

}  // namespace lx
