// A whole file as read-only bytes: memory-mapped where the system allows,
// read into memory otherwise (pipes, empty files, file systems without mmap).
// Movable, not copyable; the bytes live as long as the object.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

#include "core/byte_reader.h"

namespace lx {

class MappedFile {
 public:
  MappedFile() = default;
  // Throws IoError naming the path when it cannot be opened or read.
  static MappedFile open(const std::filesystem::path& path);
  // Wraps bytes already in memory (tests, generated data).
  static MappedFile from_bytes(std::vector<uint8_t> bytes, std::string name = {});

  MappedFile(MappedFile&&) noexcept;
  MappedFile& operator=(MappedFile&&) noexcept;
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  ~MappedFile();

  Bytes bytes() const { return {data_, size_}; }
  size_t size() const { return size_; }
  bool mapped() const { return mapped_; }
  const std::string& name() const { return name_; }

 private:
  const uint8_t* data_ = nullptr;
  size_t size_ = 0;
  bool mapped_ = false;
  std::vector<uint8_t> owned_;
  std::string name_;
};

// Reads a whole file into memory; throws IoError naming the path.
std::vector<uint8_t> read_file(const std::filesystem::path& path);
// Writes bytes to path through a temporary file and a rename, so a reader
// never sees half a file; throws IoError naming the path.
void write_file(const std::filesystem::path& path, std::span<const uint8_t> bytes);

}  // namespace lx
