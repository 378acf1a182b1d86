#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <mutex>
#include <set>

#include <immintrin.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "core/error.h"
#include "trace/integrator.h"
#include "trace/render_context.h"
#include "trace/trace.h"
#include "trace/trace_scene.h"

namespace lx::trace {

struct Tracer::Impl {
  Impl(const scene::Scene& s, const scene::TextureDecoder& d) : scene(s, d) {}
  TraceScene scene;
  mutable std::mutex warn_mutex;
  std::vector<std::string> render_warnings;
};

namespace {

using Clock = std::chrono::steady_clock;

void check_options(const TraceOptions& o) {
  auto range = [](const char* what, long long v, long long lo, long long hi) {
    if (v < lo || v > hi)
      throw Error(std::string("trace option ") + what + " is " + std::to_string(v) + ", expected " +
                  std::to_string(lo) + ".." + std::to_string(hi));
  };
  range("width", o.width, 1, 16384);
  range("height", o.height, 1, 16384);
  range("spp", o.spp, 1, 1 << 20);
  range("light_samples", o.light_samples, 1, 1 << 16);
  range("bounces", o.bounces, 0, 64);
  range("threads", o.threads, 0, 4096);
  range("tile_size", o.tile_size, 1, 4096);
  range("progressive_every", o.progressive_every, 0, 1 << 20);
  if (static_cast<uint64_t>(o.spp) * static_cast<uint64_t>(o.light_samples) > (1ull << 32))
    throw Error("trace options spp * light_samples exceed 2^32 samples per pixel and light");
  if (o.light_size && (!std::isfinite(*o.light_size) || *o.light_size < 0.0f))
    throw Error("trace option light_size must be a finite size of 0 or more");
}

struct CameraFrame {
  glm::vec3 forward, right, up;
  float tan_half = 0.0f;  // of the vertical field of view
  bool fixed_up = false;
};

CameraFrame camera_frame(const scene::Camera& c) {
  CameraFrame f;
  glm::vec3 d = c.target - c.position;
  if (!(glm::length(d) > 0.0f) || !std::isfinite(glm::length(d))) throw Error("camera target equals its position");
  f.forward = glm::normalize(d);
  glm::vec3 up = c.up;
  glm::vec3 r = glm::cross(f.forward, up);
  if (!(glm::length(r) > 1e-6f * std::max(glm::length(up), 1e-30f))) {
    // Looking straight along the up vector: any perpendicular will do.
    f.fixed_up = true;
    up = std::abs(f.forward.z) < 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
    r = glm::cross(f.forward, up);
  }
  f.right = glm::normalize(r);
  f.up = glm::cross(f.right, f.forward);
  f.tan_half = std::tan(glm::radians(c.fov_degrees) * 0.5f);
  return f;
}

void check_camera(const scene::Camera& c) {
  if (!c.orthographic && !(c.fov_degrees > 0.0f && c.fov_degrees < 180.0f))
    throw Error("camera field of view must be between 0 and 180 degrees, is " + std::to_string(c.fov_degrees));
  if (c.orthographic && !(c.ortho_height > 0.0f)) throw Error("orthographic camera height must be positive");
  if (!(c.near_plane >= 0.0f) || !(c.far_plane > c.near_plane))
    throw Error("camera planes must satisfy 0 <= near < far");
}

LightSetup setup_lights(const TraceScene& ts, const TraceOptions& o, const scene::Camera& camera) {
  const scene::Scene& s = ts.source;
  LightSetup ls;
  ls.emitter_radius.resize(s.lights.size());
  if (o.shadows == Shadows::None) ls.table = LightTable(s.lights, o.attenuation);
  std::vector<LightReach> reach;
  for (size_t i = 0; i < s.lights.size(); ++i) {
    const scene::PointLight& l = s.lights[i];
    float r = o.light_size.value_or(l.emitter_radius);
    ls.emitter_radius[i] = std::isfinite(r) && r > 0.0f ? r : 0.0f;
    if (l.flags.off_by_default) continue;
    // A sample anywhere on the sphere may be within reach, so the sphere's
    // radius widens the cull radius.
    reach.push_back({static_cast<int>(i), l.position, scene::influence_radius(o.attenuation, l.radius) + ls.emitter_radius[i]});
  }
  if (o.light_mode == scene::LightMode::All) {
    ls.grid = LightGrid(reach);
  } else {
    ls.per_instance.resize(ts.instances.size());
    for (size_t i = 0; i < ts.instances.size(); ++i)
      if (ts.instances[i].mesh)
        ls.per_instance[i] =
            scene::select_lights(s, o.light_mode, o.attenuation, ts.instances[i].bounds, camera.position, o.max_lights);
  }
  return ls;
}

// One pixel from its sum of `n` samples: the mean and alpha 1, as floats
// and as bytes.
// The bytes are scene::to_byte's, four channels in one SSE2 register (the
// alpha lane, 1, gives 255): x = c * 255 + 0.5, at most 255 (min_ps keeps a
// NaN, its second operand), truncated, and the saturating packs send every
// negative value, and NaN's 0x80000000, to 0. The branches of three scalar
// calls were a tenth of the render loop.
inline void finish_pixel(const glm::vec3& sum, float n, float* color, uint8_t* bytes) {
  glm::vec3 c = n == 1.0f ? sum : sum / n;
  const __m128 v = _mm_setr_ps(c.x, c.y, c.z, 1.0f);
  _mm_storeu_ps(color, v);
  const __m128 x = _mm_add_ps(_mm_mul_ps(v, _mm_set1_ps(255.0f)), _mm_set1_ps(0.5f));
  __m128i b = _mm_cvttps_epi32(_mm_min_ps(_mm_set1_ps(255.0f), x));
  b = _mm_packus_epi16(_mm_packs_epi32(b, b), b);
  const uint32_t word = static_cast<uint32_t>(_mm_cvtsi128_si32(b));
  std::memcpy(bytes, &word, 4);
}

// The image from per-pixel sums (RGB, and a spare fourth float): the sums
// divided by the sample count, alpha 1, and the bytes.
void finish(FloatImage& sums, int samples, TraceResult& r) {
  r.color.width = sums.width;
  r.color.height = sums.height;
  if (&r.color != &sums) r.color.rgba.resize(sums.rgba.size());
  r.rgba8.resize(sums.rgba.size());
  float n = static_cast<float>(std::max(samples, 1));
  for (size_t i = 0; i < sums.rgba.size(); i += 4)
    finish_pixel(glm::vec3(sums.rgba[i], sums.rgba[i + 1], sums.rgba[i + 2]), n, &r.color.rgba[i], &r.rgba8[i]);
}

}  // namespace

std::string_view shadows_name(Shadows s) {
  switch (s) {
    case Shadows::None: return "none";
    case Shadows::Hard: return "hard";
    case Shadows::Soft: return "soft";
  }
  return "soft";
}
std::string_view area_mode_name(AreaMode m) { return m == AreaMode::Area ? "area" : "soft-shadow"; }
std::string_view light_pick_name(LightPick p) { return p == LightPick::Every ? "every" : "one"; }
std::string_view light_sampling_name(LightSampling s) { return s == LightSampling::Cone ? "cone" : "uniform-area"; }
std::string_view sequence_name(SampleSequence s) {
  switch (s) {
    case SampleSequence::Sobol: return "sobol";
    case SampleSequence::SobolOwen: return "sobol-owen";
    case SampleSequence::Random: return "random";
  }
  return "sobol";
}

std::optional<Shadows> parse_shadows(std::string_view s) {
  for (Shadows v : {Shadows::None, Shadows::Hard, Shadows::Soft})
    if (s == shadows_name(v)) return v;
  return std::nullopt;
}
std::optional<AreaMode> parse_area_mode(std::string_view s) {
  for (AreaMode v : {AreaMode::Area, AreaMode::SoftShadow})
    if (s == area_mode_name(v)) return v;
  return std::nullopt;
}
std::optional<LightPick> parse_light_pick(std::string_view s) {
  for (LightPick v : {LightPick::Every, LightPick::One})
    if (s == light_pick_name(v)) return v;
  return std::nullopt;
}
std::optional<LightSampling> parse_light_sampling(std::string_view s) {
  for (LightSampling v : {LightSampling::Cone, LightSampling::UniformArea})
    if (s == light_sampling_name(v)) return v;
  return std::nullopt;
}
std::optional<SampleSequence> parse_sequence(std::string_view s) {
  for (SampleSequence v : {SampleSequence::Sobol, SampleSequence::SobolOwen, SampleSequence::Random})
    if (s == sequence_name(v)) return v;
  return std::nullopt;
}

Tracer::Tracer(const scene::Scene& scene, scene::TextureDecoder decoder)
    : impl_(std::make_unique<Impl>(scene, decoder)) {}
Tracer::~Tracer() = default;

void* Tracer::embree_scene() const { return impl_->scene.root; }
const void* Tracer::filter_scene() const { return &impl_->scene; }
size_t Tracer::triangle_count() const { return impl_->scene.triangles; }

std::vector<std::string> Tracer::warnings() const {
  std::lock_guard lock(impl_->warn_mutex);
  std::vector<std::string> out = impl_->scene.warnings;
  out.insert(out.end(), impl_->render_warnings.begin(), impl_->render_warnings.end());
  return out;
}

namespace {

Tracer::Ray ray_from_frame(const CameraFrame& f, const scene::Camera& c, int width, int height, float x, float y) {
  float aspect = static_cast<float>(width) / static_cast<float>(height);
  float sx = 2.0f * x / static_cast<float>(width) - 1.0f;
  float sy = 1.0f - 2.0f * y / static_cast<float>(height);
  Tracer::Ray r;
  if (c.orthographic) {
    float hh = 0.5f * c.ortho_height;
    r.origin = c.position + f.right * (sx * hh * aspect) + f.up * (sy * hh);
    r.dir = f.forward;
    r.tnear = c.near_plane;
    r.tfar = c.far_plane;
    return r;
  }
  float th = f.tan_half;
  r.origin = c.position;
  r.dir = glm::normalize(f.forward + f.right * (sx * th * aspect) + f.up * (sy * th));
  // The planes are at fixed depth along the view axis, as a projection's are.
  float inv_along = 1.0f / glm::dot(r.dir, f.forward);
  r.tnear = c.near_plane * inv_along;
  r.tfar = c.far_plane * inv_along;
  return r;
}

// ray_from_frame for four perspective rays at once, in SSE: the same
// operations in the same order on each lane (glm's normalize is v times
// 1 / sqrt(dot(v, v))), so each ray is bit for bit the one ray_from_frame
// gives (CameraRays.FourAtOnceAreTheSingleRays).
void perspective_rays4(const CameraFrame& f, const scene::Camera& c, int width, int height, const float* x,
                       const float* y, Tracer::Ray* out) {
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  const __m128 two = _mm_set1_ps(2.0f), one = _mm_set1_ps(1.0f), th = _mm_set1_ps(f.tan_half);
  __m128 sx = _mm_sub_ps(_mm_div_ps(_mm_mul_ps(two, _mm_loadu_ps(x)), _mm_set1_ps(static_cast<float>(width))), one);
  __m128 sy = _mm_sub_ps(one, _mm_div_ps(_mm_mul_ps(two, _mm_loadu_ps(y)), _mm_set1_ps(static_cast<float>(height))));
  __m128 a = _mm_mul_ps(_mm_mul_ps(sx, th), _mm_set1_ps(aspect)), b = _mm_mul_ps(sy, th);
  __m128 v[3];
  for (int k = 0; k < 3; ++k)
    v[k] = _mm_add_ps(_mm_add_ps(_mm_set1_ps(f.forward[k]), _mm_mul_ps(_mm_set1_ps(f.right[k]), a)),
                      _mm_mul_ps(_mm_set1_ps(f.up[k]), b));
  __m128 len2 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(v[0], v[0]), _mm_mul_ps(v[1], v[1])), _mm_mul_ps(v[2], v[2]));
  __m128 inv = _mm_div_ps(one, _mm_sqrt_ps(len2));
  for (int k = 0; k < 3; ++k) v[k] = _mm_mul_ps(v[k], inv);
  __m128 along = _mm_add_ps(_mm_add_ps(_mm_mul_ps(v[0], _mm_set1_ps(f.forward.x)), _mm_mul_ps(v[1], _mm_set1_ps(f.forward.y))),
                            _mm_mul_ps(v[2], _mm_set1_ps(f.forward.z)));
  __m128 inv_along = _mm_div_ps(one, along);
  alignas(16) float d[3][4], tn[4], tf[4];
  for (int k = 0; k < 3; ++k) _mm_store_ps(d[k], v[k]);
  _mm_store_ps(tn, _mm_mul_ps(_mm_set1_ps(c.near_plane), inv_along));
  _mm_store_ps(tf, _mm_mul_ps(_mm_set1_ps(c.far_plane), inv_along));
  for (int j = 0; j < 4; ++j) {
    out[j].origin = c.position;
    out[j].dir = {d[0][j], d[1][j], d[2][j]};
    out[j].tnear = tn[j];
    out[j].tfar = tf[j];
  }
}

}  // namespace

