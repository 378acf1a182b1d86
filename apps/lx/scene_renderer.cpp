#include "lx/scene_renderer.h"

#include <fmt/format.h>

#include "core/error.h"

namespace lx::cli {

SceneRenderer::SceneRenderer(const RenderChoices& choices, const char* command) : choices_(choices) {
  std::optional<engine::RendererKind> kind = engine::parse_renderer(choices_.renderer);
  if (!kind) throw Error(fmt::format("{}: --renderer {}: expected raster or trace", command, choices_.renderer));
  renderer_ = std::make_unique<engine::SceneRenderer>(*kind, raster_options(choices_), trace_options(choices_));
}

image::Image SceneRenderer::render(const scene::Scene& s, const scene::Camera& camera, int width, int height,
                                   Context& ctx) {
  std::vector<std::string> warnings;
  image::Image img = renderer_->render(s, camera, width, height, warnings);
  for (const std::string& w : warnings) ctx.warn(w);
  return img;
}

}  // namespace lx::cli
