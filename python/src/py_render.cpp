// render() and frame_camera(): a Scene to an HxWx4 uint8 array through
// engine::SceneRenderer, by the rasterizer (headless EGL) or the ray tracer.
//
// One rasterizing SceneRenderer lives for the whole process, so that its GL
// context, compiled programs and resident textures serve every picture. A
// mutex keeps one raster picture at a time (the context is one), and the
// context is released from the calling thread afterwards so that the next
// picture may come from another Python thread. The tracer keeps nothing
// between pictures, so each call gets its own with the options asked for.
#include <EGL/egl.h>

#include <mutex>

#include "engine/scene_renderer.h"
#include "py_world.h"
#include "scene/camera.h"
#include "scene/particles.h"

namespace lx::python {

namespace {

std::mutex g_raster_mutex;
// Never destroyed: tearing a GL context down from a static destructor, after
// Mesa may have gone, crashes more often than not; the OS takes it at exit.
engine::SceneRenderer* g_raster = nullptr;

glm::vec3 point(const py::handle& h, const char* what) {
  auto v = h.cast<std::vector<float>>();
  if (v.size() != 3) throw py::value_error(std::string("camera '") + what + "' takes three numbers");
  return {v[0], v[1], v[2]};
}

py::dict camera_dict(const scene::Camera& c) {
  py::dict d;
  d["position"] = py::make_tuple(c.position.x, c.position.y, c.position.z);
  d["target"] = py::make_tuple(c.target.x, c.target.y, c.target.z);
  d["up"] = py::make_tuple(c.up.x, c.up.y, c.up.z);
  d["fov"] = c.fov_degrees;
  d["orthographic"] = c.orthographic;
  d["ortho_height"] = c.ortho_height;
  d["near"] = c.near_plane;
  d["far"] = c.far_plane;
  return d;
}

scene::View parse_view(const std::string& s) {
  auto v = scene::parse_view(s);
  if (!v) throw py::value_error("view is 'auto' or 'top', not '" + s + "'");
  return *v;
}

// None or "auto"/"top": framed as lx render frames it. A dict: `position`
// and `target` (world units) at least; near and far planes fitted to the
// scene unless given; the other keys as camera_dict has them.
scene::Camera camera_of(const scene::Scene& s, const py::object& camera, int width, int height) {
  float aspect = float(width) / float(height);
  if (camera.is_none()) return scene::frame_camera(s, scene::View::Auto, aspect);
  if (py::isinstance<py::str>(camera)) return scene::frame_camera(s, parse_view(camera.cast<std::string>()), aspect);
  if (!py::isinstance<py::dict>(camera)) throw py::type_error("camera is None, 'auto', 'top' or a dict");
  auto d = camera.cast<py::dict>();
  if (!d.contains("position") || !d.contains("target"))
    throw py::value_error("a camera dict needs position and target");
  float fov = d.contains("fov") ? d["fov"].cast<float>() : 60.0f;
  scene::Camera c = scene::look_at(s, point(d["position"], "position"), point(d["target"], "target"), fov);
  if (d.contains("up")) c.up = point(d["up"], "up");
  if (d.contains("orthographic")) c.orthographic = d["orthographic"].cast<bool>();
  if (d.contains("ortho_height")) c.ortho_height = d["ortho_height"].cast<float>();
  if (d.contains("near")) c.near_plane = d["near"].cast<float>();
  if (d.contains("far")) c.far_plane = d["far"].cast<float>();
  return c;
}

// Releases whatever EGL context this thread has current (see the top).
void release_egl_context() {
  EGLDisplay display = eglGetCurrentDisplay();
  if (display != EGL_NO_DISPLAY) eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
}

py::array_t<uint8_t> render(const PyScene& ps, int width, int height, const std::string& renderer,
                            const py::object& camera, int spp, uint64_t seed, int threads) {
  auto kind = engine::parse_renderer(renderer);
  if (!kind) throw py::value_error("renderer is 'raster' or 'trace', not '" + renderer + "'");
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
    throw py::value_error("width and height must be 1 to 16384");
  if (spp < 1) throw py::value_error("spp is 1 or more");
  scene::Camera cam = camera_of(ps.scene, camera, width, height);
  image::Image img;
  std::vector<std::string> warnings;
  {
    py::gil_scoped_release unlocked;
    // Particles become camera-facing quads for this camera; the Scene keeps
    // its particle sets for the next picture, so they are baked into a copy.
    std::optional<scene::Scene> baked;
    if (!ps.scene.particles.empty()) {
      baked = ps.scene;
      scene::bake_particles(*baked, cam);
    }
    const scene::Scene& s = baked ? *baked : ps.scene;
    if (*kind == engine::RendererKind::Raster) {
      std::lock_guard<std::mutex> lock(g_raster_mutex);
      if (!g_raster) g_raster = new engine::SceneRenderer(engine::RendererKind::Raster, {}, {});
      try {
        img = g_raster->render(s, cam, width, height, warnings);
      } catch (...) {
        release_egl_context();
        throw;
      }
      release_egl_context();
    } else {
      trace::TraceOptions to;
      to.spp = spp;
      to.seed = seed;
      to.threads = threads;
      engine::SceneRenderer tracer(engine::RendererKind::Trace, {}, to);
      img = tracer.render(s, cam, width, height, warnings);
    }
  }
  for (const std::string& w : warnings)
    if (PyErr_WarnEx(PyExc_RuntimeWarning, w.c_str(), 1) != 0) throw py::error_already_set();
  py::array_t<uint8_t> out({size_t(height), size_t(width), size_t{4}});
  std::memcpy(out.mutable_data(), img.pixels.data(), img.pixels.size());
  return out;
}

}  // namespace

void bind_render(py::module_& m) {
  m.def("render", &render, py::arg("scene"), py::kw_only(), py::arg("width") = 640, py::arg("height") = 360,
        py::arg("renderer") = "raster", py::arg("camera") = py::none(), py::arg("spp") = 4, py::arg("seed") = 0,
        py::arg("threads") = 0,
        "Renders a Scene to an HxWx4 uint8 RGBA array, top row first. renderer: 'raster' (OpenGL 3.3, headless "
        "EGL) or 'trace' (the CPU ray tracer; spp samples per pixel, seed, threads 0 = all). camera: None or "
        "'auto' (framed as lx render does), 'top', or a dict {'position', 'target', optional 'fov', 'up', "
        "'orthographic', 'ortho_height', 'near', 'far'} as frame_camera returns. The GIL is released while drawing.");
  m.def(
      "frame_camera",
      [](const PyScene& s, int width, int height, const std::string& view) {
        return camera_dict(scene::frame_camera(s.scene, parse_view(view), float(width) / float(height)));
      },
      py::arg("scene"), py::kw_only(), py::arg("width") = 640, py::arg("height") = 360, py::arg("view") = "auto",
      "The camera render() picks for camera=None (or 'top'), as a dict to adjust and pass back");
}

}  // namespace lx::python
