// lx info for NIF files: block and root counts, what would be drawn, and
// the textures the file names.
#include <unordered_set>

#include "core/encoding.h"
#include "formats/nif/blocks.h"
#include "formats/nif/file.h"
#include "formats/nif/model.h"
#include "lx/info.h"

namespace lx::cli {

nlohmann::json info_nif(Bytes bytes, const std::string&) {
  nif::File f = nif::File::read(bytes);
  nif::Model m = nif::build_model(f);
  nlohmann::json textures = nlohmann::json::array();
  std::unordered_set<std::string> seen;
  for (const auto* src : f.all<nif::NiSourceTexture>())
    if (src->use_external && seen.insert(src->file_name).second) textures.push_back(to_utf8(src->file_name));
  return {{"format", "nif"},
          {"version", nif::version_string(nif::File::kVersion)},
          {"blocks", f.size()},
          {"roots", f.roots.size()},
          {"shapes", m.shapes.size()},
          {"triangles", m.triangle_count()},
          {"textures", textures}};
}

}  // namespace lx::cli
