// The files of a map folder that do not change from map to map: the viewer
// (apps/lx/web/) and Leaflet (npm, tools/web/), built into lx by
// cmake/embed.cmake. Empty when lx was configured before `make deps`
// installed Leaflet; lx map then says so.
#pragma once

#include <cstddef>
#include <span>

namespace lx::cli {

struct WebAsset {
  const char* name;  // relative path in the map folder: "index.html", "leaflet/leaflet.js"
  const unsigned char* data;
  size_t size;
};

std::span<const WebAsset> web_assets();

}  // namespace lx::cli
