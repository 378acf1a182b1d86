// encode_model / decode_model (models_assimp.h): a model sent from the
// Assimp worker process. The decoder trusts nothing: the sender ran a
// library with known memory errors, so every count is checked against the
// bytes left before anything is allocated, every index against its vertex
// count, every enumeration against its range.
#include <cmath>

#include "core/byte_reader.h"
#include "core/byte_writer.h"
#include "core/error.h"
#include "tes3/models_assimp.h"

namespace lx::tes3 {

namespace {

constexpr uint32_t kMagic = 0x4D41584C;  // "LXAM"

void put_string(ByteWriter& w, std::string_view s) {
  w.u32(static_cast<uint32_t>(s.size()));
  w.chars(s);
}

template <class T>
void put_array(ByteWriter& w, const std::vector<T>& v) {
  w.bytes({reinterpret_cast<const uint8_t*>(v.data()), v.size() * sizeof(T)});
}

void put_vec3(ByteWriter& w, const glm::vec3& v) {
  w.f32(v.x);
  w.f32(v.y);
  w.f32(v.z);
}

std::string get_string(ByteReader& r) { return std::string(r.chars(r.u32())); }

glm::vec3 get_vec3(ByteReader& r) {
  float x = r.f32(), y = r.f32(), z = r.f32();
  return {x, y, z};
}

template <class T>
uint8_t enum_in_range(uint8_t v, T count, const char* what) {
  if (v >= static_cast<uint8_t>(count)) throw FormatError(std::string(what) + " out of range");
  return v;
}

ModelShape get_shape(ByteReader& r) {
  ModelShape s;
  scene::Mesh& m = s.mesh;
  m.name = get_string(r);
  uint32_t n = r.u32();
  r.array<glm::vec3>(r.require_count(n, sizeof(glm::vec3), "positions"), m.positions);
  for (const glm::vec3& p : m.positions)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw FormatError("shape '" + m.name + "': a vertex position is not a finite number");
  if (r.u8()) r.array<glm::vec3>(r.require_count(n, sizeof(glm::vec3), "normals"), m.normals);
  if (r.u8()) r.array<glm::vec4>(r.require_count(n, sizeof(glm::vec4), "colours"), m.colors);
  uint32_t sets = r.u32();
  if (sets > 8) throw FormatError("more than 8 UV sets");
  m.uvs.resize(sets);
  for (auto& uv : m.uvs) r.array<glm::vec2>(r.require_count(n, sizeof(glm::vec2), "UVs"), uv);
  uint32_t ni = r.u32();
  r.array<uint32_t>(r.require_count(ni, sizeof(uint32_t), "indices"), m.indices);
  if (ni % 3 != 0) throw FormatError("shape '" + m.name + "': an index count that is not a whole number of triangles");
  for (uint32_t i : m.indices)
    if (i >= n) throw FormatError("shape '" + m.name + "': a vertex index past its " + std::to_string(n) + " vertices");
  m.compute_bounds();

  scene::Material& mat = s.material;
  mat.name = get_string(r);
  mat.ambient = get_vec3(r);
  mat.diffuse = get_vec3(r);
  mat.emissive = get_vec3(r);
  mat.alpha = r.f32();
  mat.alpha_mode = static_cast<scene::AlphaMode>(enum_in_range(r.u8(), 3, "alpha mode"));
  mat.vertex_colors = static_cast<scene::VertexColorMode>(enum_in_range(r.u8(), 3, "vertex colour mode"));
  mat.two_sided = r.u8() != 0;
  mat.lighting = r.u8() != 0;
  if (r.u32() != scene::kTextureSlots) throw FormatError("a texture slot count that is not this build's");
  for (std::string& f : s.texture_files) f = get_string(r);
  return s;
}

}  // namespace

std::string encode_model(const ParsedModel& model) {
  std::vector<uint8_t> out;
  ByteWriter w(out);
  w.u32(kMagic);
  put_string(w, model.error);
  w.u32(static_cast<uint32_t>(model.shapes.size()));
  for (const ModelShape& s : model.shapes) {
    const scene::Mesh& m = s.mesh;
    put_string(w, m.name);
    w.u32(static_cast<uint32_t>(m.positions.size()));
    put_array(w, m.positions);
    w.u8(!m.normals.empty());
    if (!m.normals.empty()) put_array(w, m.normals);
    w.u8(!m.colors.empty());
    if (!m.colors.empty()) put_array(w, m.colors);
    w.u32(static_cast<uint32_t>(m.uvs.size()));
    for (const auto& uv : m.uvs) put_array(w, uv);
    w.u32(static_cast<uint32_t>(m.indices.size()));
    put_array(w, m.indices);
    const scene::Material& mat = s.material;
    put_string(w, mat.name);
    put_vec3(w, mat.ambient);
    put_vec3(w, mat.diffuse);
    put_vec3(w, mat.emissive);
    w.f32(mat.alpha);
    w.u8(static_cast<uint8_t>(mat.alpha_mode));
    w.u8(static_cast<uint8_t>(mat.vertex_colors));
    w.u8(mat.two_sided);
    w.u8(mat.lighting);
    w.u32(static_cast<uint32_t>(scene::kTextureSlots));
    for (const std::string& f : s.texture_files) put_string(w, f);
  }
  w.u32(static_cast<uint32_t>(model.texture_names.size()));
  for (const std::string& t : model.texture_names) put_string(w, t);
  return std::string(out.begin(), out.end());
}

ParsedModel decode_model(std::string_view bytes, const std::string& name) {
  ParsedModel out;
  try {
    ByteReader r(Bytes(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()));
    if (r.u32() != kMagic) throw FormatError("not a model from the Assimp worker");
    out.error = get_string(r);
    uint32_t shapes = r.u32();
    // Each shape takes at least its fixed fields: no reserve from the count.
    for (uint32_t i = 0; i < shapes; ++i) {
      out.shapes.push_back(get_shape(r));
      out.bounds.add(out.shapes.back().mesh.bounds);
    }
    uint32_t names = r.u32();
    for (uint32_t i = 0; i < names; ++i) out.texture_names.push_back(get_string(r));
    if (!r.at_end()) throw FormatError(std::to_string(r.remaining()) + " bytes after the last shape");
  } catch (const Error& e) {
    out = ParsedModel{};
    out.error = name + ": parse error: the Assimp worker's result is damaged: " + e.message();
  }
  return out;
}

}  // namespace lx::tes3
