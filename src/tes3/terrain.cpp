#include "tes3/terrain.h"

#include <map>

namespace lx::tes3 {

namespace {
constexpr int kSide = esm::kLandSide;           // 65
constexpr int kTiles = esm::kLandTextureSide;   // 16
constexpr int kQuadsPerTile = (kSide - 1) / kTiles;  // 4
constexpr float kSpacing = 128.0f;
constexpr float kTileSize = 512.0f;
}  // namespace

TerrainStats add_terrain(const World& world, int32_t cx, int32_t cy, SceneModels& models, scene::Scene& scene) {
  TerrainStats stats;
  const MergedLand* ml = world.land(cx, cy);
  if (!ml) return stats;
  const esm::Land& land = ml->land;

  std::vector<float> h(esm::kLandVertices, esm::kLandDefaultHeight);
  if (land.heights_valid()) {
    auto d = land.heights->decode();
    std::copy(d.begin(), d.end(), h.begin());
  }
  auto at = [&](int x, int y) { return h[static_cast<size_t>(y) * kSide + x]; };
  glm::vec3 origin{cx * esm::kLandCellSize, cy * esm::kLandCellSize, 0.0f};
  auto normal = [&](int x, int y) -> glm::vec3 {
    size_t i = (static_cast<size_t>(y) * kSide + x) * 3;
    if (land.heights_valid() && land.normals.size() == esm::kLandVertices * 3) {
      glm::vec3 n(land.normals[i], land.normals[i + 1], land.normals[i + 2]);
      if (glm::length(n) > 0) return glm::normalize(n);
    }
    float dx = at(std::min(x + 1, kSide - 1), y) - at(std::max(x - 1, 0), y);
    float dy = at(x, std::min(y + 1, kSide - 1)) - at(x, std::max(y - 1, 0));
    return glm::normalize(glm::vec3(-dx, -dy, 2.0f * kSpacing));
  };
  bool colored = land.colors_valid();

  // Tiles grouped by the texture file they show.
  std::map<std::string, std::vector<std::pair<int, int>>> groups;
  for (int ty = 0; ty < kTiles; ++ty)
    for (int tx = 0; tx < kTiles; ++tx) {
      uint16_t v = land.textures_valid() ? (*land.textures)[static_cast<size_t>(ty) * kTiles + tx] : 0;
      std::string file = "_land_default.dds";
      if (v > 0) {
        if (auto t = world.land_texture(ml->file, v)) file = *t;
      }
      groups[file].push_back({tx, ty});
    }

  for (const auto& [file, tiles] : groups) {
    scene::Mesh mesh;
    mesh.name = "terrain " + file;
    mesh.uvs.resize(1);
    for (auto [tx, ty] : tiles) {
      uint32_t base = static_cast<uint32_t>(mesh.positions.size());
      for (int qy = 0; qy <= kQuadsPerTile; ++qy)
        for (int qx = 0; qx <= kQuadsPerTile; ++qx) {
          int x = tx * kQuadsPerTile + qx, y = ty * kQuadsPerTile + qy;
          mesh.positions.push_back(origin + glm::vec3(x * kSpacing, y * kSpacing, at(x, y)));
          mesh.normals.push_back(normal(x, y));
          // One texture repeat per 512-unit tile; v grows southwards (v = 0 is the image top).
          mesh.uvs[0].push_back({x * kSpacing / kTileSize, -(y * kSpacing) / kTileSize});
          if (colored) {
            size_t i = (static_cast<size_t>(y) * kSide + x) * 3;
            mesh.colors.push_back({land.colors[i] / 255.0f, land.colors[i + 1] / 255.0f, land.colors[i + 2] / 255.0f, 1});
          }
        }
      constexpr uint32_t row = kQuadsPerTile + 1;
      for (uint32_t qy = 0; qy < kQuadsPerTile; ++qy)
        for (uint32_t qx = 0; qx < kQuadsPerTile; ++qx) {
          uint32_t a = base + qy * row + qx, b = a + 1, c = a + row, d = c + 1;
          // Counter-clockwise seen from above (+Z).
          for (uint32_t i : {a, b, d, a, d, c}) mesh.indices.push_back(i);
        }
    }
    mesh.compute_bounds();
    scene::Material mat;
    mat.name = mesh.name;
    mat.vertex_colors = colored ? scene::VertexColorMode::AmbientDiffuse : scene::VertexColorMode::Ignore;
    mat.slot(scene::TextureSlot::Base).texture = models.texture(file);
    stats.triangles += mesh.triangle_count();
    int mi = static_cast<int>(scene.meshes.size());
    scene.meshes.push_back(std::move(mesh));
    int ma = static_cast<int>(scene.materials.size());
    scene.materials.push_back(std::move(mat));
    scene::Instance inst;
    inst.mesh = mi;
    inst.material = ma;
    inst.source = "LAND " + std::to_string(cx) + "," + std::to_string(cy);
    scene.instances.push_back(inst);
    ++stats.meshes;
  }
  stats.textures = groups.size();
  return stats;
}

void add_water(scene::Scene& scene, glm::vec2 mn, glm::vec2 mx, float z) {
  scene::Mesh m;
  m.name = "water";
  m.positions = {{mn.x, mn.y, z}, {mx.x, mn.y, z}, {mx.x, mx.y, z}, {mn.x, mx.y, z}};
  m.normals.assign(4, glm::vec3(0, 0, 1));
  m.indices = {0, 1, 2, 0, 2, 3};
  m.compute_bounds();
  scene::Material mat;
  mat.name = "water";
  mat.ambient = mat.diffuse = {0.12f, 0.28f, 0.42f};
  mat.alpha = 0.65f;
  mat.alpha_mode = scene::AlphaMode::Blend;
  mat.depth_write = false;
  mat.two_sided = true;
  mat.vertex_colors = scene::VertexColorMode::Ignore;
  int mi = static_cast<int>(scene.meshes.size());
  scene.meshes.push_back(std::move(m));
  int ma = static_cast<int>(scene.materials.size());
  scene.materials.push_back(std::move(mat));
  scene::Instance inst;
  inst.mesh = mi;
  inst.material = ma;
  inst.source = "water";
  scene.instances.push_back(inst);
}

}  // namespace lx::tes3
