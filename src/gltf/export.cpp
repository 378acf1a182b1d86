// Nodes, meshes, lights and the camera; the files. Materials and textures
// are in materials.cpp.
#include "gltf/export.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstring>
#include <fstream>
#include <map>

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtx/matrix_decompose.hpp>

#include "core/error.h"
#include "core/progress.h"
#include "gltf/builder.h"
#include "scene/lighting.h"

namespace lx::gltf {
namespace {

constexpr int kFloat = 5126, kUShort = 5123, kUInt = 5125;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

// Morrowind's Z-up game units to glTF's Y-up metres: (x, y, z) -> (x, z, -y) / u.
glm::mat4 to_gltf(float units_per_metre) {
  float s = 1.0f / units_per_metre;
  glm::mat4 c(0.0f);
  c[0] = {s, 0, 0, 0};   // +X east stays +X
  c[1] = {0, 0, -s, 0};  // +Y north becomes -Z (glTF's forward)
  c[2] = {0, s, 0, 0};   // +Z up becomes +Y
  c[3] = {0, 0, 0, 1};
  return c;
}

void set_trs(tinygltf::Node& n, const glm::mat4& m) {
  glm::vec3 scale, translation, skew;
  glm::quat rotation;
  glm::vec4 perspective;
  if (!glm::decompose(m, scale, rotation, translation, skew, perspective)) return;
  n.translation = {translation.x, translation.y, translation.z};
  rotation = glm::normalize(rotation);
  n.rotation = {rotation.x, rotation.y, rotation.z, rotation.w};
  if (glm::any(glm::notEqual(scale, glm::vec3(1.0f))) ) n.scale = {scale.x, scale.y, scale.z};
}

tinygltf::Value tags_value(const Builder& b, const scene::Object& o) {
  tinygltf::Value::Object obj;
  for (const auto& [k, v] : o.tags) obj[k] = tinygltf::Value(b.utf8(v));
  return tinygltf::Value(std::move(obj));
}

// Accessors of one scene mesh, written once and shared by every primitive
// that draws it.
struct MeshAccessors {
  int positions = -1, normals = -1, colors = -1, indices = -1;
  std::vector<int> uvs;
};

struct Writer {
  Builder& b;
  std::map<int, MeshAccessors> accessors;                     // scene mesh -> its accessors
  std::map<std::vector<std::pair<int, int>>, int> meshes;    // parts -> glTF mesh

  int accessor(int view, int component, int type, size_t count, std::vector<double> min = {},
               std::vector<double> max = {}) {
    tinygltf::Accessor a;
    a.bufferView = view;
    a.componentType = component;
    a.type = type;
    a.count = count;
    a.minValues = std::move(min);
    a.maxValues = std::move(max);
    b.model.accessors.push_back(std::move(a));
    return static_cast<int>(b.model.accessors.size()) - 1;
  }

