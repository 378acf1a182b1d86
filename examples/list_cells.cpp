// list_cells PLUGIN: every cell a plugin defines, one per line: interiors by
// name, exteriors by grid (and name or region when they have one), with the
// number of references each holds.
#include <cstdio>
#include <exception>

#include "formats/esm/cell.h"
#include "formats/esm/plugin.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: list_cells PLUGIN.esp\n");
    return 2;
  }
  try {
    lx::esm::Plugin plugin = lx::esm::Plugin::open(argv[1]);
    size_t cells = 0;
    for (const lx::esm::RecordView& r : plugin) {
      if (r.type() != lx::esm::Cell::kType) continue;
      lx::esm::Cell c = lx::esm::Cell::load(r);
      if (c.interior())
        std::printf("interior  %s  (%zu references)\n", c.name.c_str(), c.refs.size());
      else
        std::printf("exterior  %d,%d  %s  (%zu references)\n", c.grid_x, c.grid_y,
                    c.name.empty() ? c.region.c_str() : c.name.c_str(), c.refs.size());
      ++cells;
    }
    std::printf("%zu cells in %s\n", cells, plugin.name().c_str());
  } catch (const std::exception& e) {  // the message names the file and the byte offset
    std::fprintf(stderr, "list_cells: %s\n", e.what());
    return 1;
  }
}
