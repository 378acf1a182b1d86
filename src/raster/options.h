// What a frame is asked to look like, and what drawing it cost.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

#include <glm/glm.hpp>

#include "scene/lighting.h"

namespace lx::raster {

struct RasterOptions {
  int width = 1280, height = 720;
  int msaa = 1;  // samples; 0 or 1 is off, above GL_MAX_SAMPLES is clamped (with a warning)
  scene::Attenuation attenuation = scene::Attenuation::Vanilla;
  scene::LightMode light_mode = scene::LightMode::All;
  size_t max_lights = 8;  // PerObject and NearestCamera
  // In All mode, give each object only the lights whose influence sphere
  // touches its world bounds (exactly the same image: a light that misses
  // the box cannot reach a fragment inside it, but far fewer loop passes).
  bool cull_lights_per_object = true;
  // Cut large objects' bounds into up to 64 cells (about `grid_cell` units a
  // side), each with the lights that reach it; the fragment loops over its
  // cell's list. Again the same image, fewer loop passes.
  bool light_grid = true;
  float grid_cell = 256.0f;

  // Light debug: every light drawn as a ball of this radius (world units)
  // ringed by the inverted surface colour; in PerObject / NearestCamera mode
  // the lights the slot limit dropped for an object are hatched on it.
  bool debug_lights = false;
  float debug_radius = 12.0f;
  // Glow: a soft halo around each light, where the surface lies behind it.
  // PointLight::glow_radius / glow_strength override these per light.
  bool glow = false;
  float glow_radius = 32.0f, glow_strength = 0.6f;

  bool fog = true;            // the environment's fog, when it has one
  bool frustum_culling = true;
  float anisotropy = 8.0f;    // clamped to what the driver allows; 1 is off
  // Clear colour; by default the fog colour when fog is on, else black.
  std::optional<glm::vec3> background;

  // What a viewer shows of a pick: instance `highlight_instance` (index into
  // scene.instances, -1 none) outlined in kHighlightRgb over the frame, its
  // whole silhouette whatever hides it; with debug_lights, light
  // `highlight_light` (index into scene.lights, -1 none) drawn larger and
  // ringed in that colour. `wireframe` draws every triangle as lines.
  int highlight_instance = -1;
  int highlight_light = -1;
  bool wireframe = false;
};

inline constexpr uint8_t kHighlightRgb[3] = {255, 220, 0};

struct RenderStats {
  double frame_ms = 0.0;     // last frame: drawing until glFinish returned
  double readback_ms = 0.0;  // last render(): resolve and glReadPixels
  // Where a first frame's time goes: meshes uploaded and textures decoded
  // and uploaded (in total, mostly when the renderer is made), and the
  // programs compiled and linked during the last frame (part of frame_ms;
  // llvmpipe compiles a program's code at its first draw, so some of that
  // stays in the drawing).
  double setup_ms = 0.0;
  double programs_ms = 0.0;
  size_t frames = 0;
  size_t draw_calls = 0;     // last frame
  size_t triangles = 0;      // last frame, over its draws (the highlight outline not counted)
  size_t instances_culled = 0;  // last frame, by the frustum
  size_t lights_uploaded = 0;   // last frame
  size_t light_slots = 0;       // last frame: a draw's slot limit (max_lights, at most what a draw's list holds)
  size_t light_loop_passes = 0; // last frame: sum over draws of the lights a fragment loops over (grid: the cells' mean)
  size_t grid_draws = 0;        // last frame: draws that used a light grid
  size_t programs_built = 0;    // by this renderer, in total
  size_t programs_cached = 0;   // in the context's cache
  size_t textures_compressed = 0, textures_decoded = 0, textures_failed = 0;  // this scene's textures
  size_t textures_reused = 0;   // already resident in the context (another renderer loaded them)
  int msaa_samples = 1;         // used by the last frame
};

// For command lines: "vanilla" / "openmw" / "physical" and "all" /
// "per-object" / "nearest-camera" (the names scene::attenuation_name and
// scene::light_mode_name give), any case.
std::optional<scene::Attenuation> parse_attenuation(std::string_view name);
std::optional<scene::LightMode> parse_light_mode(std::string_view name);

}  // namespace lx::raster
