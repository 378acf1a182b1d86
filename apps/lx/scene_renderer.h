// lx map's and lx batch's renderer: the engine's SceneRenderer
// (src/engine/scene_renderer.h) made from the render options, its warnings
// printed once per process.
#pragma once

#include <memory>
#include <string>

#include "engine/scene_renderer.h"
#include "formats/image/image.h"
#include "lx/cli.h"
#include "lx/render_options.h"
#include "scene/scene.h"

namespace lx::cli {

class SceneRenderer {
 public:
  // `choices.renderer` is raster or trace (throws lx::Error otherwise).
  explicit SceneRenderer(const RenderChoices& choices, const char* command);
  // width x height RGBA, rows top down.
  image::Image render(const scene::Scene& s, const scene::Camera& camera, int width, int height, Context& ctx);
  const RenderChoices& choices() const { return choices_; }

 private:
  RenderChoices choices_;
  std::unique_ptr<engine::SceneRenderer> renderer_;
};

}  // namespace lx::cli
