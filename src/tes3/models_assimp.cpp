// Collada, OBJ, glTF and FBX models through Assimp, read from memory (the
// bytes may come from an archive). Node transforms are baked into the
// vertices so that a model is a flat list of shapes, like a NIF's view.
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <filesystem>
#include <functional>

#include "core/error.h"
#include "core/strings.h"
#include "tes3/models.h"

namespace lx::tes3 {

bool is_assimp_model(std::string_view path) {
  std::string p = to_lower(path);
  for (std::string_view ext : {".dae", ".obj", ".gltf", ".glb", ".fbx"})
    if (p.ends_with(ext)) return true;
  return false;
}

namespace {

glm::mat4 to_glm(const aiMatrix4x4& m) {
  // aiMatrix4x4 is row-major; glm is column-major.
  glm::mat4 out;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out[c][r] = m[r][c];
  return out;
}

}  // namespace

ParsedModel parse_with_assimp(std::span<const uint8_t> bytes, const std::string& name) {
  ParsedModel out;
  Assimp::Importer importer;
  std::string ext = std::filesystem::path(to_lower(name)).extension().string();
  if (!ext.empty()) ext = ext.substr(1);
  const aiScene* sc = importer.ReadFileFromMemory(
      bytes.data(), bytes.size(),
      aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_GenSmoothNormals | aiProcess_SortByPType,
      ext.c_str());
  if (!sc || !sc->mRootNode) {
    out.error = name + ": " + importer.GetErrorString();
    return out;
  }
  std::function<void(const aiNode*, const glm::mat4&, int)> walk = [&](const aiNode* node, const glm::mat4& parent,
                                                                       int depth) {
    if (depth > 256) return;
    glm::mat4 world = parent * to_glm(node->mTransformation);
    glm::mat3 normal_m = glm::transpose(glm::inverse(glm::mat3(world)));
    for (unsigned i = 0; i < node->mNumMeshes; ++i) {
      const aiMesh* m = sc->mMeshes[node->mMeshes[i]];
      if (!(m->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
      ModelShape s;
      s.mesh.name = m->mName.C_Str();
      for (unsigned v = 0; v < m->mNumVertices; ++v) {
        const aiVector3D& p = m->mVertices[v];
        s.mesh.positions.push_back(glm::vec3(world * glm::vec4(p.x, p.y, p.z, 1)));
        if (m->mNormals) {
          const aiVector3D& n = m->mNormals[v];
          s.mesh.normals.push_back(glm::normalize(normal_m * glm::vec3(n.x, n.y, n.z)));
        }
        if (m->mColors[0]) {
          const aiColor4D& c = m->mColors[0][v];
          s.mesh.colors.push_back({c.r, c.g, c.b, c.a});
        }
      }
      for (unsigned set = 0; set < AI_MAX_NUMBER_OF_TEXTURECOORDS && m->mTextureCoords[set]; ++set) {
        std::vector<glm::vec2> uv;
        // glTF and OBJ put v = 0 at the bottom; scene UVs have it at the top.
        for (unsigned v = 0; v < m->mNumVertices; ++v)
          uv.push_back({m->mTextureCoords[set][v].x, 1.0f - m->mTextureCoords[set][v].y});
        s.mesh.uvs.push_back(std::move(uv));
      }
      for (unsigned f = 0; f < m->mNumFaces; ++f) {
        const aiFace& face = m->mFaces[f];
        if (face.mNumIndices != 3) continue;
        for (int k = 0; k < 3; ++k) s.mesh.indices.push_back(face.mIndices[k]);
      }
      if (s.mesh.indices.empty()) continue;
      if (m->mMaterialIndex < sc->mNumMaterials) {
        const aiMaterial* mat = sc->mMaterials[m->mMaterialIndex];
        aiColor4D diffuse;
        if (mat->Get(AI_MATKEY_COLOR_DIFFUSE, diffuse) == AI_SUCCESS)
          s.material.diffuse = s.material.ambient = {diffuse.r, diffuse.g, diffuse.b};
        aiString tex;
        if (mat->GetTexture(aiTextureType_DIFFUSE, 0, &tex) == AI_SUCCESS)
          s.texture_files[static_cast<size_t>(scene::TextureSlot::Base)] = tex.C_Str();
      }
      s.material.vertex_colors =
          s.mesh.colors.empty() ? scene::VertexColorMode::Ignore : scene::VertexColorMode::AmbientDiffuse;
      s.mesh.compute_bounds();
      out.bounds.add(s.mesh.bounds);
      out.shapes.push_back(std::move(s));
    }
    for (unsigned c = 0; c < node->mNumChildren; ++c) walk(node->mChildren[c], world, depth + 1);
  };
  walk(sc->mRootNode, glm::mat4(1.0f), 0);
  if (out.shapes.empty()) out.error = name + ": no triangle meshes";
  return out;
}

}  // namespace lx::tes3
