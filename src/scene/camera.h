// Cameras that frame a scene well without the user placing one: from inside
// the room for interiors, from above and to the side for exteriors, or an
// orthographic map view from straight above.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "scene/scene.h"

namespace lx::scene {

enum class View { Auto, Top };
std::optional<View> parse_view(std::string_view s);

// What an automatic view chose to show, in words for the user.
struct Framing {
  Bounds shown;             // the world box the camera frames
  size_t objects = 0;       // instances inside it
  size_t total = 0;         // instances in the scene (overlays not counted)
  bool cluster = false;     // a part of a cell too large to see at once
  std::string description;  // e.g. "the densest cluster: 85 of 221 objects, ..."
};

// Interiors whose floor plan is wider than can be seen through their fog
// (or wider than kClusterSpan) are framed on their densest cluster of
// objects instead of their whole bounds: modders' showcase cells hold
// clusters tens of thousands of units apart, and a view of the whole box
// is black fog.
inline constexpr float kClusterSpan = 8192.0f;
Camera frame_camera(const Scene& scene, View view, float aspect, Framing* framing = nullptr);

// One object seen as a model viewer shows it: from its front (Morrowind's
// models face +Y, so from the north looking south), a little to the side
// and above, far enough back for its bounding sphere to fill most of the
// view.
Camera frame_object(const Scene& scene, float aspect, float fov_degrees = 45.0f);

// A perspective camera at `eye` looking at `target`, with near and far
// planes that hold the scene's bounds.
Camera look_at(const Scene& scene, const glm::vec3& eye, const glm::vec3& target, float fov_degrees);

// The camera's unit axes as every renderer and picker reads them: forward
// (to the target; +Y when the target is the eye), right, and up (the
// camera's up made orthogonal; when that is zero or along the view, world
// +Z, or +Y looking straight up or down).
struct ViewBasis {
  glm::vec3 forward, right, up;
};
ViewBasis view_basis(const Camera& c);

// World to clip (OpenGL conventions: right-handed view, depth -1..1), with
// the basis above; the near plane at least 1e-4, the far plane at least
// twice it, the field of view clamped to 1..179 degrees.
glm::mat4 view_matrix(const Camera& c);
glm::mat4 projection_matrix(const Camera& c, float aspect);

}  // namespace lx::scene
