// One pixel sample: the camera ray's colour, with culled back faces and
// blended layers resolved as the rasterizer resolves them, and optional
// diffuse bounces.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "trace/render_context.h"
#include "trace/sampler.h"

namespace lx::trace {

// The colour before the final clamp: fog applied, blended layers
// composited; `ray` as Tracer::camera_ray gives it.
glm::vec3 trace_camera_sample(const RenderContext& ctx, const Tracer::Ray& ray, const PixelSampler& sampler,
                              uint32_t sample, RayCounters& rays);
// The same, given what the ray's first intersection found (the caller
// traced it, as part of a packet, and counted it).
glm::vec3 resolve_camera_sample(const RenderContext& ctx, const Tracer::Ray& ray, const Hit& first,
                                const PixelSampler& sampler, uint32_t sample, RayCounters& rays);

// A packet's worth of resolve_camera_sample: adds each lane's colour to
// out[k]. Lanes whose first hit is an opaque surface with nothing composited
// over it (the common case) are shaded stage by stage across the packet,
// each stage a loop of independent lanes that the CPU overlaps, instead of
// one lane's long dependent chain after another; the rest go through
// resolve_camera_sample. Each lane's colour is the same either way.
void resolve_camera_packet(const RenderContext& ctx, const Tracer::Ray* rays, const Hit* first, int count,
                           const PixelSampler* samplers, uint32_t sample, glm::vec3* out, RayCounters& counters);

// The colour factor a blend factor stands for, with the destination alpha
// taken as 1 (an opaque framebuffer; OpenMW also turns DST_ALPHA into ONE).
glm::vec3 blend_factor(scene::BlendFactor f, const glm::vec4& src, const glm::vec3& dst);

}  // namespace lx::trace
