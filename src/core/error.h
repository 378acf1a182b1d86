// One exception family for everything lxengine reads or writes.
//
// An Error carries the file it is about, the byte offset where things went
// wrong (when known) and a chain of context frames, outermost first, so that
// the message reads like a path into the file:
//
//   Balmora Expanded.esp: CELL 'Balmora, Guild of Mages' at 0x1A2B0: subrecord FRMR: needs 4 bytes, 2 remain
//
// Low-level code throws with just a message and an offset; each layer above
// catches, adds its frame with add_context() and rethrows, so no layer needs
// to know what the others are called.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace lx {

class Error : public std::exception {
 public:
  struct Frame {
    std::string text;
    std::optional<uint64_t> offset;
  };

  explicit Error(std::string message, std::optional<uint64_t> offset = std::nullopt);

  const char* what() const noexcept override { return formatted_.c_str(); }

  // The message without file and context ("needs 4 bytes, 2 remain").
  const std::string& message() const { return message_; }
  // The file the error is about; empty when not known.
  const std::string& file() const { return file_; }
  // Byte offset of the failure from the start of the file, when known.
  std::optional<uint64_t> offset() const { return offset_; }
  const std::vector<Frame>& context() const { return frames_; }

  // Adds an outer context frame ("CELL 'Balmora'" at 0x1A2B0).
  Error& add_context(std::string text, std::optional<uint64_t> offset = std::nullopt);
  // Sets the file name if none is set yet (the innermost naming wins).
  Error& set_file(std::string file);
  // Sets the failure offset if none is known yet.
  Error& set_offset(uint64_t offset);

 private:
  void format();

  std::string message_;
  std::string file_;
  std::optional<uint64_t> offset_;
  std::vector<Frame> frames_;  // outermost first
  std::string formatted_;
};

// Bytes that do not follow the format.
class FormatError : public Error {
 public:
  using Error::Error;
};

// The operating system refused (open, read, write, mmap).
class IoError : public Error {
 public:
  using Error::Error;
};

// A request that lxengine refuses on purpose: a path outside the output
// folder, a size above a hard limit.
class RefusedError : public Error {
 public:
  using Error::Error;
};

// Runs fn; an Error escaping it gets `text` (and `offset`) as an outer frame.
template <class Fn>
decltype(auto) with_context(std::string_view text, std::optional<uint64_t> offset, Fn&& fn) {
  try {
    return fn();
  } catch (Error& e) {
    e.add_context(std::string(text), offset);
    throw;
  }
}

// Runs fn; an Error escaping it is attributed to `file`.
template <class Fn>
decltype(auto) with_file(std::string_view file, Fn&& fn) {
  try {
    return fn();
  } catch (Error& e) {
    e.set_file(std::string(file));
    throw;
  }
}

// "0x1A2B0"
std::string hex_offset(uint64_t offset);

}  // namespace lx
