// The direct part of lit at a surface point: lighting.h's base terms and
// each point light's term times its visibility, as the shadow options say
// (see trace.h for the estimators). Not clamped: the caller adds bounce
// light first and clamps once.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "scene/lighting.h"
#include "trace/render_context.h"
#include "trace/sampler.h"
#include "trace/surface.h"

namespace lx::trace {

struct DirectQuery {
  const SurfacePoint& sp;
  const scene::SurfaceColors& colors;
  const PixelSampler& sampler;
  uint32_t sample = 0;  // pixel sample index: light samples use indices [sample*N, (sample+1)*N)
  uint32_t bounce = 0;  // path vertex (0 = first hit), picks the sample dimensions
  int light_samples = 1;
  // Weight each light sample against the cosine-BSDF strategy (power
  // heuristic); bounce rays that meet lights then add the other half.
  bool mis = false;
};

glm::vec3 direct_lit(const RenderContext& ctx, const DirectQuery& q, RayCounters& rays);

// scene::light_term for a sample point whose distance and direction from
// the shading point are already known (the area estimator's inner loop);
// the same formula, through scene::attenuation.
inline glm::vec3 sample_term(const scene::PointLight& l, scene::Attenuation mode, const scene::SurfaceColors& c,
                             float distance, const glm::vec3& wi, const glm::vec3& n) {
  float att = scene::attenuation(mode, l.radius, distance);
  if (att <= 0.0f) return glm::vec3(0.0f);
  float ndotl = distance > 0.0f ? std::max(glm::dot(n, wi), 0.0f) : 1.0f;
  float sign = l.flags.negative ? -1.0f : 1.0f;
  return sign * att * ndotl * l.color * c.diffuse;
}

// The BSDF strategy's half of MIS: a bounce ray from `sp` along wi (cosine
// pdf `pdf_bsdf`) that reaches `t_limit` without meeting geometry; adds
// each light sphere it meets first, weighted. Same units as direct_lit.
glm::vec3 lights_met(const RenderContext& ctx, const SurfacePoint& sp, const scene::SurfaceColors& colors,
                     const glm::vec3& origin, const glm::vec3& wi, float pdf_bsdf, float t_limit);

}  // namespace lx::trace
