#include "tes3/model_view.h"

#include "core/strings.h"
#include "vfs/vfs.h"

namespace lx::tes3 {

scene::Scene build_model_scene(const vfs::Vfs& vfs, ModelLibrary& library, const std::string& path,
                               ModelViewReport& report, float time) {
  scene::Scene scene;
  std::string key = normalize_path(path);
  if (!key.starts_with("meshes\\")) key = "meshes\\" + key;
  report.model = key;
  scene.name = key;
  SceneModels models(scene, library, vfs, time);
  const PlacedModel& placed = models.place(key);
  if (!placed.model || !placed.model->ok() || !placed.drawable()) {
    report.error = placed.model && !placed.model->error.empty() ? placed.model->error : key + ": no drawable shapes";
    auto [mesh, mat] = models.placeholder();
    scene.instances.push_back({mesh, mat, glm::mat4(1.0f), key, true});
  } else {
    for (auto [mesh, mat] : placed.parts) scene.instances.push_back({mesh, mat, glm::mat4(1.0f), key, false});
    models.add_particles(placed, glm::mat4(1.0f), key);
    report.shapes = placed.parts.size();
  }
  report.missing_textures = models.missing_textures();
  scene::Environment& env = scene.environment;
  env.interior = true;
  env.fog = false;
  env.ambient = glm::vec3(0.4f);
  env.sun_color = glm::vec3(0.8f);
  env.water_height.reset();
  return scene;
}

void light_from_camera(scene::Scene& scene, const scene::Camera& camera) {
  glm::vec3 to_eye = camera.position - camera.target;
  if (glm::length(to_eye) > 0) scene.environment.sun_direction = glm::normalize(to_eye);
}

}  // namespace lx::tes3
