// The options of lx render, and what they turn into: the camera, the
// rasterizer's options and the tracer's. Kept apart from the command so
// that tests check the mapping without drawing anything.
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <glm/glm.hpp>

#include "raster/options.h"
#include "scene/camera.h"
#include "scene/scene.h"
#include "trace/trace.h"

namespace lx::cli {

struct RenderChoices {
  std::string renderer = "raster";  // raster | trace | compare
  std::string out;                  // PNG
  std::string exr;                  // trace: float image
  bool window = false;              // raster: an interactive window instead of a file
  int width = 1280, height = 720;
  std::string camera, look_at;      // "X,Y,Z" in world units
  std::optional<float> fov;         // vertical, degrees
  std::string view = "auto";        // auto | top
  std::string model;                // one model instead of a cell (a VFS path or a file)
  float time = 0;                   // seconds since the cell (or model) loaded: where particle systems are
  // Light model (both renderers).
  std::string attenuation = "vanilla";
  std::string light_mode = "all";
  size_t max_lights = 8;
  bool no_fog = false;
  bool no_ambient = false;  // the cell's ambient and sun set to 0 (both renderers)
  bool no_clamp = false;    // tracer: the lighting sum is not clamped to 1
  // Rasterizer.
  int msaa = 1;
  bool debug_lights = false;
  float debug_radius = 12.0f;  // world units
  bool glow = false;
  float anisotropy = 8.0f;
  int warm_frames = 0;  // --frames: more frames after the first, timed (median in --json)
  // Ray tracer.
  std::string shadows = "soft";
  std::string area_mode = "area";
  std::string light_pick = "every";
  std::string light_sampling = "cone";
  std::string sequence = "sobol";
  int spp = 4;
  bool spp_given = false;  // --spp was on the command line (set after parsing): it caps lx view's trace
  int light_samples = 32;
  int bounces = 0;
  uint64_t seed = 0;
  std::optional<float> light_size;
  int progressive = 0;  // rewrite --out every N passes
  int threads = 0;
  int compare_tolerance = 8;  // --renderer compare: per channel, for the difference panel
};

// one_image = false (lx batch): without the options that name one picture
// or one camera (--out, --window, --camera, --look-at, --model, --frames,
// --progressive, --exr).
void add_render_options(CLI::App* cmd, RenderChoices& c, bool one_image = true);

// --no-fog and --no-ambient, applied to the scene itself: neither renderer
// has a switch of its own, the scene is the one truth (lx render, lx batch).
void apply_scene_choices(scene::Scene& s, const RenderChoices& c);

// Every choice that changes the picture (not --out, --threads or how
// progress is shown), as text for input hashes (lx batch).
std::string picture_key(const RenderChoices& c);

// "X,Y,Z" to a point; throws lx::Error naming the option otherwise.
glm::vec3 parse_point(const std::string& text, const char* option);

// --camera / --look-at, else --view's framing (scene::frame_camera); --fov
// applies to either. `framing`, when given, says what the view shows.
scene::Camera choose_camera(const scene::Scene& s, const RenderChoices& c, scene::Framing* framing = nullptr);

// Throw lx::Error for names that are not one of the choices.
raster::RasterOptions raster_options(const RenderChoices& c);
trace::TraceOptions trace_options(const RenderChoices& c);

}  // namespace lx::cli
