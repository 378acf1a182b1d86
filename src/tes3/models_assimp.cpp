// Collada, OBJ, glTF and FBX models through Assimp, read from memory (the
// bytes may come from an archive). Node transforms are baked into the
// vertices so that a model is a flat list of shapes, like a NIF's view.
//
// Where the content goes follows OpenMW, which reads these formats through
// OpenSceneGraph's plugins (components/resource/scenemanager.cpp,
// loadNonNif) and then:
// - hides the node named "Collision" (found case-insensitively, by
//   SceneUtil::FindByNameVisitor, components/sceneutil/visitor.cpp: the last
//   match in depth-first order, not looking inside a match);
// - for Collada, uses the coordinates as written: OSG's dae reader
//   (src/osgPlugins/dae/daeReader.cpp) records <unit meter> but never scales
//   by it, and turns only a Y_UP or X_UP document to Z up (turnZUp: +90
//   degrees about X, or about Y). A Z_UP file, as Blender's exporters write
//   them, is used as is: 1 unit = 1 game unit, Z up, which is also what
//   OpenMW's Collada pipeline documentation asks of modellers ("Blender to
//   OpenMW with COLLADA": scale 70 applied at export, +Z up).
// Assimp instead turns every Collada document to Y up and multiplies by the
// unit (ColladaLoader::InternReadFile); so the up axis is ignored through
// AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION and OSG's rule applied here,
// and the <unit> element is left out of the text Assimp reads (5.2.5 has no
// option to ignore it; collada_text.h).
//
// Materials of Collada files as OSG's reader makes them (daeRMaterials.cpp):
// ambient and emission colours from the effect, the diffuse colour white
// when the diffuse is a texture, no lighting for <constant> shading.
#include "tes3/models_assimp.h"

#include <assimp/Importer.hpp>
#include <assimp/ColladaMetaData.h>
#include <assimp/IOStream.hpp>
#include <assimp/IOSystem.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/strings.h"
#include "tes3/assimp_worker.h"
#include "tes3/collada_text.h"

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

std::string extension_of(const std::string& name) {
  std::string ext = std::filesystem::path(to_lower(name)).extension().string();
  return ext.empty() ? ext : ext.substr(1);
}

std::string expected_for(const std::string& ext) {
  if (ext == "dae") return "a Collada document";
  if (ext == "obj") return "a Wavefront OBJ model";
  if (ext == "gltf" || ext == "glb") return "a glTF model";
  if (ext == "fbx") return "an FBX model";
  return "a model Assimp reads";
}

// OSG's turnZUp (daeReader.cpp), exactly: Y_UP turns +90 degrees about X
// (y -> z), X_UP +90 degrees about Y (which sends +X to -Z: such files stand
// on their heads in OpenMW too). Columns of glm matrices are written here.
glm::mat4 collada_to_z_up(ColladaUpAxis up) {
  switch (up) {
    case ColladaUpAxis::Z: return glm::mat4(1.0f);
    case ColladaUpAxis::Y: return glm::mat4(glm::vec4(1, 0, 0, 0), glm::vec4(0, 0, 1, 0), glm::vec4(0, -1, 0, 0), glm::vec4(0, 0, 0, 1));
    case ColladaUpAxis::X: return glm::mat4(glm::vec4(0, 0, -1, 0), glm::vec4(0, 1, 0, 0), glm::vec4(1, 0, 0, 0), glm::vec4(0, 0, 0, 1));
  }
  return glm::mat4(1.0f);
}

// A node's name as OSG gives it: the Collada name, else its id.
std::string node_name(const aiNode* n) {
  if (n->mName.length > 0) return n->mName.C_Str();
  aiString id;
  if (n->mMetaData && n->mMetaData->Get(AI_METADATA_COLLADA_ID, id)) return id.C_Str();
  return {};
}

// The node OpenMW hides: the last "Collision" in depth-first order below
// the root, not looking inside one found.
void find_collision(const aiNode* n, int depth, const aiNode*& found) {
  if (depth > 256) return;
  if (depth > 0 && iequals(node_name(n), "collision")) {
    found = n;
    return;
  }
  for (unsigned c = 0; c < n->mNumChildren; ++c) find_collision(n->mChildren[c], depth + 1, found);
}

