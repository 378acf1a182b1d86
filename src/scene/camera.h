// Cameras that frame a scene well without the user placing one: from inside
// the room for interiors, from above and to the side for exteriors, or an
// orthographic map view from straight above.
#pragma once

#include <optional>
#include <string_view>

#include "scene/scene.h"

namespace lx::scene {

enum class View { Auto, Top };
std::optional<View> parse_view(std::string_view s);

Camera frame_camera(const Scene& scene, View view, float aspect);

// A perspective camera at `eye` looking at `target`, with near and far
// planes that hold the scene's bounds.
Camera look_at(const Scene& scene, const glm::vec3& eye, const glm::vec3& target, float fov_degrees);

// World to clip (OpenGL conventions: right-handed view, depth -1..1).
glm::mat4 view_matrix(const Camera& c);
glm::mat4 projection_matrix(const Camera& c, float aspect);

}  // namespace lx::scene
