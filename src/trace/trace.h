// The CPU Monte Carlo ray tracer: Embree 3 over a scene::Scene, the shared
// light model of scene/lighting.h, sphere lights with hard or soft shadows,
// and optional diffuse bounces as a reference beyond what the game shows.
//
//   lx::trace::Tracer tracer(scene, decoder);          // builds the BVHs, decodes textures
//   lx::trace::TraceOptions o;  o.width = 1280; ...
//   TraceResult r = tracer.render(scene.camera, o, on_progress, on_pass);
//   write_png(r.rgba8) / lx::trace::write_exr(path, r.color);
//
// With shadows None the image is the rasterizer's formula evaluated per
// pixel (lighting.h: colour = base * clamp(lit) + glow, fog, clamp * 255).
// Shadows multiply each point light's term by its visibility:
//
//   Hard: one ray towards the centre, stopping at the sphere's surface.
//   Soft, AreaMode::Area: each of N samples takes a point y_j on the light
//     and adds light_term(y_j) * V_j * w_j, averaged over j, where
//     w_j = 1 / (pdf_j * Omega) is the normalised solid-angle estimator
//     (pdf_j the density of the sample's direction, Omega the solid angle of
//     the sphere). Its mean is the game's term averaged over the sphere's
//     visible solid angle, (1/Omega) * integral of light_term(y(w)) V(w) dw,
//     which for a light that is small against its distance is the unoccluded
//     centre term times the visible fraction. Cone samples have w_j = 1.
//   Soft, AreaMode::SoftShadow: light_term(centre) times the fraction of N
//     shadow rays (to sampled points) that reach the light.
//
// The physically based irradiance E = integral of Le cos(theta) dw, which is
// what the sampling formulas are for, is available through
// Tracer::irradiance() (with Le = the light's colour).
//
// Bounces K > 0 add diffuse interreflection: lit at the first hit gains
// D * (1/pi) * integral of L_in cos dw, where L_in is the radiance of the
// surface a bounce ray meets, base * lit + glow there (not clamped: light
// transport is linear; only the displayed first hit clamps). Beyond the
// first hit, point lights are estimated with next-event estimation (one
// sample per light) and bounce rays that meet a light's sphere, combined by
// multiple importance sampling with the power heuristic. Bounce rays that
// leave the scene bring nothing back.
//
// Surfaces: camera rays cull back faces unless the material is two-sided
// (shadow and bounce rays meet both sides); alpha-tested texels are
// transparent to every ray (Embree filters); blended surfaces are composited
// back to front for camera rays, are transparent to bounce rays, and block
// shadow rays only where their alpha is at least 0.5 and they are not
// additive (glows and flames cast no shadow). Texture combination: see
// surface.h.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "scene/lighting.h"
#include "scene/scene.h"
#include "scene/texture_data.h"
#include "trace/sampler.h"
#include "trace/sphere_light.h"

