#include "scene/camera.h"

#include <algorithm>

#include <glm/gtc/matrix_transform.hpp>

namespace lx::scene {

std::optional<View> parse_view(std::string_view s) {
  if (s == "auto") return View::Auto;
  if (s == "top") return View::Top;
  return std::nullopt;
}

namespace {
void fit_planes(const Scene& scene, Camera& c) {
  Bounds b = scene.bounds();
  if (b.empty()) return;
  float reach = glm::length(b.extent()) + glm::distance(c.position, b.center());
  c.far_plane = std::max(reach * 1.1f, 100.0f);
  c.near_plane = std::clamp(c.far_plane / 20000.0f, 0.5f, 8.0f);
}
}  // namespace

Camera look_at(const Scene& scene, const glm::vec3& eye, const glm::vec3& target, float fov) {
  Camera c;
  c.position = eye;
  c.target = target;
  c.fov_degrees = fov;
  fit_planes(scene, c);
  return c;
}

Camera frame_camera(const Scene& scene, View view, float aspect) {
  Bounds b = scene.bounds();
  if (b.empty()) {
    b.add({-256, -256, 0});
    b.add({256, 256, 256});
  }
  glm::vec3 c = b.center(), e = b.extent();
  Camera cam;
  if (view == View::Top) {
    cam.orthographic = true;
    cam.position = {c.x, c.y, b.max.z + 1000.0f};
    cam.target = {c.x, c.y, b.min.z};
    cam.up = {0, 1, 0};
    cam.ortho_height = std::max(e.y, e.x / std::max(aspect, 0.01f)) * 1.05f;
    cam.near_plane = 1.0f;
    cam.far_plane = e.z + 2000.0f;
    return cam;
  }
  if (scene.environment.interior) {
    // Inside the room, near one corner, at about head height, looking across.
    glm::vec3 eye{b.min.x + 0.12f * e.x, b.min.y + 0.10f * e.y, b.min.z + std::min(0.45f * e.z, 160.0f)};
    glm::vec3 target{c.x + 0.1f * e.x, c.y + 0.1f * e.y, b.min.z + std::min(0.25f * e.z, 120.0f)};
    cam = look_at(scene, eye, target, 70.0f);
  } else {
    float span = std::max(e.x, e.y);
    glm::vec3 eye{c.x - 0.45f * e.x, c.y - 0.75f * e.y, b.max.z + 0.35f * span};
    cam = look_at(scene, eye, c, 55.0f);
  }
  return cam;
}

glm::mat4 view_matrix(const Camera& c) {
  glm::vec3 up = c.up;
  glm::vec3 dir = glm::normalize(c.target - c.position);
  if (std::abs(glm::dot(dir, glm::normalize(up))) > 0.999f) up = {0, 1, 0};
  return glm::lookAt(c.position, c.target, up);
}

glm::mat4 projection_matrix(const Camera& c, float aspect) {
  if (c.orthographic) {
    float h = c.ortho_height * 0.5f, w = h * aspect;
    return glm::ortho(-w, w, -h, h, c.near_plane, c.far_plane);
  }
  return glm::perspective(glm::radians(c.fov_degrees), aspect, c.near_plane, c.far_plane);
}

}  // namespace lx::scene
