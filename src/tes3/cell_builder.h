// A cell (or a block of exterior cells) into one engine-neutral scene:
// every reference's base record gives a model under meshes\, placed with
// translate x rotation (FORMATS.md 5.2) x scale; LIGH references give point
// lights (at the model's AttachLight node when it has one); LAND gives
// terrain and water. Nothing is fatal: a missing model is reported once,
// with how many references use it, and drawn as a placeholder box.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "formats/esm/cellref.h"
#include "scene/scene.h"
#include "tes3/models.h"
#include "tes3/world.h"

namespace lx::tes3 {

// "Lx Sample Hall" (an interior, any case) or "X,Y" (an exterior grid).
struct CellSpec {
  std::string name;
  std::optional<std::pair<int32_t, int32_t>> grid;
  static CellSpec parse(std::string_view text);
  std::string label() const;
};

// Exterior cells [x0, x1] x [y0, y1].
struct GridRange {
  int32_t x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool contains(int32_t x, int32_t y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
};

struct BuildOptions {
  // Exteriors: also the cells within this many grid steps (1 gives 3x3).
  int radius = 0;
  // Exteriors: these cells' references instead of radius's square, and
  // terrain and water for `terrain` only (lx map: a block of cells and the
  // ring around it, whose objects may reach into the block but whose
  // ground lies outside the picture).
  std::optional<GridRange> cells, terrain;
  // Emitter size for lights without a model (the ray tracer's sphere).
  float default_light_size = 8.0f;
  // Seconds since the cell loaded: the moment its particle systems show.
  float time = 0.0f;
  // Called on the building thread as references are placed (or skipped): (0, total) before the first, then
  // after each one, the last call (total, total); total is every reference of the cells built. Terrain and
  // water follow the last call. For a progress bar (lx view builds on a worker): keep it cheap. It may throw
  // to abandon the build, which then leaves the ModelLibrary as consistent as a finished one.
  std::function<void(size_t done, size_t total)> progress;
};

struct MissingModel {
  std::string path;   // meshes\...
  std::string cell;
  size_t references = 0;
  std::string error;  // why it could not be read
};

struct BuildReport {
  std::string cell;
  size_t references = 0;  // placed (with a model, a light, or both)
  size_t skipped = 0;     // markers, NPCs without a model, deleted bases
  std::vector<MissingModel> missing_models;
  std::map<std::string, size_t> missing_textures;  // texture -> uses
  std::map<std::string, size_t> unresolved_ids;    // lower-case ID no plugin defines -> references
  std::vector<std::string> warnings;
};

// The reference transform: Translate(pos) * Rx(-rx) * Ry(-ry) * Rz(-rz) * Scale(s).
glm::mat4 reference_transform(const esm::Transform& t, float scale, bool z_rotation_only = false);

// Throws lx::Error when the cell does not exist.
scene::Scene build_cell(const World& world, const vfs::Vfs& vfs, ModelLibrary& models, const CellSpec& spec,
                        const BuildOptions& options, BuildReport& report);

}  // namespace lx::tes3
