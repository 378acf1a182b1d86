// The light model both renderers share, written once in C++: the ray tracer
// calls it, the rasterizer's GLSL mirrors it line for line, and the tests
// hold the two to each other. Colours are in display space, as Morrowind
// lit them (no linearisation), and the result is clamped, not tone-mapped.
//
//   lit    = E + A * ambient + D * (sun * max(N.Ls, 0) + sum_i s_i * att_i * C_i * max(N.L_i, 0))
//   colour = base.rgb * clamp(lit, 0, 1) + glow
//   colour = mix(fog_colour, colour, fog_factor(distance))
//   pixel  = round(clamp(colour, 0, 1) * 255)
//
// with A, D, E the material's ambient, diffuse and emissive colours (vertex
// colours replace A and D, or E, as the material's VertexColorMode says),
// s_i = -1 for negative lights, and att_i from attenuation() below.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace lx::scene {

enum class Attenuation {
  // Morrowind.ini's defaults: linear, 1/(l d) with l = 3/R (R at least 16), so
  // att = R/(3d). The game has no cutoff; to let a renderer skip far lights
  // without a visible edge, the tail is faded to 0 between 2.25R and 3R
  // (where att is already below 0.15).
  Vanilla,
  // OpenMW's shaders: the same R/(3d), cut at R' = 1.75R with the fade
  // 1 - f(clamp((d/R' - 0.75)/0.25)), f(x) = 1 - (1 - x^2)^2.
  OpenMW,
  // Inverse square, matched to vanilla at d = R/3 (att = (R/(3d))^2), with
  // the windowing (1 - (d/R')^4)^2 to reach 0 at R' = 1.75R.
  Physical,
  // Inverse square with no window, (R/(3d))^2 as Physical before its fade:
  // what a physically based renderer's point light does (Blender's Cycles,
  // glTF viewers that ignore `range`; bench/cycles). It is cut at 64R, where
  // it is (1/192)^2 = 2.7e-5, a hundredth of an 8-bit step, so that lights
  // can still be culled.
  InverseSquare,
};

constexpr float kMinLightRadius = 16.0f;
// Distances below this are taken as this, so that att stays finite.
constexpr float kMinLightDistance = 1.0f;

inline float effective_radius(float radius) { return std::max(radius, kMinLightRadius); }

// Beyond this distance a light contributes nothing: the cull radius.
inline float influence_radius(Attenuation mode, float radius) {
  float r = effective_radius(radius);
  switch (mode) {
    case Attenuation::Vanilla: return 3.0f * r;
    case Attenuation::InverseSquare: return 64.0f * r;
    default: return 1.75f * r;
  }
}

inline float attenuation(Attenuation mode, float radius, float distance) {
  float r = effective_radius(radius);
  float d = std::max(distance, kMinLightDistance);
  float cut = influence_radius(mode, radius);
  if (d >= cut) return 0.0f;
  switch (mode) {
    case Attenuation::Vanilla: {
      float x = std::clamp((d / cut - 0.75f) / 0.25f, 0.0f, 1.0f);
      float fade = 1.0f - x * x;
      return r / (3.0f * d) * fade * fade;
    }
    case Attenuation::OpenMW: {
      float x = std::clamp((d / cut - 0.75f) / 0.25f, 0.0f, 1.0f);
      float f = 1.0f - (1.0f - x * x) * (1.0f - x * x);
      return r / (3.0f * d) * (1.0f - f);
    }
    case Attenuation::Physical: {
      float q = d / cut;
      float w = std::clamp(1.0f - q * q * q * q, 0.0f, 1.0f);
      float a = r / (3.0f * d);
      return a * a * w * w;
    }
    case Attenuation::InverseSquare: {
      float a = r / (3.0f * d);
      return a * a;
    }
  }
  return 0.0f;
}

std::string_view attenuation_name(Attenuation mode);

// Fog blend weight of the surface colour: 1 near, 0 at fog_end and beyond.
inline float fog_factor(const Environment& env, float distance) {
  if (!env.fog || env.fog_end <= env.fog_start) return 1.0f;
  return std::clamp((env.fog_end - distance) / (env.fog_end - env.fog_start), 0.0f, 1.0f);
}

// Rounds half up; NaN gives 0. Inline arithmetic rather than std::lround,
// which is a libm call: the ray tracer converts every pixel with it.
inline uint8_t to_byte(float c) {
  float x = c * 255.0f + 0.5f;
  if (!(x >= 1.0f)) return 0;
  if (x >= 255.0f) return 255;
  return static_cast<uint8_t>(x);
}