// Every external texture the materials name, drawn or not, without repeats,
// in material order (ParsedModel::texture_names); "*N" names an embedded one.
std::vector<std::string> texture_names(const aiScene* sc) {
  std::vector<std::string> out;
  for (unsigned i = 0; i < sc->mNumMaterials; ++i) {
    const aiMaterial* mat = sc->mMaterials[i];
    if (!mat) continue;
    for (int type = aiTextureType_NONE; type <= AI_TEXTURE_TYPE_MAX; ++type)
      for (unsigned k = 0, n = mat->GetTextureCount(aiTextureType(type)); k < n; ++k) {
        aiString t;
        if (mat->GetTexture(aiTextureType(type), k, &t) != AI_SUCCESS || t.length == 0 || t.data[0] == '*') continue;
        if (std::find(out.begin(), out.end(), t.C_Str()) == out.end()) out.push_back(t.C_Str());
      }
  }
  return out;
}

// Files a model names besides itself (an OBJ's mtllib, a glTF's buffers):
// none, as in OpenMW (scenemanager.cpp: no find-file callback for the VFS).
// Assimp's memory reader would otherwise open them from the working folder.
class NoOtherFiles : public Assimp::IOSystem {
 public:
  bool Exists(const char*) const override { return false; }
  char getOsSeparator() const override { return '/'; }
  Assimp::IOStream* Open(const char*, const char*) override { return nullptr; }
  void Close(Assimp::IOStream* s) override { delete s; }
};

bool finite(const aiVector3D& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

struct Converter {
  const aiScene* sc;
  const aiNode* hidden;
  bool collada;
  ParsedModel& out;

  void material(const aiMaterial* mat, ModelShape& s) {
    aiString str;
    if (mat->Get(AI_MATKEY_NAME, str) == AI_SUCCESS) s.material.name = str.C_Str();
    aiColor4D c;
    if (mat->Get(AI_MATKEY_COLOR_DIFFUSE, c) == AI_SUCCESS) s.material.diffuse = s.material.ambient = {c.r, c.g, c.b};
    // OBJ, glTF and FBX keep ambient = diffuse (their ambient terms are rarely meant for Morrowind's lighting).
    if (collada && mat->Get(AI_MATKEY_COLOR_AMBIENT, c) == AI_SUCCESS) s.material.ambient = {c.r, c.g, c.b};
    if (mat->Get(AI_MATKEY_COLOR_EMISSIVE, c) == AI_SUCCESS) s.material.emissive = {c.r, c.g, c.b};
    int flag = 0;
    if (mat->Get(AI_MATKEY_TWOSIDED, flag) == AI_SUCCESS) s.material.two_sided = flag != 0;
    int shading = 0;
    if (collada && mat->Get(AI_MATKEY_SHADING_MODEL, shading) == AI_SUCCESS && shading == aiShadingMode_NoShading)
      s.material.lighting = false;
    if (mat->GetTexture(aiTextureType_DIFFUSE, 0, &str) == AI_SUCCESS)
      s.texture_files[static_cast<size_t>(scene::TextureSlot::Base)] = str.C_Str();
  }

  void mesh(const aiMesh* m, const glm::mat4& world) {
    if (!(m->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) || !m->mVertices) return;
    glm::mat3 normal_m = glm::transpose(glm::inverse(glm::mat3(world)));
    ModelShape s;
    s.mesh.name = m->mName.C_Str();
    for (unsigned v = 0; v < m->mNumVertices; ++v) {
      const aiVector3D& p = m->mVertices[v];
      if (!finite(p) && out.error.empty())
        out.error = "shape '" + s.mesh.name + "': vertex " + std::to_string(v) + " is not at a finite position";
      s.mesh.positions.push_back(glm::vec3(world * glm::vec4(p.x, p.y, p.z, 1)));
      if (m->mNormals) {
        const aiVector3D& n = m->mNormals[v];
        glm::vec3 wn = glm::normalize(normal_m * glm::vec3(n.x, n.y, n.z));
        // Degenerate faces give Assimp's smooth normals NaNs.
        s.mesh.normals.push_back(std::isfinite(wn.x) && std::isfinite(wn.y) && std::isfinite(wn.z) ? wn
                                                                                                   : glm::vec3(0, 0, 1));
      }
      if (m->mColors[0]) {
        const aiColor4D& c = m->mColors[0][v];
        s.mesh.colors.push_back({c.r, c.g, c.b, c.a});
      }
    }
    for (unsigned set = 0; set < AI_MAX_NUMBER_OF_TEXTURECOORDS && m->mTextureCoords[set]; ++set) {
      std::vector<glm::vec2> uv;
      // Collada, glTF and OBJ put v = 0 at the bottom; scene UVs have it at the top.
      for (unsigned v = 0; v < m->mNumVertices; ++v)
        uv.push_back({m->mTextureCoords[set][v].x, 1.0f - m->mTextureCoords[set][v].y});
      s.mesh.uvs.push_back(std::move(uv));
    }
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
      const aiFace& face = m->mFaces[f];
      if (face.mNumIndices != 3 || !face.mIndices) continue;
      if (face.mIndices[0] >= m->mNumVertices || face.mIndices[1] >= m->mNumVertices ||
          face.mIndices[2] >= m->mNumVertices)
        continue;
      for (int k = 0; k < 3; ++k) s.mesh.indices.push_back(face.mIndices[k]);
    }
    if (s.mesh.indices.empty()) return;
    if (m->mMaterialIndex < sc->mNumMaterials && sc->mMaterials[m->mMaterialIndex])
      material(sc->mMaterials[m->mMaterialIndex], s);
    s.material.vertex_colors =
        s.mesh.colors.empty() ? scene::VertexColorMode::Ignore : scene::VertexColorMode::AmbientDiffuse;
    s.mesh.compute_bounds();
    out.bounds.add(s.mesh.bounds);
    out.shapes.push_back(std::move(s));
  }

  void node(const aiNode* n, const glm::mat4& parent, int depth) {
    if (depth > 256 || n == hidden) return;
    glm::mat4 world = parent * to_glm(n->mTransformation);
    for (unsigned i = 0; i < n->mNumMeshes; ++i)
      if (n->mMeshes[i] < sc->mNumMeshes && sc->mMeshes[n->mMeshes[i]]) mesh(sc->mMeshes[n->mMeshes[i]], world);
    for (unsigned c = 0; c < n->mNumChildren; ++c) node(n->mChildren[c], world, depth + 1);
  }
};

}  // namespace

