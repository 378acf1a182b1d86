// The OpenGL 3.3 rasterizer for a scene::Scene.
//
//   auto ctx = lx::raster::Context::headless();
//   lx::raster::Renderer r(*ctx, scene, decoder);
//   lx::raster::Image img = r.render(scene.camera, options);
//
// Construction uploads the meshes and the textures the materials use (each
// texture once per name per context, DXT kept compressed where the driver
// samples it). Every frame re-reads the scene's lights, environment and
// instance transforms, so the scene must outlive the renderer; between
// frames it may move lights and instances and append meshes, materials and
// instances, but what the renderer has seen (a mesh's vertices, a material,
// an instance's mesh and material) is fixed. Problems (a texture that cannot be decoded, a bad index, an
// MSAA request above the driver's limit) are reported once each in
// warnings(), and the frame is drawn anyway.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "raster/context.h"
#include "raster/image.h"
#include "raster/options.h"
#include "scene/scene.h"
#include "scene/texture_data.h"

namespace lx::raster {

struct TextureInfo {
  unsigned gl_id = 0;  // the placeholder's when failed
  uint32_t width = 0, height = 0;
  int levels = 0;
  bool compressed = false;
  uint32_t internal_format = 0;  // GL_RGBA8, or GL_COMPRESSED_RGBA_S3TC_DXTn_EXT
  bool failed = false;
};

class Renderer {
 public:
  Renderer(Context& context, const scene::Scene& scene, scene::TextureDecoder decoder);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // draw() then read(): the frame as RGBA8, top row first.
  Image render(const scene::Camera& camera, const RasterOptions& options);
  // Draws into the offscreen buffer and waits for it (glFinish); no readback.
  void draw(const scene::Camera& camera, const RasterOptions& options);
  Image read();
  // Copies the last frame to the window's framebuffer (windowed contexts).
  void present(int window_width, int window_height);

  const RenderStats& stats() const;
  const std::vector<std::string>& warnings() const;
  std::optional<TextureInfo> texture_info(const std::string& name) const;

  struct Impl;  // opaque

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace lx::raster
