#include "trace/sphere_light.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lx::trace {

void orthonormal_basis(const glm::vec3& n, glm::vec3& b1, glm::vec3& b2) {
  float sign = std::copysign(1.0f, n.z);
  float a = -1.0f / (sign + n.z);
  float b = n.x * n.y * a;
  b1 = glm::vec3(1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x);
  b2 = glm::vec3(b, sign + n.y * n.y * a, -n.y);
}

glm::vec2 concentric_disk(glm::vec2 u) {
  glm::vec2 o = 2.0f * u - 1.0f;
  if (o.x == 0.0f && o.y == 0.0f) return {0.0f, 0.0f};
  float r, theta;
  if (std::abs(o.x) > std::abs(o.y)) {
    r = o.x;
    theta = (kPi / 4.0f) * (o.y / o.x);
  } else {
    r = o.y;
    theta = kPi / 2.0f - (kPi / 4.0f) * (o.x / o.y);
  }
  return r * glm::vec2(std::cos(theta), std::sin(theta));
}

glm::vec3 cosine_hemisphere(glm::vec2 u) {
  glm::vec2 d = concentric_disk(u);
  float z = std::sqrt(std::max(0.0f, 1.0f - d.x * d.x - d.y * d.y));
  return {d.x, d.y, z};
}

glm::vec3 uniform_sphere(glm::vec2 u) {
  float z = 1.0f - 2.0f * u.x;
  float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
  float sp, cp;
  sincos_2pi(u.y, sp, cp);
  return {r * cp, r * sp, z};
}

float intersect_sphere(const glm::vec3& o, const glm::vec3& d, const glm::vec3& c, float r, float tmin, float tmax) {
  // Solved about the closest approach to the centre to keep precision when
  // the sphere is small and far.
  glm::vec3 oc = o - c;
  float a = glm::dot(d, d);
  float b = glm::dot(oc, d);
  glm::vec3 perp = oc - (b / a) * d;
  float disc = r * r - glm::dot(perp, perp);
  if (disc < 0.0f) return -1.0f;
  float q = std::sqrt(a * disc);
  float t0 = (-b - q) / a, t1 = (-b + q) / a;
  if (t0 > tmin && t0 < tmax) return t0;
  if (t1 > tmin && t1 < tmax) return t1;
  return -1.0f;
}

SphereView::SphereView(const glm::vec3& p, const glm::vec3& centre, float radius, LightSampling method)
    : p_(p), c_(centre), r_(std::max(radius, 0.0f)), method_(method) {
  glm::vec3 to_p = p - centre;
  dist_ = glm::length(to_p);
  if (r_ <= 1e-6f * std::max(dist_, 1.0f)) {
    point_ = true;
    return;
  }
  // A point on (or numerically at) the surface counts as inside: the cone is
  // then a hemisphere and the Taylor-free form loses all precision.
  inside_ = dist_ <= r_ * (1.0f + 1e-4f);
  if (inside_) {
    omega_ = 4.0f * kPi;
    return;
  }
  w_ = to_p / dist_;
  orthonormal_basis(w_, fx_, fy_);
  sin2_max_ = (r_ / dist_) * (r_ / dist_);
  cos_max_ = std::sqrt(std::max(0.0f, 1.0f - sin2_max_));
  one_minus_cos_max_ = sin2_max_ < kTaylorSin2 ? 0.5f * sin2_max_ : 1.0f - cos_max_;
  omega_ = 2.0f * kPi * one_minus_cos_max_;
  inv_sin2_max_ = 1.0f / sin2_max_;
  inv_sin_max_ = std::sqrt(inv_sin2_max_);
  inv_omega_ = 1.0f / omega_;
}

SphereSample SphereView::sample_point() const {
  SphereSample s;
  glm::vec3 to = c_ - p_;
  s.point = c_;
  s.distance = glm::length(to);
  s.wi = s.distance > 0.0f ? to / s.distance : glm::vec3(0.0f, 0.0f, 1.0f);
  s.weight = 1.0f;
  return s;
}

SphereSample SphereView::sample_area(glm::vec2 u) const {
  SphereSample s;
  glm::vec3 n = uniform_sphere(u);
  s.point = c_ + r_ * n;
  glm::vec3 to = s.point - p_;
  s.distance = glm::length(to);
  if (s.distance <= 0.0f) return s;
  s.wi = to / s.distance;
  float cos_l = -glm::dot(n, s.wi);
  // From outside, a point whose normal faces away is behind the sphere's own
  // front; from inside every point is seen from its back.
  if (inside_) cos_l = std::abs(cos_l);
  if (cos_l <= 0.0f) return s;
  float area = 4.0f * kPi * r_ * r_;
  s.pdf = s.distance * s.distance / (cos_l * area);
  s.weight = 1.0f / (s.pdf * omega_);
  return s;
}

float SphereView::pdf(const glm::vec3& wi) const {
  if (point_) return 0.0f;
  if (!inside_ && method_ == LightSampling::Cone) return glm::dot(wi, -w_) >= cos_max_ ? 1.0f / omega_ : 0.0f;
  // The cosine at the surface is sqrt(discriminant) / r, which keeps its
  // precision near the silhouette where a computed hit point would not.
  glm::vec3 oc = p_ - c_;
  float b = glm::dot(oc, wi);
  glm::vec3 perp = oc - b * wi;
  float disc = r_ * r_ - glm::dot(perp, perp);
  if (disc <= 0.0f) return 0.0f;
  float q = std::sqrt(disc);
  float t = inside_ ? -b + q : -b - q;
  if (t <= 0.0f) return 0.0f;
  return t * t * r_ / (q * 4.0f * kPi * r_ * r_);
}

}  // namespace lx::trace
