#include "lx/world_options.h"

#include "core/error.h"
#include "sample/sample.h"

namespace lx::cli {

void add_cell_options(CLI::App* cmd, CellOptions& o, bool optional_cell) {
  auto* c = cmd->add_option("--cell", o.cell, "Interior name (any case) or exterior grid X,Y");
  if (!optional_cell) c->required();
  cmd->add_option("--radius", o.build.radius, "Exteriors: also the cells this many steps around (1 gives 3x3)")
      ->check(CLI::Range(0, 8));
}

tes3::CellSpec cell_spec(const CellOptions& o, const LoadedWorld& lw) {
  if (!o.cell.empty()) return tes3::CellSpec::parse(from_utf8(o.cell, lw.encoding));
  if (lw.sample) return tes3::CellSpec::parse(sample::kHallName);
  throw Error("--cell is required with data options");
}

}  // namespace lx::cli
