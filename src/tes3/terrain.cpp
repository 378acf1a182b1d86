#include "tes3/terrain.h"

#include <algorithm>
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

  // The texture file of tile (tx, ty), -1..16 reaching into the neighbours
  // so that layers blend across cell edges; a missing neighbour lends the
  // cell's own edge tile.
  auto tile_file = [&](int tx, int ty) -> std::string {
    int ncx = cx, ncy = cy;
    if (tx < 0 || tx >= kTiles || ty < 0 || ty >= kTiles) {
      int ox = tx < 0 ? -1 : (tx >= kTiles ? 1 : 0), oy = ty < 0 ? -1 : (ty >= kTiles ? 1 : 0);
      const MergedLand* n = world.land(cx + ox, cy + oy);
      if (n && n->land.textures_valid()) {
        ncx += ox;
        ncy += oy;
        tx -= ox * kTiles;
        ty -= oy * kTiles;
      } else {
        tx = std::clamp(tx, 0, kTiles - 1);
        ty = std::clamp(ty, 0, kTiles - 1);
      }
    }
    const MergedLand* l = (ncx == cx && ncy == cy) ? ml : world.land(ncx, ncy);
    uint16_t v = l->land.textures_valid() ? (*l->land.textures)[static_cast<size_t>(ty) * kTiles + tx] : 0;
    if (v > 0)
      if (auto t = world.land_texture(l->file, v)) return *t;
    return "_land_default.dds";
  };

  // Each vertex takes its weight for a texture from the tiles it touches:
  // one inside a tile, two on an edge, four at a corner. Interpolated over
  // the quads, that blends neighbouring textures across the 256 units
  // around each tile edge, as OpenMW's 2x-upscaled, filtered blend map does
  // (its quarter-tile shift is not reproduced).
  std::map<std::string, std::vector<float>> weight;  // per texture, per vertex
  for (int y = 0; y < kSide; ++y)
    for (int x = 0; x < kSide; ++x) {
      int xs[2] = {x / kQuadsPerTile, x / kQuadsPerTile}, ys[2] = {y / kQuadsPerTile, y / kQuadsPerTile};
      int nx = 1, ny = 1;
      if (x % kQuadsPerTile == 0) xs[0] = x / kQuadsPerTile - 1, nx = 2;
      if (y % kQuadsPerTile == 0) ys[0] = y / kQuadsPerTile - 1, ny = 2;
      float share = 1.0f / float(nx * ny);
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          auto& w = weight[tile_file(xs[i], ys[j])];
          if (w.empty()) w.assign(esm::kLandVertices, 0.0f);
          w[static_cast<size_t>(y) * kSide + x] += share;
        }
    }

  // Layer order: the texture with the most weight is the opaque base; the
  // others follow by name, each blended over what is below with alpha
  // w_k / (w_0 + ... + w_k), so that the result is exactly sum w_k T_k.
  std::vector<std::string> order;
  for (const auto& [file, w] : weight) order.push_back(file);
  auto total = [&](const std::string& f) {
    double t = 0;
    for (float v : weight[f]) t += v;
    return t;
  };
  auto heaviest = std::max_element(order.begin(), order.end(),
                                    [&](const std::string& a, const std::string& b) { return total(a) < total(b); });
  std::rotate(order.begin(), heaviest, heaviest + 1);

  scene::Mesh grid;
  grid.uvs.resize(1);
  for (int y = 0; y < kSide; ++y)
    for (int x = 0; x < kSide; ++x) {
      grid.positions.push_back(origin + glm::vec3(x * kSpacing, y * kSpacing, at(x, y)));
      grid.normals.push_back(normal(x, y));
      // One texture repeat per 512-unit tile; v grows southwards (v = 0 is the image top).
      grid.uvs[0].push_back({x * kSpacing / kTileSize, -(y * kSpacing) / kTileSize});
    }
  for (uint32_t qy = 0; qy + 1 < kSide; ++qy)
    for (uint32_t qx = 0; qx + 1 < kSide; ++qx) {
      uint32_t a = qy * kSide + qx, b = a + 1, c = a + kSide, d = c + 1;
      // Counter-clockwise seen from above (+Z).
      for (uint32_t i : {a, b, d, a, d, c}) grid.indices.push_back(i);
    }
  grid.compute_bounds();

  std::vector<float> below(esm::kLandVertices, 0.0f);  // sum of the weights of the layers so far
  int base_instance = -1;
  for (size_t k = 0; k < order.size(); ++k) {
    const std::string& file = order[k];
    const std::vector<float>& w = weight[file];
    scene::Mesh mesh = grid;
    mesh.name = "terrain " + file;
    mesh.colors.resize(esm::kLandVertices);
    for (size_t i = 0; i < esm::kLandVertices; ++i) {
      below[i] += w[i];
      float alpha = k == 0 ? 1.0f : (below[i] > 0.0f ? w[i] / below[i] : 0.0f);
      glm::vec3 rgb(1.0f);
      if (colored) rgb = glm::vec3(land.colors[i * 3], land.colors[i * 3 + 1], land.colors[i * 3 + 2]) / 255.0f;
      mesh.colors[i] = glm::vec4(rgb, alpha);
    }
    scene::Material mat;
    mat.name = mesh.name;
    mat.vertex_colors = scene::VertexColorMode::AmbientDiffuse;  // VCLR, and the layer's weight as alpha
    mat.slot(scene::TextureSlot::Base).texture = models.texture(file);
    if (k > 0) {
      mat.alpha_mode = scene::AlphaMode::Blend;
      mat.src_blend = scene::BlendFactor::SrcAlpha;
      mat.dst_blend = scene::BlendFactor::InvSrcAlpha;
      mat.depth_write = false;
      mat.sort = false;  // layer order is what makes the weights add up
    }
    stats.triangles += mesh.triangle_count();
    int mi = static_cast<int>(scene.meshes.size());
    scene.meshes.push_back(std::move(mesh));
    int ma = static_cast<int>(scene.materials.size());
    scene.materials.push_back(std::move(mat));
    scene::Instance inst;
    inst.mesh = mi;
    inst.material = ma;
    inst.source = "LAND " + std::to_string(cx) + "," + std::to_string(cy);
    if (k > 0) inst.overlay_of = base_instance;
    scene.instances.push_back(inst);
    if (k == 0) base_instance = static_cast<int>(scene.instances.size()) - 1;
    ++stats.meshes;
  }
  stats.textures = order.size();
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
