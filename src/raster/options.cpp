#include "raster/options.h"

#include "core/strings.h"

namespace lx::raster {

std::optional<scene::Attenuation> parse_attenuation(std::string_view name) {
  for (auto a : {scene::Attenuation::Vanilla, scene::Attenuation::OpenMW, scene::Attenuation::Physical,
                 scene::Attenuation::InverseSquare})
    if (iequals(name, scene::attenuation_name(a))) return a;
  return std::nullopt;
}

std::optional<scene::LightMode> parse_light_mode(std::string_view name) {
  for (auto m : {scene::LightMode::All, scene::LightMode::PerObject, scene::LightMode::NearestCamera})
    if (iequals(name, scene::light_mode_name(m))) return m;
  return std::nullopt;
}

}  // namespace lx::raster
