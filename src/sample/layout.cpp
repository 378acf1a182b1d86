#include "sample/layout.h"

#include <cmath>
#include <string>

namespace lx::sample {

std::array<float, 2> turn(float x, float y, float rz) {
  // The reference's rotation is Rz(-rz) applied to the model.
  float c = std::cos(rz), s = std::sin(rz);
  return {x * c + y * s, -x * s + y * c};
}

uint32_t Placer::add(std::string_view id, float x, float y, float z, float rz, std::optional<float> scale) {
  esm::CellRef r;
  r.ref_num = {next_++, 0};
  r.id = std::string(id);
  r.scale = scale;
  r.pos.pos = {x, y, z};
  r.pos.rot = {0, 0, rz};
  cell_.refs.push_back(std::move(r));
  return cell_.refs.back().ref_num.index;
}

uint32_t Placer::add_on(std::string_view id, float px, float py, float pz, float prz, float dx, float dy, float dz) {
  auto [ox, oy] = turn(dx, dy, prz);
  return add(id, px + ox, py + oy, pz + dz, prz);
}

}  // namespace lx::sample
