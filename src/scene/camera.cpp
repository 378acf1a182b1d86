#include "scene/camera.h"

#include <algorithm>
#include <cmath>
#include <array>
#include <map>
#include <set>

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

namespace {

bool overlay(const Instance& i) { return i.overlay_of >= 0; }

// Placed objects: instances that share a source and a transform are the
// shapes of one model.
using ObjectKey = std::pair<std::string, std::array<float, 16>>;
ObjectKey object_key(const Instance& i) {
  std::array<float, 16> m;
  for (int k = 0; k < 16; ++k) m[k] = i.transform[k / 4][k % 4];
  return {i.source, m};
}

size_t count_objects(const Scene& scene) {
  std::set<ObjectKey> seen;
  for (const Instance& i : scene.instances)
    if (!overlay(i)) seen.insert(object_key(i));
  return seen.size();
}

// The densest part of an interior: instances (and lights) bucketed by the
// centre of their world box on a grid of kCell units, the bucket whose 3x3
// neighbourhood weighs most, and the box of what lies in that
// neighbourhood. Placeholders weigh a quarter: they stand for missing
// models. Instances wider than the neighbourhood (water planes, terrain)
// neither weigh nor widen the box.
Framing densest_cluster(const Scene& scene) {
  constexpr float kCell = 768.0f;
  constexpr float kReach = 1.5f * kCell;  // half the neighbourhood's side
  struct Item {
    Bounds box;
    glm::vec3 centre;
    float weight;
  };
  // One item per placed object: a model's shapes are instances with the
  // same source and transform.
  std::vector<Item> items;
  std::map<ObjectKey, size_t> objects;
  for (const Instance& i : scene.instances) {
    if (overlay(i) || i.mesh < 0 || static_cast<size_t>(i.mesh) >= scene.meshes.size()) continue;
    Bounds b = scene.meshes[static_cast<size_t>(i.mesh)].bounds.transformed(i.transform);
    if (b.empty()) continue;
    glm::vec3 e = b.extent();
    if (std::max(e.x, e.y) > 2.0f * kReach) continue;
    auto [it, fresh] = objects.try_emplace(object_key(i), items.size());
    if (fresh)
      items.push_back({b, {}, i.placeholder ? 0.25f : 1.0f});
    else
      items[it->second].box.add(b);
  }
  for (Item& it : items) it.centre = it.box.center();
  for (const PointLight& l : scene.lights) {
    Bounds b;
    b.add(l.position);
    items.push_back({b, l.position, 1.0f});
  }
  Framing f;
  if (items.empty()) return f;
  std::map<std::pair<int, int>, float> grid;
  auto key = [&](const glm::vec3& p) {
    return std::pair{static_cast<int>(std::floor(p.x / kCell)), static_cast<int>(std::floor(p.y / kCell))};
  };
  for (const Item& it : items) grid[key(it.centre)] += it.weight;
  std::pair<int, int> best{};
  float best_w = -1.0f;
  for (const auto& [k, w0] : grid) {
    float w = 0.0f;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (auto it = grid.find({k.first + dx, k.second + dy}); it != grid.end()) w += it->second;
    if (w > best_w) best_w = w, best = k;  // std::map order breaks ties the same way every run
  }
  for (const Item& it : items) {
    auto k = key(it.centre);
    if (std::abs(k.first - best.first) <= 1 && std::abs(k.second - best.second) <= 1) {
      f.shown.add(it.box);
      if (it.box.extent() != glm::vec3(0.0f)) ++f.objects;
    }
  }
  f.cluster = true;
  return f;
}

}  // namespace

