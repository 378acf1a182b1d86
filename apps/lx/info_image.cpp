// lx info for images: placeholder until the image codecs land.
#include "core/error.h"
#include "lx/info.h"

namespace lx::cli {

nlohmann::json info_image(Bytes, const std::string&, std::string_view) {
  throw FormatError("summary not implemented yet");
}

}  // namespace lx::cli
