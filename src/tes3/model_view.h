// One model on its own, as a model viewer shows it (`lx render --model`):
// the model at the origin, no cell around it, and a fixed rig like
// NifSkope's: an ambient term and one directional light from the viewer,
// so that a model's materials can be checked without building a cell.
#pragma once

#include <map>
#include <string>

#include "scene/scene.h"
#include "tes3/models.h"

namespace lx::tes3 {

struct ModelViewReport {
  std::string model;                               // the VFS path
  std::string error;                               // why the model could not be shown
  size_t shapes = 0;
  std::map<std::string, size_t> missing_textures;  // texture -> uses
};

// `path` is a VFS path ("meshes\x\y.nif"; "meshes\" is added when absent).
// A model that cannot be read gives the placeholder box and report.error.
// `time`: seconds since the model appeared, for its particle systems.
scene::Scene build_model_scene(const vfs::Vfs& vfs, ModelLibrary& library, const std::string& path,
                               ModelViewReport& report, float time = 0);

// NifSkope's default light: ambient 0.4, diffuse 0.8, from the eye
// ("frontal"). Call it once the camera is chosen.
void light_from_camera(scene::Scene& scene, const scene::Camera& camera);

}  // namespace lx::tes3
