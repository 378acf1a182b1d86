// A scene and a camera to an RGBA picture, by the rasterizer (one headless
// context kept for every picture) or the ray tracer: picture after picture
// in one process (lx map, lx batch, Python's render()).
#pragma once

#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "formats/image/image.h"
#include "raster/context.h"
#include "raster/options.h"
#include "scene/camera.h"
#include "scene/scene.h"
#include "trace/trace.h"

namespace lx::engine {

enum class RendererKind { Raster, Trace };
// "raster" | "trace"; nullopt for anything else.
std::optional<RendererKind> parse_renderer(std::string_view name);

class SceneRenderer {
 public:
  // The options' width and height are replaced by each picture's own.
  SceneRenderer(RendererKind kind, const raster::RasterOptions& raster, const trace::TraceOptions& trace);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // width x height RGBA, rows top down. A renderer's warnings are added to
  // `warnings` the first time each is seen in this renderer's life, not once
  // per picture. Throws lx::Error when no headless GL context can be made.
  image::Image render(const scene::Scene& s, const scene::Camera& camera, int width, int height,
                      std::vector<std::string>& warnings);
  RendererKind kind() const { return kind_; }

 private:
  RendererKind kind_;
  raster::RasterOptions raster_;
  trace::TraceOptions trace_;
  std::unique_ptr<raster::Context> gl_;  // made on the first raster picture
  std::set<std::string> seen_;
};

}  // namespace lx::engine
