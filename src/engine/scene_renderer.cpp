#include "engine/scene_renderer.h"

#include <fmt/format.h>

#include "core/error.h"
#include "raster/renderer.h"
#include "tes3/textures.h"

namespace lx::engine {

std::optional<RendererKind> parse_renderer(std::string_view name) {
  if (name == "raster") return RendererKind::Raster;
  if (name == "trace") return RendererKind::Trace;
  return std::nullopt;
}

SceneRenderer::SceneRenderer(RendererKind kind, const raster::RasterOptions& raster, const trace::TraceOptions& trace)
    : kind_(kind), raster_(raster), trace_(trace) {}

SceneRenderer::~SceneRenderer() = default;

image::Image SceneRenderer::render(const scene::Scene& s, const scene::Camera& camera, int width, int height,
                                   std::vector<std::string>& warnings) {
  auto warn = [&](const std::string& w) {
    if (seen_.insert(w).second) warnings.push_back(w);
  };
  image::Image out;
  if (kind_ == RendererKind::Raster) {
    if (!gl_) gl_ = raster::Context::headless();
    raster::RasterOptions o = raster_;
    o.width = width, o.height = height;
    raster::Renderer r(*gl_, s, tes3::texture_decoder());
    raster::Image img = r.render(camera, o);
    for (const auto& w : r.warnings()) warn("raster: " + w);
    out.width = img.width, out.height = img.height;
    out.pixels = std::move(img.pixels);
  } else {
    trace::TraceOptions o = trace_;
    o.width = width, o.height = height;
    trace::Tracer tracer(s, tes3::texture_decoder());
    trace::TraceResult r = tracer.render(camera, o);
    for (const auto& w : tracer.warnings()) warn("trace: " + w);
    out.width = uint32_t(r.color.width), out.height = uint32_t(r.color.height);
    out.pixels = std::move(r.rgba8);
  }
  if (out.width != uint32_t(width) || out.height != uint32_t(height))
    throw Error(fmt::format("a {}x{} picture where {}x{} was asked for", out.width, out.height, width, height));
  return out;
}

}  // namespace lx::engine
