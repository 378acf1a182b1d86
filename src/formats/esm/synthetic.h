// A synthetic plugin the size of Morrowind.esm, written with PluginWriter:
// about 80 MiB and 48,000 records (2,500 cells holding 200,000 references,
// 1,400 LAND, 20,000 placeable objects, settings, scripts and dialogue),
// the same bytes for the same seed on every machine. `scale` shrinks every
// count in proportion (0.01 for tests).
//
// The content is made up but consistent: every reference's base ID is an
// object in the plugin, every exterior cell has its LAND right after it,
// terrain is continuous across cell edges, VTEX values name LTEX records of
// the same plugin, references are numbered 1, 2, 3, ... as the CS does.
#pragma once

#include <cstdint>
#include <map>
#include <vector>

#include "formats/esm/fourcc.h"

namespace lx::esm {

struct SyntheticOptions {
  uint64_t seed = 1;
  double scale = 1.0;  // 1.0 is Morrowind-sized; every count is scaled and kept >= 1
};

// What generate_synthetic_plugin() produces for these options.
struct SyntheticCounts {
  std::map<FourCC, size_t> records;  // per type, the TES3 header not counted
  size_t exterior_cells = 0;
  size_t interior_cells = 0;
  size_t references = 0;

  size_t total_records() const {
    size_t n = 0;
    for (auto& [t, c] : records) n += c;
    return n;
  }
};

SyntheticCounts synthetic_counts(const SyntheticOptions& options);
std::vector<uint8_t> generate_synthetic_plugin(const SyntheticOptions& options);

}  // namespace lx::esm