ParsedModel import_with_assimp(std::span<const uint8_t> bytes, const std::string& name) {
  ParsedModel out;
  const std::string ext = extension_of(name);
  const bool collada = ext == "dae";
  PreparedCollada dae;
  if (collada) {
    dae = prepare_collada({reinterpret_cast<const char*>(bytes.data()), bytes.size()});
    bytes = {reinterpret_cast<const uint8_t*>(dae.text.data()), dae.text.size()};
  }
  Assimp::Importer importer;
  importer.SetIOHandler(new NoOtherFiles);  // the importer owns it
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_USE_COLLADA_NAMES, true);  // node names as OSG's
  const aiScene* sc = importer.ReadFileFromMemory(bytes.data(), bytes.size(),
                                                  aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                                      aiProcess_GenSmoothNormals | aiProcess_SortByPType |
                                                      aiProcess_ValidateDataStructure,
                                                  ext.c_str());
  if (!sc || !sc->mRootNode) {
    out.error = name + ": parse error: expected " + expected_for(ext) + "; Assimp: " + importer.GetErrorString();
    return out;
  }
  const aiNode* hidden = nullptr;
  find_collision(sc->mRootNode, 0, hidden);
  Converter conv{sc, hidden, collada, out};
  conv.node(sc->mRootNode, collada ? collada_to_z_up(dae.up) : glm::mat4(1.0f), 0);
  if (!out.error.empty()) {
    ParsedModel failed;
    failed.error = name + ": parse error: " + out.error;
    return failed;
  }
  out.texture_names = texture_names(sc);
  if (out.shapes.empty()) {
    out.error = name + ": parse error: expected " + expected_for(ext) +
                " with at least one mesh of triangles or polygons outside its Collision node; found none";
  }
  return out;
}

ParsedModel parse_with_assimp(std::span<const uint8_t> bytes, const std::string& name) {
  return parse_with_assimp(bytes, name, WorkerLimits{});
}

ParsedModel parse_with_assimp(std::span<const uint8_t> bytes, const std::string& name, const WorkerLimits& limits) {
  WorkerResult r = run_in_worker([&] { return encode_model(import_with_assimp(bytes, name)); }, limits);
  if (!r.ok) {
    ParsedModel out;
    out.error = name + ": parse error: reading it as " + expected_for(extension_of(name)) + " through Assimp, " +
                r.error;
    return out;
  }
  return decode_model(r.data, name);
}

}  // namespace lx::tes3