void Tracer::camera_rays4(const scene::Camera& c, int width, int height, const float* x, const float* y, Ray* out) {
  CameraFrame f = camera_frame(c);
  if (c.orthographic) {
    for (int j = 0; j < 4; ++j) out[j] = ray_from_frame(f, c, width, height, x[j], y[j]);
    return;
  }
  perspective_rays4(f, c, width, height, x, y, out);
}

Tracer::Ray Tracer::camera_ray(const scene::Camera& c, int width, int height, float x, float y) {
  return ray_from_frame(camera_frame(c), c, width, height, x, y);
}

TraceResult Tracer::render(const scene::Camera& camera, const TraceOptions& o, const ProgressCallback& progress,
                           const PassCallback& on_pass) {
  check_options(o);
  check_camera(camera);
  const TraceScene& ts = impl_->scene;
  const CameraFrame frame = camera_frame(camera);
  {
    std::lock_guard lock(impl_->warn_mutex);
    impl_->render_warnings.clear();
    if (frame.fixed_up) impl_->render_warnings.push_back("camera looks along its up vector; another up was chosen");
  }
  LightSetup lights = setup_lights(ts, o, camera);
  RenderContext ctx{ts, o, lights};
  ctx.camera_position = camera.position;
  const scene::Environment& env = ts.source.environment;
  ctx.background = o.background.value_or(env.fog ? env.fog_color : glm::vec3(0.0f));
  ctx.mis = o.mis && o.shadows == Shadows::Soft && o.area_mode == AreaMode::Area;
  ctx.sun_direction = glm::normalize(env.sun_direction);
  if (camera.orthographic) {
    ctx.cone_width = camera.ortho_height / static_cast<float>(o.height);
  } else {
    ctx.cone_spread = 2.0f * std::tan(glm::radians(camera.fov_degrees) * 0.5f) / static_cast<float>(o.height);
  }

  const int W = o.width, H = o.height, T = o.tile_size;
  const int tiles_x = (W + T - 1) / T, tiles_y = (H + T - 1) / T;
  const size_t ntiles = static_cast<size_t>(tiles_x) * tiles_y;
  const bool progressive = o.progressive_every > 0;
  const int passes = progressive ? o.spp : 1;
  // Sums per pixel, in the result's own float image; divided at the end.
  TraceResult r;
  FloatImage& sum = r.color;
  sum.width = W;
  sum.height = H;
  sum.rgba.assign(static_cast<size_t>(W) * H * 4, 0.0f);
  if (!progressive) r.rgba8.assign(sum.rgba.size(), 0);
  const float spp = static_cast<float>(o.spp);
  // Pixel samplers are made only when something draws from them.
  const bool sampled = o.spp > 1 || o.shadows != Shadows::None || o.bounces > 0;

  std::atomic<uint64_t> n_primary{0}, n_shadow{0}, n_bounce{0};
  std::atomic<bool> stop{false};
  std::mutex progress_mutex;
  size_t tiles_done = 0;
  const auto start = Clock::now();
  auto stats_now = [&] {
    TraceStats s;
    s.primary_rays = n_primary.load();
    s.shadow_rays = n_shadow.load();
    s.bounce_rays = n_bounce.load();
    s.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return s;
  };

  // Samples [first, last) of every pixel of one tile, added in index order
  // to the pixel's sum: the same additions whether one pass holds them all
  // or each pass holds one.
  auto render_tile = [&](size_t tile, int first, int last, int pass) {
    if (stop.load(std::memory_order_relaxed)) return;
    int tx = static_cast<int>(tile % tiles_x), ty = static_cast<int>(tile / tiles_x);
    int x0 = tx * T, y0 = ty * T, x1 = std::min(x0 + T, W), y1 = std::min(y0 + T, H);
    RayCounters rays;
    // Once a tile, not once a block: both have member initializers, and
    // zeroing them every block cost a tenth of this loop's time. Every
    // block writes the lanes it reads (samplers only when sampled, which is
    // when anything draws from them).
    PixelSampler samplers[16];
    Hit hit[16];
    // 4 x 4 blocks, each sample's camera rays traced as one packet.
    for (int by = y0; by < y1; by += 4)
      for (int bx = x0; bx < x1; bx += 4) {
        int xs[16], ys[16], count = 0;
        for (int y = by; y < std::min(by + 4, y1); ++y)
          for (int x = bx; x < std::min(bx + 4, x1); ++x) {
            xs[count] = x;
            ys[count] = y;
            ++count;
          }
        glm::vec3 acc[16];
        if (sampled) {
          uint64_t column[4];
          for (int x = bx; x < std::min(bx + 4, x1); ++x)
            column[x - bx] = PixelSampler::column_key(o.seed, static_cast<uint32_t>(x));
          for (int k = 0; k < count; ++k)
            samplers[k] = PixelSampler::in_column(column[xs[k] - bx], static_cast<uint32_t>(ys[k]), o.sequence);
        }
        for (int k = 0; k < count; ++k) {
          const float* px = sum.at(xs[k], ys[k]);
          acc[k] = glm::vec3(px[0], px[1], px[2]);
        }
        for (int s = first; s < last; ++s) {
          Ray ray[16];
          alignas(16) float fx[16], fy[16];
          for (int k = 0; k < count; ++k) {
            glm::vec2 j = o.spp == 1 ? glm::vec2(0.5f) : samplers[k].get2d(dim::kPixel, static_cast<uint32_t>(s));
            fx[k] = static_cast<float>(xs[k]) + j.x;
            fy[k] = static_cast<float>(ys[k]) + j.y;
          }
          int k = 0;
          if (!camera.orthographic)
            for (; k + 4 <= count; k += 4) perspective_rays4(frame, camera, W, H, fx + k, fy + k, ray + k);
          for (; k < count; ++k) ray[k] = ray_from_frame(frame, camera, W, H, fx[k], fy[k]);
          intersect_packet(ts, ray, count, hit, ctx.cone_width, ctx.cone_spread);
          rays.primary += static_cast<uint64_t>(count);
          resolve_camera_packet(ctx, ray, hit, count, samplers, static_cast<uint32_t>(s), acc, rays);
        }
        for (int k = 0; k < count; ++k) {
          float* px = sum.at(xs[k], ys[k]);
          if (!progressive) {
            // One pass holds every sample: the tile's pixels are final, and
            // are finished here, in parallel and while they are in cache.
            finish_pixel(acc[k], spp, px, r.rgba8.data() + (px - sum.rgba.data()));
            continue;
          }
          px[0] = acc[k].x;
          px[1] = acc[k].y;
          px[2] = acc[k].z;
        }
      }
    n_primary += rays.primary;
    n_shadow += rays.shadow;
    n_bounce += rays.bounce;
    if (progress) {
      std::lock_guard lock(progress_mutex);
      ++tiles_done;
      TraceProgress p;
      p.tiles_done = tiles_done;
      p.tiles_total = ntiles * passes;
      p.pass = pass;
      p.passes = passes;
      p.stats = stats_now();
      if (!progress(p)) stop = true;
    }
  };

  int threads = o.threads > 0 ? o.threads : tbb::this_task_arena::max_concurrency();
  tbb::task_arena arena(threads);
  int samples_done = 0;
  arena.execute([&] {
    for (int pass = 0; pass < passes && !stop; ++pass) {
      int first = progressive ? pass : 0, last = progressive ? pass + 1 : o.spp;
      tbb::parallel_for(
          tbb::blocked_range<size_t>(0, ntiles, 1),
          [&](const tbb::blocked_range<size_t>& r) {
            for (size_t t = r.begin(); t != r.end(); ++t) render_tile(t, first, last, pass);
          },
          tbb::simple_partitioner());
      if (stop) break;
      samples_done = last;
      if (progressive && on_pass && (last % o.progressive_every == 0 || last == o.spp)) {
        TraceResult partial;
        finish(sum, last, partial);
        partial.stats = stats_now();
        partial.stats.samples_per_pixel = last;
        on_pass(partial, last);
      }
    }
  });

  if (progressive) {
    finish(sum, stop ? samples_done : o.spp, r);
  } else if (stop) {
    // Tiles never started stay black, with alpha 1 like the rest.
    for (size_t i = 3; i < r.rgba8.size(); i += 4) {
      sum.rgba[i] = 1.0f;
      r.rgba8[i] = 255;
    }
  }
  r.cancelled = stop.load();
  r.stats = stats_now();
  r.stats.samples_per_pixel = stop ? samples_done : o.spp;
  last_stats_ = r.stats;
  return r;
}

