// Placeholders for the format summaries of `lx info` until each codec lands.
// Each codec's owner deletes its function from here and adds info_<fmt>.cpp.
#include "core/error.h"
#include "lx/info.h"

namespace lx::cli {

nlohmann::json info_esm(Bytes, const std::string&) { throw FormatError("ESM summary not implemented yet"); }
nlohmann::json info_bsa(Bytes, const std::string&) { throw FormatError("BSA summary not implemented yet"); }
nlohmann::json info_nif(Bytes, const std::string&) { throw FormatError("NIF summary not implemented yet"); }
nlohmann::json info_image(Bytes, const std::string&, std::string_view) {
  throw FormatError("image summary not implemented yet");
}

}  // namespace lx::cli
