// Test helpers (header only; the library does not use it): the integrator
// driven as a render drives it, for tests that hold a camera packet's lanes
// to the one-sample path (trace/integrator_test.cpp on generated scenes,
// engine/trace_packets_test.cpp on the sample hall and real cells).
#pragma once

#include <cmath>
#include <vector>

#include <glm/glm.hpp>

#include "trace/integrator.h"
#include "trace/render_context.h"
#include "trace/sampler.h"

namespace lx::trace::testing {

// The light lists of a render: the grid over every light's reach, the
// table, and for the modes other than All two lights per instance, varying.
inline LightSetup lights_for(const TraceScene& ts, const TraceOptions& o) {
  LightSetup ls;
  std::vector<LightReach> reach;
  for (size_t i = 0; i < ts.source.lights.size(); ++i) {
    const scene::PointLight& l = ts.source.lights[i];
    ls.emitter_radius.push_back(l.emitter_radius);
    reach.push_back({static_cast<int>(i), l.position, scene::influence_radius(o.attenuation, l.radius) + l.emitter_radius});
  }
  ls.grid = LightGrid(reach);
  ls.table = LightTable(ts.source.lights, o.attenuation);
  const size_t n = ts.source.lights.size();
  if (o.light_mode != scene::LightMode::All && n > 0)
    for (size_t i = 0; i < ts.instances.size(); ++i)
      ls.per_instance.push_back({static_cast<int>(i % n), static_cast<int>((i + 2) % n)});
  return ls;
}

// What Tracer::render sets in the context for a perspective camera.
inline RenderContext context_for(const TraceScene& ts, const TraceOptions& o, const LightSetup& ls,
                                 const scene::Camera& camera) {
  RenderContext ctx{ts, o, ls};
  ctx.camera_position = camera.position;
  ctx.sun_direction = glm::normalize(ts.source.environment.sun_direction);
  ctx.cone_spread = 2.0f * std::tan(glm::radians(camera.fov_degrees) * 0.5f) / static_cast<float>(o.height);
  return ctx;
}

// The 4 x 4 block of pixels from (bx, by): its rays as one packet through
// resolve_camera_packet, and each lane through resolve_camera_sample; both
// sums start at `start`.
struct PacketAndSingle {
  Hit hit[16];
  glm::vec3 packet[16], single[16];
  RayCounters packet_rays, single_rays;
};
inline PacketAndSingle packet_and_single(const RenderContext& ctx, const scene::Camera& camera, int bx, int by,
                                         const glm::vec3& start) {
  const TraceOptions& o = ctx.opt;
  PacketAndSingle r;
  Tracer::Ray rays[16];
  PixelSampler samplers[16];
  for (int k = 0; k < 16; ++k) {
    int x = bx + k % 4, y = by + k / 4;
    rays[k] = Tracer::camera_ray(camera, o.width, o.height, x + 0.5f, y + 0.5f);
    samplers[k] = PixelSampler(o.seed, static_cast<uint32_t>(x), static_cast<uint32_t>(y), o.sequence);
    r.packet[k] = r.single[k] = start;
  }
  intersect_packet(ctx.scene, rays, 16, r.hit, ctx.cone_width, ctx.cone_spread);
  resolve_camera_packet(ctx, rays, r.hit, 16, samplers, 0, r.packet, r.packet_rays);
  for (int k = 0; k < 16; ++k)
    r.single[k] += resolve_camera_sample(ctx, rays[k], r.hit[k], samplers[k], 0, r.single_rays);
  return r;
}

}  // namespace lx::trace::testing