  const MeshAccessors& mesh_accessors(int index) {
    if (auto it = accessors.find(index); it != accessors.end()) return it->second;
    const scene::Mesh& m = b.scene.meshes[index];
    MeshAccessors a;
    size_t n = m.positions.size();
    scene::Bounds box;
    for (const auto& p : m.positions) box.add(p);
    a.positions = accessor(b.add_view(m.positions.data(), n * 12, kArrayBuffer), kFloat, TINYGLTF_TYPE_VEC3, n,
                           {box.min.x, box.min.y, box.min.z}, {box.max.x, box.max.y, box.max.z});
    if (m.normals.size() == n) {
      // glTF requires unit normals; a zero normal (a degenerate face's) points up.
      std::vector<glm::vec3> unit(n);
      for (size_t i = 0; i < n; ++i) {
        float len = glm::length(m.normals[i]);
        unit[i] = len > 1e-12f ? m.normals[i] / len : glm::vec3(0, 0, 1);
      }
      a.normals = accessor(b.add_view(unit.data(), n * 12, kArrayBuffer), kFloat, TINYGLTF_TYPE_VEC3, n);
    }
    for (const auto& uv : m.uvs)
      a.uvs.push_back(uv.size() == n ? accessor(b.add_view(uv.data(), n * 8, kArrayBuffer), kFloat, TINYGLTF_TYPE_VEC2, n)
                                     : -1);
    if (m.colors.size() == n) {
      std::vector<glm::vec4> c(n);
      for (size_t i = 0; i < n; ++i) c[i] = glm::clamp(m.colors[i], 0.0f, 1.0f);
      a.colors = accessor(b.add_view(c.data(), n * 16, kArrayBuffer), kFloat, TINYGLTF_TYPE_VEC4, n);
    }
    // 16-bit indices where they fit (65535 is the restart value glTF forbids).
    if (n < 65535) {
      std::vector<uint16_t> idx(m.indices.begin(), m.indices.end());
      a.indices = accessor(b.add_view(idx.data(), idx.size() * 2, kElementArrayBuffer), kUShort, TINYGLTF_TYPE_SCALAR,
                           idx.size());
    } else {
      a.indices = accessor(b.add_view(m.indices.data(), m.indices.size() * 4, kElementArrayBuffer), kUInt,
                           TINYGLTF_TYPE_SCALAR, m.indices.size());
    }
    return accessors.emplace(index, std::move(a)).first->second;
  }

  // A mesh that no primitive can come from (no triangles, or indices past
  // its vertices) is left out.
  bool drawable(const scene::Mesh& m) const {
    if (m.indices.empty() || m.indices.size() % 3 || m.positions.empty()) return false;
    return *std::max_element(m.indices.begin(), m.indices.end()) < m.positions.size();
  }

