// lx info for this format: placeholder until its codec lands.
#include "core/error.h"
#include "lx/info.h"

namespace lx::cli {

nlohmann::json info_esm(Bytes, const std::string&) { throw FormatError("summary not implemented yet"); }

}  // namespace lx::cli
