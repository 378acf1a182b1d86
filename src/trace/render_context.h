// What every sample of one render shares (read-only), and the ray helpers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include <embree3/rtcore.h>
#include <glm/glm.hpp>

#include "trace/light_grid.h"
#include "trace/light_sum.h"
#include "trace/trace.h"
#include "trace/trace_scene.h"
#include "trace/vec8.h"

namespace lx::trace {

struct RayCounters {
  uint64_t primary = 0, shadow = 0, bounce = 0;
};

struct LightSetup {
  std::vector<float> emitter_radius;  // by light index; the option overrides the scene's
  LightGrid grid;                     // LightMode::All
  std::vector<std::vector<int>> per_instance;  // the other modes: each instance's chosen lights
  std::vector<int> none;
  LightTable table;  // for the unshadowed sum (Shadows::None)

  std::span<const int> lights_at(const glm::vec3& p, unsigned instance, scene::LightMode mode) const {
    if (mode == scene::LightMode::All) return grid.query(p);
    return instance < per_instance.size() ? std::span<const int>(per_instance[instance]) : std::span<const int>(none);
  }
};

struct RenderContext {
  const TraceScene& scene;
  const TraceOptions& opt;
  const LightSetup& lights;
  glm::vec3 camera_position{0.0f};
  glm::vec3 background{0.0f};
  float cone_width = 0.0f;   // primary rays' footprint at the camera (orthographic pixel size)
  float cone_spread = 0.0f;  // and its growth per unit distance (perspective pixel angle)
  bool mis = false;          // bounce rays that meet lights are weighted against next-event estimation
  glm::vec3 sun_direction{0.0f, 0.0f, 1.0f};  // normalize(environment.sun_direction), once per render
};

struct Hit {
  bool hit = false;
  unsigned instance = 0, prim = 0;
  float u = 0.0f, v = 0.0f, t = 0.0f;
};

// A ray for rtcIntersect1 / rtcOccluded1: every field set, all mask bits.
inline RTCRay make_rtc_ray(const glm::vec3& org, const glm::vec3& dir, float tnear, float tfar) {
  RTCRay r;
  r.org_x = org.x;
  r.org_y = org.y;
  r.org_z = org.z;
  r.dir_x = dir.x;
  r.dir_y = dir.y;
  r.dir_z = dir.z;
  r.tnear = tnear;
  r.tfar = tfar;
  r.time = 0.0f;
  r.mask = 0xffffffffu;
  r.id = 0;
  r.flags = 0;
  return r;
}

inline Hit intersect(const TraceScene& s, RayKind kind, const glm::vec3& org, const glm::vec3& dir, float tnear,
                     float tfar, float cone_width, float cone_spread) {
  RayContext ctx;
  init_context(ctx, &s, kind, cone_width, cone_spread);
  RTCRayHit rh;
  rh.ray = make_rtc_ray(org, dir, tnear, tfar);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(s.root, &ctx.embree, &rh);
  Hit h;
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID || rh.hit.instID[0] == RTC_INVALID_GEOMETRY_ID) return h;
  h.hit = true;
  h.instance = rh.hit.instID[0];
  h.prim = rh.hit.primID;
  h.u = rh.hit.u;
  h.v = rh.hit.v;
  h.t = rh.ray.tfar;
  return h;
}

#ifdef LX_VEC8
// Sixteen rays into Embree's packet: each ray is eight floats (origin, dir,
// tnear, tfar), so eight rays are an 8 x 8 transpose away from the packet's
// eight arrays (a loop of scalar copies was a tenth of the render loop).
static_assert(sizeof(Tracer::Ray) == 32 && offsetof(Tracer::Ray, dir) == 12 && offsetof(Tracer::Ray, tfar) == 28);
LX_VEC8_TARGET inline void pack_rays(const Tracer::Ray* rays, RTCRay16& out) {
  float* field[8] = {out.org_x, out.org_y, out.org_z, out.dir_x, out.dir_y, out.dir_z, out.tnear, out.tfar};
  for (int h = 0; h < 2; ++h) {
    vec8::F row[8], col[8];
    for (int j = 0; j < 8; ++j) row[j] = _mm256_loadu_ps(&rays[8 * h + j].origin.x);
    vec8::transpose8(row, col);
    for (int c = 0; c < 8; ++c) _mm256_storeu_ps(field[c] + 8 * h, col[c]);
  }
}
#endif

// Camera rays of a 4 x 4 pixel block in one packet: neighbouring primary
// rays are coherent, and Embree's packet traversal shares their work.
// `count` lanes from the front are used.
inline void intersect_packet(const TraceScene& s, const Tracer::Ray* rays, int count, Hit* out, float cone_width,
                             float cone_spread) {
  RayContext ctx;
  init_context(ctx, &s, RayKind::Primary, cone_width, cone_spread);
  ctx.embree.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  alignas(64) RTCRayHit16 rh;
  alignas(64) int valid[16];
  for (int k = 0; k < 16; ++k) {
    valid[k] = k < count ? -1 : 0;
    rh.ray.time[k] = 0.0f;
    rh.ray.mask[k] = 0xffffffffu;
    rh.ray.id[k] = 0;
    rh.ray.flags[k] = 0;
    rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
  }
  bool packed = false;
#ifdef LX_VEC8
  if (count == 16 && vec8::cpu_has_avx2()) {
    pack_rays(rays, rh.ray);
    packed = true;
  }
#endif
  if (!packed)
    for (int k = 0; k < 16; ++k) {
      const Tracer::Ray& r = rays[k < count ? k : 0];
      rh.ray.org_x[k] = r.origin.x;
      rh.ray.org_y[k] = r.origin.y;
      rh.ray.org_z[k] = r.origin.z;
      rh.ray.dir_x[k] = r.dir.x;
      rh.ray.dir_y[k] = r.dir.y;
      rh.ray.dir_z[k] = r.dir.z;
      rh.ray.tnear[k] = r.tnear;
      rh.ray.tfar[k] = r.tfar;
    }
  rtcIntersect16(valid, s.root, &ctx.embree, &rh);
  for (int k = 0; k < count; ++k) {
    Hit& h = out[k];
    h = Hit{};
    if (rh.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID || rh.hit.instID[0][k] == RTC_INVALID_GEOMETRY_ID) continue;
    h.hit = true;
    h.instance = rh.hit.instID[0][k];
    h.prim = rh.hit.primID[k];
    h.u = rh.hit.u[k];
    h.v = rh.hit.v[k];
    h.t = rh.ray.tfar[k];
  }
}

inline bool occluded(const TraceScene& s, const glm::vec3& org, const glm::vec3& dir, float tfar, float cone_width) {
  RayContext ctx;
  init_context(ctx, &s, RayKind::Shadow, cone_width, 0.0f);
  RTCRay r = make_rtc_ray(org, dir, 0.0f, tfar);
  rtcOccluded1(s.root, &ctx.embree, &r);
  return r.tfar == -std::numeric_limits<float>::infinity();
}

}  // namespace lx::trace