  int mesh(const std::vector<std::pair<int, int>>& parts) {
    if (auto it = meshes.find(parts); it != meshes.end()) return it->second;
    tinygltf::Mesh g;
    for (auto [mi, ma] : parts) {
      if (mi < 0 || mi >= static_cast<int>(b.scene.meshes.size())) continue;
      const scene::Mesh& m = b.scene.meshes[mi];
      if (!drawable(m)) continue;
      if (g.name.empty()) g.name = b.utf8(m.name);
      const MeshAccessors& a = mesh_accessors(mi);
      tinygltf::Primitive p;
      p.mode = TINYGLTF_MODE_TRIANGLES;
      p.indices = a.indices;
      p.attributes["POSITION"] = a.positions;
      if (a.normals >= 0) p.attributes["NORMAL"] = a.normals;
      for (size_t k = 0; k < a.uvs.size(); ++k)
        if (a.uvs[k] >= 0) p.attributes[fmt::format("TEXCOORD_{}", k)] = a.uvs[k];
      p.material = b.material(ma);
      // COLOR_0 multiplies the base colour, as Morrowind's vertex colours do
      // when they stand for ambient and diffuse, or for emissive in an unlit
      // material (materials.cpp); as emissive in a lit one they are lost.
      const scene::Material* sm = ma >= 0 && ma < static_cast<int>(b.scene.materials.size()) ? &b.scene.materials[ma] : nullptr;
      bool colors = sm && (sm->vertex_colors == scene::VertexColorMode::AmbientDiffuse ||
                           (sm->vertex_colors == scene::VertexColorMode::Emissive && !sm->lighting));
      if (a.colors >= 0 && colors) p.attributes["COLOR_0"] = a.colors;
      // A texture on a UV set the mesh lacks would make the file invalid.
      if (p.material >= 0) {
        tinygltf::Material& gm = b.model.materials[p.material];
        for (tinygltf::TextureInfo* t : {&gm.pbrMetallicRoughness.baseColorTexture, &gm.emissiveTexture})
          if (t->index >= 0 && !p.attributes.count(fmt::format("TEXCOORD_{}", t->texCoord))) {
            b.report.warnings.push_back(fmt::format("material {}: texture on UV set {}, which mesh {} lacks: dropped",
                                                    gm.name, t->texCoord, g.name));
            t->index = -1;
            t->texCoord = 0;
          }
      }
      g.primitives.push_back(std::move(p));
    }
    int out = -1;
    if (!g.primitives.empty()) {
      out = static_cast<int>(b.model.meshes.size());
      b.report.primitives += g.primitives.size();
      b.model.meshes.push_back(std::move(g));
    }
    meshes[parts] = out;
    return out;
  }
};

}  // namespace

Builder::Builder(const scene::Scene& s, const ExportOptions& o, ExportReport& r) : scene(s), options(o), report(r) {
  model.buffers.emplace_back();
}

std::string Builder::utf8(std::string_view bytes) const {
  if (options.to_utf8) return options.to_utf8(bytes);
  std::string out;
  for (unsigned char c : bytes) {
    if (c < 0x80) {
      out += static_cast<char>(c);
    } else {  // Latin-1
      out += static_cast<char>(0xC0 | (c >> 6));
      out += static_cast<char>(0x80 | (c & 0x3F));
    }
  }
  return out;
}

int Builder::add_view(const void* data, size_t bytes, int target) {
  std::vector<unsigned char>& buf = model.buffers[0].data;
  while (buf.size() % 4) buf.push_back(0);
  tinygltf::BufferView v;
  v.buffer = 0;
  v.byteOffset = buf.size();
  v.byteLength = bytes;
  v.target = target;
  buf.resize(buf.size() + bytes);
  if (bytes) std::memcpy(buf.data() + v.byteOffset, data, bytes);
  model.bufferViews.push_back(v);
  return static_cast<int>(model.bufferViews.size()) - 1;
}

double light_intensity(float radius, float units_per_metre) {
  double r = scene::effective_radius(radius) / units_per_metre;
  return r * r / 9.0;
}

ExportReport write_gltf(const scene::Scene& scene, const std::filesystem::path& path, const ExportOptions& options) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext != ".glb" && ext != ".gltf") throw Error(fmt::format("{}: the file name must end in .glb or .gltf", path.string()));

  ExportReport report;
  Builder b(scene, options, report);
  b.binary = ext == ".glb";
  if (!b.binary) {
    std::string stem;
    for (char c : path.stem().string()) stem += std::isalnum(static_cast<unsigned char>(c)) || c == '-' ? c : '_';
    b.image_dir = path.parent_path() / (stem + "_textures");
    b.image_uri_prefix = stem + "_textures/";
  }
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  glm::mat4 c = to_gltf(options.units_per_metre);
  Writer w{b, {}, {}};
  tinygltf::Scene gs;
  gs.name = b.utf8(scene.name);
  tinygltf::Value::Object scene_extras;
  scene_extras["name"] = tinygltf::Value(b.utf8(scene.name));
  scene_extras["interior"] = tinygltf::Value(scene.environment.interior);
  gs.extras = tinygltf::Value(std::move(scene_extras));

  // One node per object and transform: a reference's parts are one mesh.
  struct Group {
    int object = -1;
    glm::mat4 transform{1.0f};
    std::vector<std::pair<int, int>> parts;
    size_t triangles = 0, instances = 0;
    std::string source;
  };
  std::vector<Group> groups;
  std::map<std::pair<int, std::array<float, 16>>, size_t> by_key;
  for (const scene::Instance& inst : scene.instances) {
    if (inst.mesh < 0 || inst.mesh >= static_cast<int>(scene.meshes.size())) continue;
    size_t g;
    if (inst.object >= 0) {
      std::array<float, 16> m;
      std::memcpy(m.data(), &inst.transform[0][0], sizeof m);
      auto [it, fresh] = by_key.try_emplace({inst.object, m}, groups.size());
      if (fresh) groups.push_back({inst.object, inst.transform, {}, 0, 0, inst.source});
      g = it->second;
    } else {
      g = groups.size();
      groups.push_back({-1, inst.transform, {}, 0, 0, inst.source});
    }
    groups[g].parts.push_back({inst.mesh, inst.material});
    groups[g].triangles += scene.meshes[inst.mesh].triangle_count();
    ++groups[g].instances;
  }
  // Most of the time goes into the textures, decoded and encoded as the
  // first node that needs each one is written.
  Progress bar("exporting", groups.size());
  for (const Group& g : groups) {
    bar.advance();
    int mesh = w.mesh(g.parts);
    if (mesh < 0) continue;
    tinygltf::Node n;
    n.mesh = mesh;
    if (g.object >= 0 && g.object < static_cast<int>(scene.objects.size())) {
      n.name = b.utf8(scene.objects[g.object].name);
      n.extras = tags_value(b, scene.objects[g.object]);
    } else {
      n.name = b.utf8(g.source);
    }
    set_trs(n, c * g.transform);
    gs.nodes.push_back(static_cast<int>(b.model.nodes.size()));
    b.model.nodes.push_back(std::move(n));
    report.instances += g.instances;
    report.triangles += g.triangles;
  }
  bar.finish();
  if (!scene.particles.empty())
    report.warnings.push_back(fmt::format("{} particle system{} not written: bake them first (scene::bake_particles)",
                                          scene.particles.size(), scene.particles.size() == 1 ? "" : "s"));

  // Point lights (KHR_lights_punctual): the physical attenuation's falloff
  // and window, in metres.
  size_t negative = 0, off = 0;
  for (const scene::PointLight& l : scene.lights) {
    if (l.flags.negative) {
      ++negative;
      continue;
    }
    if (l.flags.off_by_default) {
      ++off;
      continue;
    }
    tinygltf::Light gl;
    gl.name = b.utf8(l.name);
    gl.type = "point";
    gl.color = {std::clamp(static_cast<double>(l.color.r), 0.0, 1.0), std::clamp(static_cast<double>(l.color.g), 0.0, 1.0),
                std::clamp(static_cast<double>(l.color.b), 0.0, 1.0)};
    gl.intensity = light_intensity(l.radius, options.units_per_metre);
    gl.range = scene::influence_radius(scene::Attenuation::Physical, l.radius) / options.units_per_metre;
    tinygltf::Value::Object le;
    le["radius"] = tinygltf::Value(static_cast<double>(l.radius));
    le["emitter_radius"] = tinygltf::Value(static_cast<double>(l.emitter_radius / options.units_per_metre));
    if (l.flags.flicker || l.flags.flicker_slow) le["flicker"] = tinygltf::Value(true);
    if (l.flags.pulse || l.flags.pulse_slow) le["pulse"] = tinygltf::Value(true);
    if (l.flags.fire) le["fire"] = tinygltf::Value(true);
    gl.extras = tinygltf::Value(std::move(le));
    tinygltf::Node n;
    n.name = gl.name;
    if (l.object >= 0 && l.object < static_cast<int>(scene.objects.size())) n.extras = tags_value(b, scene.objects[l.object]);
    glm::vec3 p(c * glm::vec4(l.position, 1.0f));
    n.translation = {p.x, p.y, p.z};
    tinygltf::Value::Object ext;
    ext["light"] = tinygltf::Value(static_cast<int>(b.model.lights.size()));
    n.extensions["KHR_lights_punctual"] = tinygltf::Value(std::move(ext));
    b.model.lights.push_back(std::move(gl));
    gs.nodes.push_back(static_cast<int>(b.model.nodes.size()));
    b.model.nodes.push_back(std::move(n));
  }
  if (negative)
    report.warnings.push_back(fmt::format("{} negative light{} dropped (glTF lights only add)", negative,
                                          negative == 1 ? "" : "s"));
  if (off)
    report.warnings.push_back(fmt::format("{} light{} that start{} off dropped", off, off == 1 ? "" : "s", off == 1 ? "s" : ""));

  if (options.camera) {
    const scene::Camera& cam = scene.camera;
    tinygltf::Camera gc;
    gc.name = "view";
    float u = options.units_per_metre;
    if (cam.orthographic) {
      gc.type = "orthographic";
      gc.orthographic.ymag = cam.ortho_height / 2.0 / u;
      gc.orthographic.xmag = gc.orthographic.ymag * options.aspect;
      gc.orthographic.znear = std::max(cam.near_plane, 0.0f) / u;
      gc.orthographic.zfar = cam.far_plane / u;
    } else {
      gc.type = "perspective";
      gc.perspective.yfov = glm::radians(cam.fov_degrees);
      gc.perspective.aspectRatio = options.aspect;
      gc.perspective.znear = std::max(cam.near_plane, 1e-3f) / u;
      gc.perspective.zfar = cam.far_plane / u;
    }
    glm::vec3 eye(c * glm::vec4(cam.position, 1.0f)), at(c * glm::vec4(cam.target, 1.0f));
    glm::vec3 up = glm::normalize(glm::vec3(c * glm::vec4(cam.up, 0.0f)));
    if (glm::length(at - eye) > 0.0f) {
      tinygltf::Node n;
      n.name = "view";
      n.camera = 0;
      glm::mat4 world = glm::inverse(glm::lookAt(eye, at, up));
      set_trs(n, world);
      n.scale.clear();
      b.model.cameras.push_back(std::move(gc));
      gs.nodes.push_back(static_cast<int>(b.model.nodes.size()));
      b.model.nodes.push_back(std::move(n));
    }
  }
  b.finish_materials();

  b.model.scenes.push_back(std::move(gs));
  b.model.defaultScene = 0;
  b.model.asset.version = "2.0";
  b.model.asset.generator = options.generator;
  tinygltf::Value::Object ax;
  ax["units_per_metre"] = tinygltf::Value(static_cast<double>(options.units_per_metre));
  ax["axes"] = tinygltf::Value(std::string("Morrowind (x east, y north, z up, game units) to glTF: (x, z, -y) / units_per_metre"));
  ax["light_intensity"] = tinygltf::Value(std::string(
      "candela = (max(radius, 16) / units_per_metre)^2 / 9, so that I / d^2 equals lxengine's physical attenuation "
      "(R / 3d)^2; range = 1.75 max(radius, 16) / units_per_metre; the game radius is in each light's extras"));
  for (const auto& [k, v] : options.asset_extras) ax[k] = tinygltf::Value(v);
  b.model.asset.extras = tinygltf::Value(std::move(ax));
  if (b.model.buffers[0].data.empty()) b.model.buffers.clear();

  report.nodes = b.model.nodes.size();
  report.meshes = b.model.meshes.size();
  report.materials = b.model.materials.size();
  report.textures = b.model.images.size();
  report.lights = b.model.lights.size();

  tinygltf::TinyGLTF writer;
  if (b.binary) {
    // Written whole to a temporary name, then renamed: a reader never sees half a file.
    std::filesystem::path tmp = path;
    tmp += ".partial";
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      if (!out || !writer.WriteGltfSceneToStream(&b.model, out, false, true) || !out.flush())
        throw Error(fmt::format("{}: cannot write", tmp.string()));
    }
    std::filesystem::rename(tmp, path);
  } else {
    // Images were written by materials.cpp; tinygltf only names them.
    writer.SetImageWriter(
        [](const std::string*, const std::string*, const tinygltf::Image* image, bool, std::string* uri, void*) {
          *uri = image->uri;
          return true;
        },
        nullptr);
    if (!writer.WriteGltfSceneToFile(&b.model, path.string(), false, false, true, false))
      throw Error(fmt::format("{}: cannot write", path.string()));
    if (!b.model.buffers.empty()) {
      std::filesystem::path bin = path;
      bin.replace_extension(".bin");
      report.files.push_back(bin);
    }
  }
  report.files.insert(report.files.begin(), path);
  for (const auto& f : report.files) {
    std::error_code ec;
    auto n = std::filesystem::file_size(f, ec);
    if (!ec) report.bytes += n;
  }
  return report;
}

}  // namespace lx::gltf