// The material colours a surface point uses once vertex colours are applied.
struct SurfaceColors {
  glm::vec3 ambient, diffuse, emissive;
  float alpha;
};
// Inline: the ray tracer calls it at every hit, and a returned struct
// copied across a call boundary stalls on store forwarding.
inline SurfaceColors surface_colors(const Material& m, const glm::vec4* vc) {
  SurfaceColors c{m.ambient, m.diffuse, m.emissive, m.alpha};
  if (vc) {
    switch (m.vertex_colors) {
      case VertexColorMode::Ignore: break;
      case VertexColorMode::Emissive: c.emissive = glm::vec3(*vc); break;
      case VertexColorMode::AmbientDiffuse:
        c.ambient = c.diffuse = glm::vec3(*vc);
        c.alpha *= vc->a;
        break;
    }
  }
  if (!m.lighting) c.ambient = c.diffuse = glm::vec3(0.0f);
  return c;
}

// Direct light at a point: clamp(lit, 0, 1) of the formula above, without
// visibility (the ray tracer multiplies each light's term by its own).
// `lights` holds the indices into scene.lights to consider (all, or the
// per-object selection).
glm::vec3 direct_lighting(const Scene& scene, Attenuation mode, const SurfaceColors& c, const glm::vec3& p,
                          const glm::vec3& n, std::span<const int> lights);
// One light's unclamped contribution s_i * att_i * C_i * max(N.L, 0), times D.
// Inline: the ray tracer calls it once per light sample, and the call was
// its largest single cost on primary rays.
inline glm::vec3 light_term(const PointLight& l, Attenuation mode, const SurfaceColors& c, const glm::vec3& light_pos,
                            const glm::vec3& p, const glm::vec3& n) {
  glm::vec3 to = light_pos - p;
  float d = glm::length(to);
  float att = attenuation(mode, l.radius, d);
  if (att <= 0.0f) return glm::vec3(0.0f);
  // dot(n, to) / d rather than dot(n, to / d): one division, not three (the
  // shader multiplies by inversesqrt likewise). trace/light_sum.h evaluates
  // this same sequence of operations four lights at a time.
  float ndotl = d > 0.0f ? std::max(glm::dot(n, to) / d, 0.0f) : 1.0f;
  float sign = l.flags.negative ? -1.0f : 1.0f;
  return sign * att * ndotl * l.color * c.diffuse;
}
// The part of lit that needs no light list: E + A*ambient + D*sun*max(N.Ls,0).
// `sun_dir` is normalize(env.sun_direction), which a caller shading many
// points computes once.
inline glm::vec3 base_lighting(const Environment& env, const SurfaceColors& c, const glm::vec3& n,
                               const glm::vec3& sun_dir) {
  return c.emissive + c.ambient * env.ambient + c.diffuse * env.sun_color * std::max(glm::dot(n, sun_dir), 0.0f);
}
inline glm::vec3 base_lighting(const Environment& env, const SurfaceColors& c, const glm::vec3& n) {
  return base_lighting(env, c, n, glm::normalize(env.sun_direction));
}

// Light choice for the game's slot limit.
enum class LightMode {
  All,            // every light whose influence reaches the fragment
  PerObject,      // OpenMW: lights whose sphere touches the object's bounds, by radius/d^2, at most N
  NearestCamera,  // the original engine: the N lights nearest the camera
};
std::string_view light_mode_name(LightMode mode);

// The lights that may light an object with these world bounds, in rank
// order, at most max_lights (PerObject), or the nearest to the camera
// (NearestCamera), or all of them (All). Lights that are off by default are
// never chosen.
std::vector<int> select_lights(const Scene& scene, LightMode mode, Attenuation att, const Bounds& object_bounds,
                               const glm::vec3& camera, size_t max_lights);

// One draw's lights in the per-object mode, as the rasterizer gives them:
// of select_lights' ranking of every light that reaches `object_bounds`,
// the first `slots` (in slot order) and the rest, which the slot limit
// dropped. A viewer that tells which lights an object got calls the same.
struct DrawLights {
  std::vector<int> got, dropped;
};
DrawLights per_object_lights(const Scene& scene, Attenuation att, const Bounds& object_bounds, const glm::vec3& camera,
                             size_t slots);

}  // namespace lx::scene
