// lx info for TES3 plugins: the header and how many records the file holds.
#include <fmt/format.h>

#include "core/encoding.h"
#include "formats/esm/plugin.h"
#include "lx/info.h"

namespace lx::cli {

nlohmann::json info_esm(Bytes bytes, const std::string& name) {
  esm::Plugin p = esm::Plugin::view(bytes, name);
  const esm::Header& h = p.header();
  nlohmann::json masters = nlohmann::json::array();
  for (const esm::Master& m : h.masters) masters.push_back({{"name", to_utf8(m.name)}, {"size", m.size}});
  return {{"format", "esm"},
          // shortest decimal: 1.3 rather than 1.2999999523
          {"version", std::stod(fmt::format("{}", h.version))},
          {"type", std::string(esm::file_type_name(h.file_type))},
          {"author", to_utf8(h.author)},
          {"description", to_utf8(h.description)},
          {"masters", masters},
          {"records", p.size()}};
}

}  // namespace lx::cli