namespace lx::trace {

enum class Shadows { None, Hard, Soft };
enum class AreaMode { Area, SoftShadow };
// Which lights a pixel sample's shadow rays go to: Every light within reach
// gets light_samples rays; One: light_samples rays in all, each to one light
// drawn in proportion to its unshadowed light at the point (direct.cpp's
// pick_lights). Same mean; One costs a few rays however many lights reach.
enum class LightPick { Every, One };

std::string_view shadows_name(Shadows s);              // "none", "hard", "soft"
std::string_view area_mode_name(AreaMode m);           // "area", "soft-shadow"
std::string_view light_pick_name(LightPick p);         // "every", "one"
std::string_view light_sampling_name(LightSampling s); // "cone", "uniform-area"
std::string_view sequence_name(SampleSequence s);      // "sobol", "sobol-owen", "random"
std::optional<Shadows> parse_shadows(std::string_view s);
std::optional<AreaMode> parse_area_mode(std::string_view s);
std::optional<LightPick> parse_light_pick(std::string_view s);
std::optional<LightSampling> parse_light_sampling(std::string_view s);
std::optional<SampleSequence> parse_sequence(std::string_view s);

struct TraceOptions {
  int width = 640, height = 360;
  int spp = 4;             // pixel samples, stratified over the pixel (1: the pixel centre, as a rasterizer samples)
  int light_samples = 32;  // shadow rays per light per pixel sample (soft shadows)
  int bounces = 0;
  uint64_t seed = 0;
  Shadows shadows = Shadows::Soft;
  AreaMode area_mode = AreaMode::Area;
  // Soft and hard shadows at the first hit (and at bounce vertices without
  // MIS); bounce vertices that share light with MIS keep Every.
  LightPick light_pick = LightPick::Every;
  LightSampling light_sampling = LightSampling::Cone;
  SampleSequence sequence = SampleSequence::Sobol;
  std::optional<float> light_size;  // emitter radius for every light, overriding PointLight::emitter_radius
  scene::Attenuation attenuation = scene::Attenuation::Vanilla;
  // The first hit's lighting clamped to [0, 1] as Morrowind does (false:
  // only negative light is cut at 0, and FloatImage keeps values past 1).
  bool clamp_lighting = true;
  // Which lights light an object: All (every light whose influence reaches
  // the point), or the rasterizer's per-object / nearest-camera choice of at
  // most max_lights (scene::select_lights with the instance's world bounds).
  scene::LightMode light_mode = scene::LightMode::All;
  size_t max_lights = 8;
  bool sun_shadows = false;  // a hard shadow ray for the directional sun (exteriors)
  // Bounce rays that meet a light: weighted by MIS (true) or ignored, next
  // event estimation alone (false; for comparison, same mean).
  bool mis = true;
  // Colour where primary rays miss; default the fog colour with fog on, else black.
  std::optional<glm::vec3> background;
  int threads = 0;      // 0 = all
  int tile_size = 16;
  // Progressive rendering: passes of one sample per pixel; on_pass is called
  // with the image so far every `progressive_every` passes and after the last.
  // 0 renders tile by tile with every sample at once. The final image is the
  // same either way.
  int progressive_every = 0;
  // Every field: two renders with equal options (and scene and camera) make the same picture.
  bool operator==(const TraceOptions&) const = default;
};

// Rows top to bottom, 4 floats a pixel: the colour before the final clamp
// (glow can take it past 1), alpha 1.
struct FloatImage {
  int width = 0, height = 0;
  std::vector<float> rgba;
  float* at(int x, int y) { return rgba.data() + (static_cast<size_t>(y) * width + x) * 4; }
  const float* at(int x, int y) const { return rgba.data() + (static_cast<size_t>(y) * width + x) * 4; }
};

struct TraceStats {
  uint64_t primary_rays = 0;  // camera rays, with the continuations through culled and blended surfaces
  uint64_t shadow_rays = 0;
  uint64_t bounce_rays = 0;
  double seconds = 0.0;  // wall time of the render
  int samples_per_pixel = 0;
  uint64_t rays() const { return primary_rays + shadow_rays + bounce_rays; }
  double rays_per_second() const { return seconds > 0.0 ? static_cast<double>(rays()) / seconds : 0.0; }
};

struct TraceResult {
  FloatImage color;
  std::vector<uint8_t> rgba8;  // scene::to_byte of color, rows top to bottom
  TraceStats stats;
  bool cancelled = false;  // the progress callback asked to stop; the image holds what was done
};

struct TraceProgress {
  size_t tiles_done = 0, tiles_total = 0;  // over the whole render (all passes)
  int pass = 0, passes = 1;
  TraceStats stats;  // so far
};
// Called from worker threads, one call at a time; return false to stop.
using ProgressCallback = std::function<bool(const TraceProgress&)>;
// Progressive mode: the image after `samples` samples per pixel.
using PassCallback = std::function<void(const TraceResult& partial, int samples)>;

// Float image to OpenEXR (RGBA, 32-bit float, ZIP). Throws lx::IoError.
void write_exr(const std::string& path, const FloatImage& image);

class Tracer {
 public:
  // The scene must outlive the Tracer (meshes are read in place). Builds one
  // Embree scene per mesh that an instance places and one instance per
  // placement, and decodes every texture a placed material uses (RGBA8).
  Tracer(const scene::Scene& scene, scene::TextureDecoder decoder);
  ~Tracer();
  Tracer(const Tracer&) = delete;
  Tracer& operator=(const Tracer&) = delete;

  // Throws lx::Error for options out of range (sizes, counts). One render
  // at a time per Tracer (it keeps the last stats and warnings); the work
  // inside is spread over options.threads.
  TraceResult render(const scene::Camera& camera, const TraceOptions& options, const ProgressCallback& progress = {},
                     const PassCallback& on_pass = {});

  // Physically based irradiance from one light at p (normal n), with the
  // visibility of options.light_samples shadow rays through the scene:
  // (1/N) sum Le max(n.wi, 0) V / pdf, sampled as options say
  // (light_sampling, sequence, light_size, seed). `stream` picks an
  // independent sample stream. When `per_sample` is given it receives each
  // sample's value (red channel) for variance estimates.
  glm::vec3 irradiance(const glm::vec3& p, const glm::vec3& n, int light, const TraceOptions& options,
                       uint64_t stream, std::vector<float>* per_sample = nullptr) const;

  // The primary ray of pixel (x, y) at sub-pixel offset `jitter` (0..1):
  // origin, unit direction and the [tnear, tfar] the near and far planes give.
  struct Ray {
    glm::vec3 origin, dir;
    float tnear, tfar;
  };
  static Ray camera_ray(const scene::Camera& camera, int width, int height, float x, float y);
  // Four at once, as the renderer makes them (SSE); each is camera_ray's.
  static void camera_rays4(const scene::Camera& camera, int width, int height, const float* x, const float* y, Ray* out);

  // Problems met while building (bad instances, textures that failed) and
  // during the last render. Each distinct message once.
  std::vector<std::string> warnings() const;
  const TraceStats& last_stats() const { return last_stats_; }

  // For benchmarks that time raw Embree on the same scene: the top-level
  // RTCScene (an `RTCScene`, as void* so this header needs no Embree).
  void* embree_scene() const;
  // And the `TraceScene` its alpha-test filters read from their context
  // (trace_scene.h's RayContext), as void* for the same reason.
  const void* filter_scene() const;
  size_t triangle_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  TraceStats last_stats_;
};

}  // namespace lx::trace
