// Sampling a spherical light seen from a shading point (RENDERING-NOTES.md
// section 1).
//
// Cone: directions uniform over the solid angle the sphere subtends,
// pdf = 1 / (2 pi (1 - cos theta_max)); below sin^2 theta_max = 0.00068523
// (1.5 degrees) the Taylor forms sin^2 theta = u sin^2 theta_max and
// 1 - cos theta_max = sin^2 theta_max / 2 avoid the cancellation; the cone
// angle is turned into the angle at the centre (Akalin's mapping) instead of
// intersecting a ray with the sphere. From inside the sphere it falls back to
// uniform area sampling converted to solid angle.
//
// UniformArea: the naive method, a uniform point on the whole sphere,
// pdf_omega = pdf_A d^2 / |cos theta_l|; points on the far side are hidden by
// the sphere itself and count as wasted samples. Kept for comparison.
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace lx::trace {

enum class LightSampling { Cone, UniformArea };

constexpr float kPi = 3.14159265358979323846f;
constexpr float kTaylorSin2 = 0.00068523f;

struct SphereSample {
  glm::vec3 point{0.0f};  // on the sphere (the centre for a point light)
  glm::vec3 wi{0.0f};     // unit direction from the shading point to `point`
  float distance = 0.0f;
  // Solid-angle density of wi; 0 for a wasted sample (the far side under
  // uniform area sampling) and for a point light (a delta).
  float pdf = 0.0f;
  // 1 / (pdf * solid_angle): the weight of the normalised estimator whose
  // mean is the average of a function over the sphere's visible solid angle.
  // Exactly 1 for cone samples and for a point light; 0 for wasted samples.
  float weight = 0.0f;
};

// sin and cos of 2 pi t for t in [0, 1): a quadrant, then Taylor series on
// [0, pi/2) to degree 13 (errors below 1e-7), several times cheaper than
// the library's sincosf, which the light-sample loop would otherwise spend
// much of its time in.
inline void sincos_2pi(float t, float& s, float& c) {
  float q = t * 4.0f;
  int quadrant = static_cast<int>(q);
  float x = (q - static_cast<float>(quadrant)) * (kPi * 0.5f);
  float x2 = x * x;
  float sn = 1.0f / 362880 - x2 * (1.0f / 39916800);
  sn = 1.0f / 120 + x2 * (-1.0f / 5040 + x2 * sn);
  sn = x * (1.0f + x2 * (-1.0f / 6 + x2 * sn));
  float cs = 1.0f / 40320 + x2 * (-1.0f / 3628800 + x2 * (1.0f / 479001600));
  cs = 1.0f / 24 + x2 * (-1.0f / 720 + x2 * cs);
  cs = 1.0f + x2 * (-0.5f + x2 * cs);
  switch (quadrant & 3) {
    case 0: s = sn; c = cs; break;
    case 1: s = cs; c = -sn; break;
    case 2: s = -sn; c = -cs; break;
    default: s = -cs; c = sn; break;
  }
}

// Orthonormal frame around a unit z (Duff et al., JCGT 6(1), 2017).
void orthonormal_basis(const glm::vec3& z, glm::vec3& x, glm::vec3& y);

// What one shading point sees of one sphere; set up once, sampled N times.
class SphereView {
 public:
  SphereView(const glm::vec3& p, const glm::vec3& centre, float radius, LightSampling method);

  bool point_light() const { return point_; }
  bool inside() const { return inside_; }
  // The solid angle the sphere covers from p: 2 pi (1 - cos theta_max)
  // outside, 4 pi inside, 0 for a point light.
  float solid_angle() const { return omega_; }
  float sin2_theta_max() const { return sin2_max_; }
  float centre_distance() const { return dist_; }

  SphereSample sample(glm::vec2 u) const {
    if (point_) return sample_point();
    if (inside_ || method_ == LightSampling::UniformArea) return sample_area(u);
    return sample_cone(u);
  }
  // The density `sample` has for direction wi (for multiple importance
  // sampling); 0 when wi misses the sphere.
  float pdf(const glm::vec3& wi) const;

 private:
  SphereSample sample_area(glm::vec2 u) const;
  SphereSample sample_point() const;
  SphereSample sample_cone(glm::vec2 u) const {
    SphereSample s;
    float sin2, cos_t;
    if (sin2_max_ < kTaylorSin2) {
      sin2 = u.x * sin2_max_;
      cos_t = std::sqrt(1.0f - sin2);
    } else {
      cos_t = 1.0f - u.x * one_minus_cos_max_;
      sin2 = std::max(0.0f, 1.0f - cos_t * cos_t);
    }
    // The angle at the centre, between w and the centre-to-point
    // direction, of the ray's near intersection with the sphere.
    float cos_a = sin2 * inv_sin_max_ + cos_t * std::sqrt(std::max(0.0f, 1.0f - sin2 * inv_sin2_max_));
    cos_a = std::min(cos_a, 1.0f);
    float sin_a = std::sqrt(std::max(0.0f, 1.0f - cos_a * cos_a));
    float sp, cp;
    sincos_2pi(u.y, sp, cp);
    glm::vec3 n = (sin_a * cp) * fx_ + (sin_a * sp) * fy_ + cos_a * w_;
    s.point = c_ + r_ * n;
    glm::vec3 to = s.point - p_;
    s.distance = std::sqrt(glm::dot(to, to));
    s.wi = to * (1.0f / s.distance);
    s.pdf = inv_omega_;
    s.weight = 1.0f;
    return s;
  }

  glm::vec3 p_, c_;
  float r_;
  LightSampling method_;
  bool point_ = false, inside_ = false;
  float dist_ = 0.0f, sin2_max_ = 0.0f, cos_max_ = 1.0f, one_minus_cos_max_ = 0.0f, omega_ = 0.0f;
  float inv_sin_max_ = 0.0f, inv_sin2_max_ = 0.0f, inv_omega_ = 0.0f;
  glm::vec3 w_{0.0f}, fx_{0.0f}, fy_{0.0f};  // frame: w from the centre towards p
};

// First t in (tmin, tmax) where the ray meets the sphere's surface, or a
// negative number.
float intersect_sphere(const glm::vec3& origin, const glm::vec3& dir, const glm::vec3& centre, float radius, float tmin,
                       float tmax);

glm::vec2 concentric_disk(glm::vec2 u);
// Cosine-weighted direction about +z.
glm::vec3 cosine_hemisphere(glm::vec2 u);
glm::vec3 uniform_sphere(glm::vec2 u);

}  // namespace lx::trace
