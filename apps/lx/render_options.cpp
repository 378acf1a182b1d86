#include "lx/render_options.h"

#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

#include "core/error.h"
#include "scene/camera.h"

namespace lx::cli {

void add_render_options(CLI::App* cmd, RenderChoices& c, bool one_image) {
  cmd->add_option("--renderer", c.renderer, "raster (OpenGL), trace (CPU ray tracer) or compare (both and their difference)")
      ->check(CLI::IsMember({"raster", "trace", "compare"}));
  if (one_image) cmd->add_option("-o,--out", c.out, "Output PNG");
  if (one_image) cmd->add_flag("--window", c.window, "Open an interactive window instead (lx view's: --renderer trace or compare opens its trace or split view; needs a display)");
  cmd->add_option("--width", c.width, "Image width")->check(CLI::Range(1, 16384));
  cmd->add_option("--height", c.height, "Image height")->check(CLI::Range(1, 16384));
  if (one_image) cmd->add_option("--camera", c.camera, "Eye position X,Y,Z (world units; needs --look-at)");
  if (one_image) cmd->add_option("--look-at", c.look_at, "Point the camera looks at, X,Y,Z");
  cmd->add_option("--fov", c.fov, "Vertical field of view, degrees")->check(CLI::Range(1.0f, 170.0f));
  cmd->add_option("--view", c.view, "Framing without --camera: auto (inside interiors, above exteriors) or top (orthographic map)")
      ->check(CLI::IsMember({"auto", "top"}));
  if (one_image)
    cmd->add_option("--model", c.model,
                    "One model instead of a cell, lit as NifSkope lights it: a path the data resolves "
                    "(meshes\\x.nif) or a file");
  cmd->add_option("--time", c.time,
                  "Seconds since the cell (or --model) loaded: the moment NIF particle systems are shown at "
                  "(0: their saved state)")
      ->check(CLI::Range(0.0f, 1e6f));
  cmd->add_option("--attenuation", c.attenuation, "vanilla (Morrowind), openmw, physical, or inverse-square (no cut-off, as Cycles)");
  cmd->add_option("--light-mode", c.light_mode, "all, per-object (OpenMW's choice) or nearest-camera (the original engine's)");
  cmd->add_option("--max-lights", c.max_lights, "Lights per object in per-object and nearest-camera modes")
      ->check(CLI::Range(size_t(1), size_t(1024)));
  cmd->add_flag("--no-fog", c.no_fog, "Ignore the cell's fog");
  cmd->add_flag("--no-ambient", c.no_ambient, "Ignore the cell's ambient light and sun (light from its lights only)");
  cmd->add_flag("--no-clamp", c.no_clamp,
                "Ray tracer: keep the lighting linear past 1 instead of clamping it as Morrowind does (with --exr)");
  auto* r = "Rasterizer";
  cmd->add_option("--msaa", c.msaa, "Samples per pixel (clamped to the driver's limit)")->check(CLI::Range(1, 64))->group(r);
  cmd->add_flag("--debug-lights", c.debug_lights, "Draw every light as a ball in its colour")->group(r);
  cmd->add_option("--debug-radius", c.debug_radius, "Radius of the --debug-lights balls, world units")
      ->check(CLI::Range(0.1f, 10000.0f))->group(r);
  cmd->add_flag("--glow", c.glow, "A soft halo around each light")->group(r);
  if (one_image)
    cmd->add_option("--frames", c.warm_frames, "Draw this many more frames after the first and report the median (warm) frame time")
      ->check(CLI::Range(0, 10000))->group(r);
  cmd->add_option("--anisotropy", c.anisotropy, "Anisotropic filtering, 1 (off) to the driver's limit")
      ->check(CLI::Range(1.0f, 16.0f))->group(r);
  auto* t = "Ray tracer";
  cmd->add_option("--shadows", c.shadows, "none, hard or soft")->group(t);
  cmd->add_option("--area-mode", c.area_mode, "area (light from each sample point) or soft-shadow (centre light times the visible fraction)")->group(t);
  cmd->add_option("--light-pick", c.light_pick,
                  "every (--light-samples rays to each light) or one (--light-samples rays in all, to lights drawn by their light here)")
      ->group(t);
  cmd->add_option("--light-sampling", c.light_sampling, "cone (uniform solid angle) or uniform-area (naive, for comparison)")->group(t);
  cmd->add_option("--sequence", c.sequence, "sobol, sobol-owen or random")->group(t);
  cmd->add_option("--spp", c.spp, "Pixel samples")->check(CLI::Range(1, 65536))->group(t);
  cmd->add_option("--light-samples", c.light_samples, "Shadow rays per light per pixel sample")->check(CLI::Range(1, 65536))->group(t);
  cmd->add_option("--bounces", c.bounces, "Diffuse bounces (path tracing)")->check(CLI::Range(0, 64))->group(t);
  cmd->add_option("--seed", c.seed, "Sample seed (the image depends on it, never on the thread count)")->group(t);
  cmd->add_option("--light-size", c.light_size, "Emitter radius of every light, world units (default: from its model)")
      ->check(CLI::Range(0.0f, 100000.0f))->group(t);
  if (one_image)
    cmd->add_option("--progressive", c.progressive, "One sample per pixel a pass; rewrite --out every N passes")
        ->check(CLI::Range(0, 65536))->group(t);
  cmd->add_option("--threads", c.threads, "Worker threads (0: all cores)")->check(CLI::Range(0, 1024))->group(t);
  if (one_image)
    cmd->add_option("--exr", c.exr, "Also write the float image (OpenEXR)")->group(t);
  cmd->add_option("--compare-tolerance", c.compare_tolerance, "compare: channel difference the difference panel ignores")
      ->check(CLI::Range(0, 255))->group(t);
}

void apply_scene_choices(scene::Scene& s, const RenderChoices& c) {
  if (c.no_fog) s.environment.fog = false;
  if (c.no_ambient) s.environment.ambient = s.environment.sun_color = glm::vec3(0.0f);
}

std::string picture_key(const RenderChoices& c) {
  return fmt::format(
      "{} {}x{} cam '{}' '{}' fov {} view {} time {} att {} mode {} max {} fog {} amb {} clamp {} msaa {} debug {} {} "
      "glow {} aniso {} shadows {} area {} pick {} sampling {} seq {} spp {} ls {} bounces {} seed {} size {}",
      c.renderer, c.width, c.height, c.camera, c.look_at, c.fov.value_or(-1.0f), c.view, c.time, c.attenuation,
      c.light_mode, c.max_lights, !c.no_fog, !c.no_ambient, !c.no_clamp, c.msaa, c.debug_lights, c.debug_radius, c.glow,
      c.anisotropy, c.shadows, c.area_mode, c.light_pick, c.light_sampling, c.sequence, c.spp, c.light_samples, c.bounces, c.seed,
      c.light_size.value_or(-1.0f));
}

glm::vec3 parse_point(const std::string& text, const char* option) {
  glm::vec3 p;
  size_t start = 0;
  for (int i = 0; i < 3; ++i) {
    size_t comma = text.find(',', start);
    if ((i < 2) != (comma != std::string::npos))
      throw Error(fmt::format("{} '{}': expected three numbers X,Y,Z", option, text));
    std::string part = text.substr(start, i < 2 ? comma - start : std::string::npos);
    while (!part.empty() && part.front() == ' ') part.erase(part.begin());
    while (!part.empty() && part.back() == ' ') part.pop_back();
    char* end = nullptr;
    p[i] = std::strtof(part.c_str(), &end);
    if (part.empty() || end != part.c_str() + part.size() || !std::isfinite(p[i]))
      throw Error(fmt::format("{} '{}': '{}' is not a number", option, text, part));
    start = comma + 1;
  }
  return p;
}

scene::Camera choose_camera(const scene::Scene& s, const RenderChoices& c, scene::Framing* framing) {
  if (!c.camera.empty() || !c.look_at.empty()) {
    if (!c.camera.empty()) parse_point(c.camera, "--camera");  // a malformed one is the first thing to say
    if (c.camera.empty() || c.look_at.empty()) throw Error("--camera and --look-at go together");
    glm::vec3 eye = parse_point(c.camera, "--camera"), target = parse_point(c.look_at, "--look-at");
    if (glm::distance(eye, target) < 1e-3f) throw Error("--camera and --look-at are the same point");
    if (framing) framing->description = "the camera given";
    return scene::look_at(s, eye, target, c.fov.value_or(60.0f));
  }
  scene::View view = *scene::parse_view(c.view);
  scene::Camera cam = scene::frame_camera(s, view, float(c.width) / float(c.height), framing);
  if (c.fov && !cam.orthographic) cam.fov_degrees = *c.fov;
  return cam;
}

namespace {

template <typename T, typename Parse>
T choice(const std::string& value, const char* option, const char* names, Parse parse) {
  auto v = parse(value);
  if (!v) throw Error(fmt::format("{} '{}': expected one of {}", option, value, names));
  return *v;
}

}  // namespace

raster::RasterOptions raster_options(const RenderChoices& c) {
  raster::RasterOptions o;
  o.width = c.width;
  o.height = c.height;
  o.msaa = c.msaa;
  o.attenuation = choice<scene::Attenuation>(c.attenuation, "--attenuation", "vanilla, openmw, physical, inverse-square",
                                             raster::parse_attenuation);
  o.light_mode = choice<scene::LightMode>(c.light_mode, "--light-mode", "all, per-object, nearest-camera",
                                          raster::parse_light_mode);
  o.max_lights = c.max_lights;
  o.fog = !c.no_fog;
  o.debug_lights = c.debug_lights;
  o.debug_radius = c.debug_radius;
  o.glow = c.glow;
  o.anisotropy = c.anisotropy;
  return o;
}

trace::TraceOptions trace_options(const RenderChoices& c) {
  trace::TraceOptions o;
  raster::RasterOptions shared = raster_options(c);
  o.width = c.width;
  o.height = c.height;
  o.attenuation = shared.attenuation;
  o.light_mode = shared.light_mode;
  o.max_lights = c.max_lights;
  o.shadows = choice<trace::Shadows>(c.shadows, "--shadows", "none, hard, soft", trace::parse_shadows);
  o.area_mode = choice<trace::AreaMode>(c.area_mode, "--area-mode", "area, soft-shadow", trace::parse_area_mode);
  o.light_pick = choice<trace::LightPick>(c.light_pick, "--light-pick", "every, one", trace::parse_light_pick);
  o.light_sampling = choice<trace::LightSampling>(c.light_sampling, "--light-sampling", "cone, uniform-area",
                                                  trace::parse_light_sampling);
  o.sequence = choice<trace::SampleSequence>(c.sequence, "--sequence", "sobol, sobol-owen, random", trace::parse_sequence);
  o.spp = c.spp;
  o.light_samples = c.light_samples;
  o.bounces = c.bounces;
  o.seed = c.seed;
  o.light_size = c.light_size;
  o.clamp_lighting = !c.no_clamp;
  o.progressive_every = c.progressive;
  o.threads = c.threads;
  return o;
}

}  // namespace lx::cli
