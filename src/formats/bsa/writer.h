// Writing Morrowind BSAs (FORMATS.md §2.4), two ways:
//
//  * pack(): from scratch, as the Construction Set does: names normalised
//    (lower case, backslashes), hashed with the game's (signed) hash,
//    duplicates refused, tables sorted by hash, data in name order.
//  * write_layout(): the low-level path that writes exactly the tables it is
//    given (names verbatim, stored hashes, data offsets). rewrite() uses it to
//    reproduce an existing archive byte for byte; tests use it to build
//    archives that pack() would refuse.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "core/byte_reader.h"
#include "core/encoding.h"
#include "formats/bsa/archive.h"
#include "formats/bsa/hash.h"

namespace lx::bsa {

struct PackEntry {
  std::string name;  // any case, '/' or '\'; bytes in the game's code page
  Bytes data;        // must stay valid until pack() returns
};

// Throws RefusedError naming the entry for a name that is empty, has a NUL,
// a drive letter or a '..' component, for two names with one hash, and for
// data too large for the format's u32 offsets.
std::vector<uint8_t> pack(std::span<const PackEntry> entries);

struct LayoutEntry {
  std::string name;  // written verbatim
  Hash hash;         // written verbatim
  uint32_t offset;   // relative to the data section
  Bytes data;
};

// Tables in the order given; names packed in that order; each entry's data
// at its offset, gaps filled with zeros. Refuses only what cannot be written
// at all (a NUL inside a name, sizes past u32).
std::vector<uint8_t> write_layout(std::span<const LayoutEntry> entries);

// The archive written back from its own entries, order and offsets: equal to
// the original file whenever its name table and data section are packed
// without gaps (as every known packer writes them).
std::vector<uint8_t> rewrite(const Archive& archive);

// Every regular file under dir, named by its path relative to dir (UTF-8 file
// names converted to `cp`). `skip`, when it names a file under dir, is left
// out (the archive being written into the folder it packs).
std::vector<uint8_t> pack_folder(const std::filesystem::path& dir, CodePage cp = CodePage::Win1252,
                                 const std::filesystem::path& skip = {});

}  // namespace lx::bsa
