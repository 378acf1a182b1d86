#include "lx/scene_renderer.h"

#include <fmt/format.h>

#include "core/error.h"
#include "raster/renderer.h"
#include "tes3/textures.h"
#include "trace/trace.h"

namespace lx::cli {

SceneRenderer::SceneRenderer(const RenderChoices& choices, const char* command) : choices_(choices) {
  if (choices_.renderer != "raster" && choices_.renderer != "trace")
    throw Error(fmt::format("{}: --renderer {}: expected raster or trace", command, choices_.renderer));
}

SceneRenderer::~SceneRenderer() = default;

image::Image SceneRenderer::render(const scene::Scene& s, const scene::Camera& camera, int width, int height,
                                   Context& ctx) {
  RenderChoices c = choices_;
  c.width = width, c.height = height;
  auto warn = [&](const std::string& w) {
    if (warned_.insert(w).second) ctx.warn(w);
  };
  image::Image out;
  if (c.renderer == "raster") {
    if (!gl_) gl_ = raster::Context::headless();
    raster::Renderer r(*gl_, s, tes3::texture_decoder());
    raster::Image img = r.render(camera, raster_options(c));
    for (const auto& w : r.warnings()) warn("raster: " + w);
    out.width = img.width, out.height = img.height;
    out.pixels = std::move(img.pixels);
  } else {
    trace::Tracer tracer(s, tes3::texture_decoder());
    trace::TraceResult r = tracer.render(camera, trace_options(c));
    for (const auto& w : tracer.warnings()) warn("trace: " + w);
    out.width = uint32_t(r.color.width), out.height = uint32_t(r.color.height);
    out.pixels = std::move(r.rgba8);
  }
  if (out.width != uint32_t(width) || out.height != uint32_t(height))
    throw Error(fmt::format("a {}x{} picture where {}x{} was asked for", out.width, out.height, width, height));
  return out;
}

}  // namespace lx::cli
