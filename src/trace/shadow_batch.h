// Shadow rays gathered into packets of eight for rtcOccluded8. Rays from
// one shading point leave the same origin towards the same few lights, so
// Embree's packet traversal shares most of the work between them. Each ray
// carries what it adds, and where, when it reaches its light; adds happen
// in the order the rays were queued, so results do not depend on packing.
#pragma once

#include <cstdint>
#include <limits>

#include <embree3/rtcore.h>
#include <glm/glm.hpp>

#include "trace/trace_scene.h"

namespace lx::trace {

class ShadowBatch {
 public:
  ShadowBatch(const TraceScene& s, float cone_width) : scene_(s), width_(cone_width) {}
  ~ShadowBatch() = default;
  ShadowBatch(const ShadowBatch&) = delete;
  ShadowBatch& operator=(const ShadowBatch&) = delete;

  // `target` must stay where it is until flush().
  void add(const glm::vec3& org, const glm::vec3& dir, float tfar, glm::vec3* target, const glm::vec3& value) {
    if (n_ == kWidth) flush();
    rays_.org_x[n_] = org.x;
    rays_.org_y[n_] = org.y;
    rays_.org_z[n_] = org.z;
    rays_.dir_x[n_] = dir.x;
    rays_.dir_y[n_] = dir.y;
    rays_.dir_z[n_] = dir.z;
    rays_.tnear[n_] = 0.0f;
    rays_.tfar[n_] = tfar;
    rays_.time[n_] = 0.0f;
    rays_.mask[n_] = 0xffffffffu;
    rays_.id[n_] = 0;
    rays_.flags[n_] = 0;
    target_[n_] = target;
    value_[n_] = value;
    ++n_;
    ++cast_;
  }

  void flush() {
    if (n_ == 0) return;
    for (int k = 0; k < kWidth; ++k) valid_[k] = k < n_ ? -1 : 0;
    // Lanes past n_ are masked off, but Embree's SIMD code still reads
    // them: give them lane 0's ray rather than stale or uninitialised data.
    for (int k = n_; k < kWidth; ++k) {
      rays_.org_x[k] = rays_.org_x[0];
      rays_.org_y[k] = rays_.org_y[0];
      rays_.org_z[k] = rays_.org_z[0];
      rays_.dir_x[k] = rays_.dir_x[0];
      rays_.dir_y[k] = rays_.dir_y[0];
      rays_.dir_z[k] = rays_.dir_z[0];
      rays_.tnear[k] = 0.0f;
      rays_.tfar[k] = rays_.tfar[0];
      rays_.time[k] = 0.0f;
      rays_.mask[k] = 0xffffffffu;
      rays_.id[k] = 0;
      rays_.flags[k] = 0;
    }
    RayContext ctx;
    init_context(ctx, &scene_, RayKind::Shadow, width_, 0.0f);
    ctx.embree.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    if (n_ == 1) {
      RTCRay r;
      r.org_x = rays_.org_x[0];
      r.org_y = rays_.org_y[0];
      r.org_z = rays_.org_z[0];
      r.dir_x = rays_.dir_x[0];
      r.dir_y = rays_.dir_y[0];
      r.dir_z = rays_.dir_z[0];
      r.tnear = 0.0f;
      r.tfar = rays_.tfar[0];
      r.time = 0.0f;
      r.mask = 0xffffffffu;
      r.id = 0;
      r.flags = 0;
      rtcOccluded1(scene_.root, &ctx.embree, &r);
      rays_.tfar[0] = r.tfar;
    } else {
      rtcOccluded8(valid_, scene_.root, &ctx.embree, &rays_);
    }
    for (int k = 0; k < n_; ++k)
      if (rays_.tfar[k] != -std::numeric_limits<float>::infinity()) *target_[k] += value_[k];
    n_ = 0;
  }

  uint64_t cast() const { return cast_; }

 private:
  static constexpr int kWidth = 8;
  const TraceScene& scene_;
  float width_;
  alignas(32) RTCRay8 rays_;
  alignas(32) int valid_[kWidth];
  glm::vec3* target_[kWidth];
  glm::vec3 value_[kWidth];
  int n_ = 0;
  uint64_t cast_ = 0;
};

}  // namespace lx::trace
