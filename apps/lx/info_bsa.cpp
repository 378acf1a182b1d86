// lx info for Morrowind BSAs.
#include <map>

#include "core/strings.h"
#include "formats/bsa/archive.h"
#include "lx/info.h"

namespace lx::cli {

nlohmann::json info_bsa(Bytes bytes, const std::string& name) {
  bsa::Archive a = bsa::Archive::view(bytes, name);
  uint64_t data_bytes = 0, largest = 0;
  std::map<std::string, size_t> top;
  for (size_t i = 0; i < a.size(); ++i) {
    const bsa::Entry& e = a.entries()[i];
    data_bytes += e.size;
    largest = std::max<uint64_t>(largest, e.size);
    const std::string& n = a.normalized_names()[i];
    size_t sep = n.find('\\');
    ++top[sep == std::string::npos ? std::string("(top)") : printable(n.substr(0, sep))];
  }
  nlohmann::json j = {{"format", "bsa"},
                      {"version", "0x00000100"},
                      {"files", a.size()},
                      {"size", a.file_size()},
                      {"hash_offset", a.hash_offset()},
                      {"data_start", a.data_start()},
                      {"data_bytes", data_bytes},
                      {"largest_entry", largest},
                      {"folders", top},
                      {"unsigned_hash_entries", a.unsigned_hash_entries()},
                      {"warnings", a.warnings()}};
  return j;
}

}  // namespace lx::cli
