// Models for the scene builder: NIF files through the NIF codec, and
// Collada, OBJ, glTF and FBX through Assimp (OpenMW allows those too).
//
// ModelLibrary parses each model once (keyed by its normalised VFS path)
// and keeps the parsed form across builds; SceneModels turns a parsed model
// into meshes and materials of one scene, once per build, so that every
// instance of a model shares them.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <span>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "formats/nif/particle_sim.h"
#include "scene/scene.h"

namespace lx::vfs {
class Vfs;
}

namespace lx::tes3 {

// A model in renderer-neutral form, still without scene indices.
struct ModelShape {
  scene::Mesh mesh;  // in model space
  scene::Material material;
  // Texture file names per material slot as the model stores them (resolved
  // against the VFS when the shape joins a scene); empty when unused.
  std::array<std::string, scene::kTextureSlots> texture_files;
};

// A particle system, kept as what the simulation needs, so that one parsed
// model serves builds at any time.
struct ModelParticles {
  nif::ParticleSystemDesc system;
  glm::mat4 transform{1.0f};  // particle-system space to model space
  scene::Material material;
  std::array<std::string, scene::kTextureSlots> texture_files;
  uint64_t seed = 0;
};

struct ParsedModel {
  std::vector<ModelShape> shapes;
  std::vector<ModelParticles> particles;
  scene::Bounds bounds;                    // model space
  std::optional<glm::vec3> attach_light;   // the "AttachLight" node's position, model space
  // Every external texture the file names, drawn or not (NIF: each
  // NiSourceTexture's file; Assimp: each material's texture), as written and
  // without repeats, in file order: what `lx check` looks for.
  std::vector<std::string> texture_names;
  std::string error;                       // set when the model could not be read
  bool ok() const { return error.empty(); }
};

// Thread-safe cache of parsed models.
class ModelLibrary {
 public:
  explicit ModelLibrary(const vfs::Vfs& vfs) : vfs_(vfs) {}
  // `path` is a VFS path ("meshes\x\y.nif"); never throws: a missing or bad
  // model comes back with error set.
  std::shared_ptr<const ParsedModel> get(const std::string& path);
  size_t parsed() const;

 private:
  const vfs::Vfs& vfs_;
  mutable std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const ParsedModel>> models_;
};

// Parsers, usable on their own (tests, tools).
ParsedModel parse_nif(std::span<const uint8_t> bytes, const std::string& name);
ParsedModel parse_with_assimp(std::span<const uint8_t> bytes, const std::string& name);
bool is_assimp_model(std::string_view path);  // .dae .obj .gltf .glb .fbx

// The part of a scene that a model became: one (mesh, material) pair per
// shape, and its particle systems at the build's time, in model space.
struct PlacedModel {
  std::vector<std::pair<int, int>> parts;
  std::vector<scene::Particles> particles;
  const ParsedModel* model = nullptr;
  bool drawable() const { return !parts.empty() || !particles.empty(); }
};

class SceneModels {
 public:
  // `time`: seconds since the models appeared, for their particle systems.
  SceneModels(scene::Scene& scene, ModelLibrary& library, const vfs::Vfs& vfs, float time = 0);
  // Adds the model's meshes and materials to the scene the first time; the
  // same parts afterwards.
  const PlacedModel& place(const std::string& path);
  // Adds the placed model's particle sets to the scene, each moved by
  // `transform` (model to world), named after `source`.
  void add_particles(const PlacedModel& placed, const glm::mat4& transform, const std::string& source);
  // The index of a texture in the scene, added on first use; missing files
  // still get a handle (its acquire fails) and are listed in missing_textures.
  int texture(const std::string& file);
  // A magenta box for references whose model is missing.
  std::pair<int, int> placeholder();

  // Texture file names that resolved to nothing, with how often each was used.
  const std::map<std::string, size_t>& missing_textures() const { return missing_textures_; }

 private:
  void place_particles(const ModelParticles& p, PlacedModel& placed);

  scene::Scene& scene_;
  ModelLibrary& library_;
  const vfs::Vfs& vfs_;
  float time_ = 0;
  std::map<std::string, PlacedModel> placed_;
  std::map<std::string, std::shared_ptr<const ParsedModel>> keep_;
  std::map<std::string, int> textures_;
  std::map<std::string, size_t> missing_textures_;
  std::map<int, std::string> missing_by_index_;
  std::optional<std::pair<int, int>> placeholder_;
};

}  // namespace lx::tes3
