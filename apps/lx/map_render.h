// One block of the world map (map::TileScheme) drawn from straight above,
// lit as the game's local map is, by the rasterizer or the ray tracer. Used
// by lx map and its benchmark.
#pragma once

#include <memory>
#include <string>

#include "formats/image/image.h"
#include "lx/cli.h"
#include "lx/render_options.h"
#include "map/scheme.h"
#include "lx/scene_renderer.h"
#include "scene/scene.h"

namespace lx::cli {

// OpenMW's local map (apps/openmw/mwrender/localmap.cpp,
// createOrthographicCamera): no fog, an ambient of 0.3 and one directional
// light of 0.7 from (-0.3, -0.3, 0.7) (from the south-west, high), and none
// of the cell's own lights. The map is lit the same at every hour.
void apply_map_lighting(scene::Scene& s);
inline constexpr const char* kMapLight =
    "as OpenMW's local map: no fog, ambient 0.3, one directional light of 0.7 from (-0.3, -0.3, 0.7) "
    "(south-west, high), no point lights";

// The orthographic camera over exactly the block's cells, north up.
scene::Camera block_camera(const scene::Scene& s, const map::TileScheme& scheme, const map::Block& b);

class BlockRenderer {
 public:
  // `choices`: renderer (raster or trace), msaa and the tracer's options.
  explicit BlockRenderer(const RenderChoices& choices) : renderer_(choices, "lx map") {}
  // The scene's lighting is replaced (apply_map_lighting) and its particles
  // baked for the camera; returns block_px x block_px RGBA, rows top down.
  image::Image render(scene::Scene& s, const map::TileScheme& scheme, const map::Block& b, Context& ctx);
  // The options that change the picture, as text for the tiles' input hash.
  std::string key() const;

 private:
  SceneRenderer renderer_;
};

}  // namespace lx::cli