glm::vec3 Tracer::irradiance(const glm::vec3& p, const glm::vec3& n, int light, const TraceOptions& o, uint64_t stream,
                             std::vector<float>* per_sample) const {
  const TraceScene& ts = impl_->scene;
  if (light < 0 || static_cast<size_t>(light) >= ts.source.lights.size())
    throw Error("irradiance: light " + std::to_string(light) + " does not exist");
  if (o.light_samples < 1) throw Error("irradiance: light_samples must be at least 1");
  const scene::PointLight& l = ts.source.lights[light];
  float r = o.light_size.value_or(l.emitter_radius);
  SphereView view(p, l.position, r, o.light_sampling);
  PixelSampler sampler(o.seed, stream, o.sequence);
  PixelSampler::Pair u = sampler.pair(dim::light(static_cast<uint32_t>(light), 0));
  glm::vec3 nn = glm::normalize(n);
  // A fixed small offset: the probe point is not on a known surface.
  glm::vec3 a = glm::abs(p);
  glm::vec3 origin = p + nn * (1e-3f + 4e-6f * std::max({a.x, a.y, a.z}));
  glm::vec3 sum(0.0f);
  if (per_sample) per_sample->clear();
  for (int j = 0; j < o.light_samples; ++j) {
    SphereSample s = view.sample(u(static_cast<uint32_t>(j)));
    float value = 0.0f;
    float cos_i = glm::dot(nn, s.wi);
    if (s.pdf > 0.0f && cos_i > 0.0f) {
      glm::vec3 d = s.point - origin;
      float len = glm::length(d);
      if (o.shadows == Shadows::None || !occluded(ts, origin, d / len, len * (1.0f - 1e-4f), 0.0f))
        value = cos_i / s.pdf;
    }
    sum += l.color * value;
    if (per_sample) per_sample->push_back(l.color.r * value);
  }
  return sum / static_cast<float>(o.light_samples);
}

}  // namespace lx::trace
