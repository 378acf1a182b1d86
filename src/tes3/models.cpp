#include "tes3/models.h"

#include "core/error.h"
#include "core/strings.h"
#include "tes3/textures.h"
#include "vfs/vfs.h"

namespace lx::tes3 {

std::shared_ptr<const ParsedModel> ModelLibrary::get(const std::string& path) {
  std::string key = normalize_path(path);
  {
    std::lock_guard lock(mutex_);
    if (auto it = models_.find(key); it != models_.end()) return it->second;
  }
  auto model = std::make_shared<ParsedModel>();
  try {
    vfs::FileData data = vfs_.read(key);
    *model = is_assimp_model(key) ? parse_with_assimp(data.bytes, key) : parse_nif(data.bytes, key);
  } catch (const Error& e) {
    model->error = e.what();
  }
  std::lock_guard lock(mutex_);
  return models_.emplace(key, std::move(model)).first->second;
}

size_t ModelLibrary::parsed() const {
  std::lock_guard lock(mutex_);
  return models_.size();
}

SceneModels::SceneModels(scene::Scene& scene, ModelLibrary& library, const vfs::Vfs& vfs, float time)
    : scene_(scene), library_(library), vfs_(vfs), time_(time) {}

int SceneModels::texture(const std::string& file) {
  std::string key = normalize_path(file);
  if (auto it = textures_.find(key); it != textures_.end()) return it->second;
  std::optional<std::string> path = vfs_.resolve_texture(file);
  int index = static_cast<int>(scene_.textures.size());
  if (!path) {
    ++missing_textures_[key];
    missing_by_index_[index] = key;
  }
  scene_.textures.push_back(
      vfs_texture(vfs_, path ? *path : vfs::Vfs::texture_candidates(file).front()));
  textures_[key] = index;
  return index;
}

const PlacedModel& SceneModels::place(const std::string& path) {
  std::string key = normalize_path(path);
  if (auto it = placed_.find(key); it != placed_.end()) {
    // A texture counted missing once per use, not per model.
    auto count = [&](int mat) {
      for (const auto& b : scene_.materials[mat].textures)
        if (b.texture >= 0)
          if (auto m = missing_by_index_.find(b.texture); m != missing_by_index_.end()) ++missing_textures_[m->second];
    };
    for (const auto& [mesh, mat] : it->second.parts) count(mat);
    for (const auto& p : it->second.particles) count(p.material);
    return it->second;
  }
  std::shared_ptr<const ParsedModel> model = library_.get(key);
  keep_[key] = model;
  PlacedModel placed;
  placed.model = model.get();
  if (model->ok()) {
    for (const ModelShape& s : model->shapes) {
      scene::Material m = s.material;
      for (size_t slot = 0; slot < scene::kTextureSlots; ++slot)
        if (!s.texture_files[slot].empty()) m.textures[slot].texture = texture(s.texture_files[slot]);
      int mesh = static_cast<int>(scene_.meshes.size());
      scene_.meshes.push_back(s.mesh);
      int mat = static_cast<int>(scene_.materials.size());
      scene_.materials.push_back(std::move(m));
      placed.parts.push_back({mesh, mat});
    }
    for (const ModelParticles& p : model->particles) place_particles(p, placed);
  }
  return placed_.emplace(key, std::move(placed)).first->second;
}

// A particle system at the build's time, in its own material (textures
// resolved as shapes' are); its particles stay in particle-system space.
void SceneModels::place_particles(const ModelParticles& p, PlacedModel& placed) {
  scene::Particles set;
  scene::Material m = p.material;
  for (size_t slot = 0; slot < scene::kTextureSlots; ++slot)
    if (!p.texture_files[slot].empty()) m.textures[slot].texture = texture(p.texture_files[slot]);
  set.material = static_cast<int>(scene_.materials.size());
  scene_.materials.push_back(std::move(m));
  set.transform = p.transform;
  for (const nif::Particle& q : nif::simulate(p.system, time_, p.seed)) {
    set.positions.push_back({q.position.x, q.position.y, q.position.z});
    set.sizes.push_back(q.size);
    set.colors.push_back({q.color.r, q.color.g, q.color.b, q.color.a});
  }
  placed.particles.push_back(std::move(set));
}

void SceneModels::add_particles(const PlacedModel& placed, const glm::mat4& transform, const std::string& source) {
  for (const scene::Particles& p : placed.particles) {
    scene::Particles set = p;
    set.transform = transform * p.transform;
    set.source = source;
    scene_.particles.push_back(std::move(set));
  }
}

std::pair<int, int> SceneModels::placeholder() {
  if (placeholder_) return *placeholder_;
  scene::Mesh box;
  box.name = "missing model";
  const float h = 16.0f;
  // Six faces, four vertices each, so that every face has its own normal.
  const glm::vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int a = 0; a < 3; ++a)
    for (float sgn : {1.0f, -1.0f}) {
      glm::vec3 n = axes[a] * sgn, u = axes[(a + 1) % 3], v = glm::cross(n, u);
      uint32_t base = static_cast<uint32_t>(box.positions.size());
      for (auto [du, dv] : {std::pair{-1.f, -1.f}, {1.f, -1.f}, {1.f, 1.f}, {-1.f, 1.f}}) {
        box.positions.push_back((n + u * du + v * dv) * h);
        box.normals.push_back(n);
      }
      for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) box.indices.push_back(base + i);
    }
  box.compute_bounds();
  scene::Material m;
  m.name = "missing model";
  m.diffuse = m.ambient = {1, 0, 1};
  m.emissive = {0.6f, 0, 0.6f};
  m.two_sided = true;
  int mesh = static_cast<int>(scene_.meshes.size());
  scene_.meshes.push_back(std::move(box));
  int mat = static_cast<int>(scene_.materials.size());
  scene_.materials.push_back(std::move(m));
  placeholder_ = {mesh, mat};
  return *placeholder_;
}

}  // namespace lx::tes3
