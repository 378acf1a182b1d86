// A scene and a camera to an RGBA picture, by the rasterizer (one headless
// context kept for every picture) or the ray tracer: what lx map and
// lx batch render with, picture after picture in one process.
#pragma once

#include <memory>
#include <set>
#include <string>

#include "formats/image/image.h"
#include "lx/cli.h"
#include "lx/render_options.h"
#include "raster/context.h"
#include "scene/scene.h"

namespace lx::cli {

class SceneRenderer {
 public:
  // `choices.renderer` is raster or trace (throws lx::Error otherwise).
  explicit SceneRenderer(const RenderChoices& choices, const char* command);
  ~SceneRenderer();
  // width x height RGBA, rows top down. A renderer's warnings are printed
  // once per process, not once per picture.
  image::Image render(const scene::Scene& s, const scene::Camera& camera, int width, int height, Context& ctx);
  const RenderChoices& choices() const { return choices_; }

 private:
  RenderChoices choices_;
  std::unique_ptr<raster::Context> gl_;  // made on the first raster picture
  std::set<std::string> warned_;
};

}  // namespace lx::cli