Camera frame_camera(const Scene& scene, View view, float aspect, Framing* framing) {
  Bounds b = scene.bounds();
  if (b.empty()) {
    b.add({-256, -256, 0});
    b.add({256, 256, 256});
  }
  Framing f;
  f.shown = b;
  f.total = count_objects(scene);
  f.objects = f.total;
  f.description = "the whole cell";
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
    f.description = "the whole cell from above";
  } else if (scene.environment.interior) {
    const Environment& env = scene.environment;
    float visible = env.fog ? std::max(env.fog_end, 512.0f) : kClusterSpan;
    Framing cl;
    if (std::max(e.x, e.y) > std::min(visible, kClusterSpan)) cl = densest_cluster(scene);
    if (cl.cluster && !cl.shown.empty()) {
      // From the cluster's south-west, a little above, far enough back for
      // the box to fit the view, and never deeper into the fog than a third
      // of what it lets through.
      Bounds s = cl.shown;
      glm::vec3 sc = s.center(), se = s.extent();
      float fov = 70.0f;
      float radius = std::max(0.5f * glm::length(glm::vec2(se.x, se.y)), 64.0f);
      float dist = std::min(radius / std::tan(glm::radians(fov) * 0.5f), visible / 3.0f);
      glm::vec3 dir = glm::normalize(glm::vec3(-0.6f, -0.8f, 0.35f));
      glm::vec3 target{sc.x, sc.y, s.min.z + std::min(0.35f * se.z, 160.0f)};
      cam = look_at(scene, target + dir * dist, target, fov);
      f.shown = s;
      f.objects = cl.objects;
      f.cluster = true;
      f.description = "the densest cluster: " + std::to_string(f.objects) + " of " + std::to_string(f.total) +
                      " objects within " + std::to_string(static_cast<int>(std::max(se.x, se.y))) + " units of (" +
                      std::to_string(static_cast<int>(sc.x)) + ", " + std::to_string(static_cast<int>(sc.y)) + ", " +
                      std::to_string(static_cast<int>(sc.z)) + "); the cell spans " +
                      std::to_string(static_cast<int>(std::max(e.x, e.y))) + " units";
    } else {
      // Inside the room, near one corner, at about head height, looking across.
      glm::vec3 eye{b.min.x + 0.12f * e.x, b.min.y + 0.10f * e.y, b.min.z + std::min(0.45f * e.z, 160.0f)};
      glm::vec3 target{c.x + 0.1f * e.x, c.y + 0.1f * e.y, b.min.z + std::min(0.25f * e.z, 120.0f)};
      cam = look_at(scene, eye, target, 70.0f);
      f.description = "the whole room from a corner";
    }
  } else {
    float span = std::max(e.x, e.y);
    glm::vec3 eye{c.x - 0.45f * e.x, c.y - 0.75f * e.y, b.max.z + 0.35f * span};
    cam = look_at(scene, eye, c, 55.0f);
    f.description = "the whole cell from above and to the south";
  }
  if (framing) *framing = std::move(f);
  return cam;
}

Camera frame_object(const Scene& scene, float aspect, float fov) {
  Bounds b = scene.bounds();
  if (b.empty()) {
    b.add(glm::vec3(-16.0f));
    b.add(glm::vec3(16.0f));
  }
  float radius = std::max(0.5f * glm::length(b.extent()), 1.0f);
  // The sphere fits the narrower of the two fields of view.
  float half = glm::radians(fov) * 0.5f;
  float half_h = std::atan(std::tan(half) * std::min(aspect, 1.0f));
  float dist = radius / std::sin(std::min(half, half_h)) * 1.05f;
  glm::vec3 dir = glm::normalize(glm::vec3(-0.35f, 1.0f, 0.4f));
  Camera c = look_at(scene, b.center() + dir * dist, b.center(), fov);
  c.near_plane = std::max(dist - radius * 1.5f, dist * 0.01f);
  c.far_plane = dist + radius * 2.0f;
  return c;
}

ViewBasis view_basis(const Camera& c) {
  glm::vec3 forward = c.target - c.position;
  if (glm::dot(forward, forward) < 1e-12f) forward = {0.0f, 1.0f, 0.0f};
  forward = glm::normalize(forward);
  glm::vec3 up = c.up;
  // An up vector along the view direction leaves lookAt undefined.
  if (glm::dot(up, up) < 1e-12f || std::abs(glm::dot(glm::normalize(up), forward)) > 0.9999f)
    up = std::abs(forward.z) < 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
  glm::vec3 right = glm::normalize(glm::cross(forward, up));
  return {forward, right, glm::cross(right, forward)};
}

glm::mat4 view_matrix(const Camera& c) {
  ViewBasis b = view_basis(c);
  return glm::lookAt(c.position, c.position + b.forward, b.up);
}

glm::mat4 projection_matrix(const Camera& c, float aspect) {
  float near_plane = std::max(c.near_plane, 1e-4f);
  float far_plane = std::max(c.far_plane, near_plane * 2.0f);
  if (c.orthographic) {
    float h = c.ortho_height * 0.5f, w = h * aspect;
    return glm::ortho(-w, w, -h, h, near_plane, far_plane);
  }
  float fov = std::clamp(c.fov_degrees, 1.0f, 179.0f);
  return glm::perspective(glm::radians(fov), aspect, near_plane, far_plane);
}

}  // namespace lx::scene
