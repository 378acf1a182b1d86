// render_cell OPENMW_CFG CELL OUT.png [raster|trace]: one cell of the data an
// openmw.cfg names, framed as lx render frames it, drawn headless by the
// rasterizer (default) or the ray tracer.
#include <cstdio>
#include <exception>
#include <fstream>

#include "engine/cell_scene.h"
#include "engine/scene_renderer.h"
#include "formats/image/raster_writer.h"
#include "scene/camera.h"

int main(int argc, char** argv) {
  if (argc < 4 || argc > 5) {
    std::fprintf(stderr, "usage: render_cell OPENMW_CFG CELL OUT.png [raster|trace]\n");
    return 2;
  }
  try {
    lx::engine::DataSources sources;
    sources.openmw_cfg = argv[1];
    lx::engine::Diagnostics diag;
    lx::engine::BuiltScene built = lx::engine::build_cell_scene(sources, argv[2], {}, diag);
    for (const std::string& w : diag.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    for (const std::string& e : diag.errors) std::fprintf(stderr, "error: %s\n", e.c_str());

    const int width = 320, height = 180;
    lx::scene::Camera camera = lx::scene::frame_camera(built.scene, lx::scene::View::Auto, float(width) / height);
    auto kind = lx::engine::parse_renderer(argc == 5 ? argv[4] : "raster");
    if (!kind) {
      std::fprintf(stderr, "render_cell: the renderer is raster or trace\n");
      return 2;
    }
    lx::trace::TraceOptions trace;
    trace.spp = 2;
    lx::engine::SceneRenderer renderer(*kind, {}, trace);
    std::vector<std::string> warnings;
    lx::image::Image img = renderer.render(built.scene, camera, width, height, warnings);
    std::vector<uint8_t> png = lx::image::encode_png(img);
    std::ofstream(argv[3], std::ios::binary).write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size()));
    std::printf("%s: %zu instances, %zu lights, %ux%u\n", argv[3], built.scene.instances.size(), built.scene.lights.size(),
                img.width, img.height);
    return diag.errors.empty() ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "render_cell: %s\n", e.what());
    return 1;
  }
}
