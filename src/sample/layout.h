// Placing references: numbering (the Construction Set's 1, 2, 3, ... across
// the whole file), positions and the reference rotation convention.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "formats/esm/cell.h"

namespace lx::sample {

// Quarter turns for a reference's Z rotation. A positive rz turns the model
// clockwise seen from above (its +Y towards +X; FORMATS.md 5.2).
inline constexpr float kFaceNorth = 0;             // model +Y stays +Y
inline constexpr float kFaceEast = 1.5707963f;     // +Y turned to +X
inline constexpr float kFaceSouth = 3.1415927f;    // +Y turned to -Y
inline constexpr float kFaceWest = 4.7123890f;     // +Y turned to -X

// Where a model-space offset (x, y) ends up once the model is turned by rz.
std::array<float, 2> turn(float x, float y, float rz);

class Placer {
 public:
  Placer(esm::Cell& cell, uint32_t& next_index) : cell_(cell), next_(next_index) {}
  // A new reference (this file's own, master 0); returns its index.
  uint32_t add(std::string_view id, float x, float y, float z, float rz = 0, std::optional<float> scale = {});
  // A reference at an offset from a parent at (px, py, pz) turned by prz.
  uint32_t add_on(std::string_view id, float px, float py, float pz, float prz, float dx, float dy, float dz);

 private:
  esm::Cell& cell_;
  uint32_t& next_;
};

}  // namespace lx::sample
