#include "raster/renderer.h"

#include <algorithm>
#include <chrono>
#include <cstring>

#include "core/error.h"
#include "raster/renderer_impl.h"

namespace lx::raster {

namespace {

std::string quoted(const std::string& s, const char* fallback) { return "'" + (s.empty() ? fallback : s) + "'"; }

// Area-weighted vertex normals, for meshes that come without any.
std::vector<glm::vec3> smooth_normals(const scene::Mesh& m) {
  std::vector<glm::vec3> n(m.positions.size(), glm::vec3(0.0f));
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    uint32_t a = m.indices[t], b = m.indices[t + 1], c = m.indices[t + 2];
    glm::vec3 f = glm::cross(m.positions[b] - m.positions[a], m.positions[c] - m.positions[a]);
    n[a] += f, n[b] += f, n[c] += f;
  }
  for (glm::vec3& v : n) v = glm::dot(v, v) > 0.0f ? glm::normalize(v) : glm::vec3(0, 0, 1);
  return n;
}

}  // namespace

Renderer::Impl::Impl(Context& c, const scene::Scene& s, scene::TextureDecoder d)
    : context(c), res(c.resources()), scene(s), decoder(std::move(d)), limits(res.programs.limits()) {
  context.make_current();
  sync_scene();
  glGenBuffers(1, &light_ubo);
  glBindBuffer(GL_UNIFORM_BUFFER, light_ubo);
  // The whole declared block must be backed, however few lights there are.
  glBufferData(GL_UNIFORM_BUFFER, GLsizeiptr(light_buffer_capacity(limits.light_buffer_classes - 1)) * 48, nullptr,
               GL_DYNAMIC_DRAW);
  glGenBuffers(1, &draw_light_ubo);
  glBindBuffer(GL_UNIFORM_BUFFER, 0);
  gl::check("renderer setup");
  stats.programs_cached = res.programs.size();
}

Renderer::Impl::~Impl() {
  try {
    context.make_current();
  } catch (const std::exception&) {
    return;  // nothing to delete the buffers in
  }
  for (GpuMesh& m : meshes) {
    glDeleteVertexArrays(1, &m.vao);
    GLuint b[] = {m.vbo, m.ibo};
    glDeleteBuffers(2, b);
  }
  glDeleteBuffers(1, &light_ubo);
  glDeleteBuffers(1, &draw_light_ubo);
  if (outline_program) glDeleteProgram(outline_program);
}

void Renderer::Impl::sync_scene() {
  if (instances.size() == scene.instances.size() && meshes.size() == scene.meshes.size() &&
      materials.size() == scene.materials.size())
    return;
  auto t0 = std::chrono::steady_clock::now();
  struct AddTime {
    double& to;
    std::chrono::steady_clock::time_point t0;
    ~AddTime() { to += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count(); }
  } add{stats.setup_ms, t0};
  for (size_t i = meshes.size(); i < scene.meshes.size(); ++i) {
    meshes.emplace_back();
    upload_mesh(i);
  }
  materials.resize(scene.materials.size());
  material_ready.resize(scene.materials.size(), false);
  for (const scene::Instance& inst : scene.instances)  // only materials in use load their textures
    if (inst.material >= 0 && size_t(inst.material) < materials.size() && !material_ready[inst.material]) {
      prepare_material(size_t(inst.material));
      material_ready[inst.material] = true;
    }
  instances.assign(scene.instances.size(), InstanceState{});
  for (size_t i = 0; i < scene.instances.size(); ++i) prepare_instance(i);
  stats.programs_cached = res.programs.size();
}

void Renderer::Impl::warn(const std::string& message) {
  if (warned.insert(message).second) warnings.push_back(message);
}

void Renderer::Impl::upload_mesh(size_t index) {
  const scene::Mesh& m = scene.meshes[index];
  GpuMesh& g = meshes[index];
  std::string name = quoted(m.name, "(unnamed)");
  size_t nv = m.positions.size();
  size_t ni = m.indices.size() - m.indices.size() % 3;
  if (nv == 0 || ni == 0) return;  // nothing to draw; not an error
  for (size_t i = 0; i < ni; ++i)
    if (m.indices[i] >= nv) {
      warn("mesh " + name + ": index " + std::to_string(m.indices[i]) + " at " + std::to_string(i) + " is past its " +
           std::to_string(nv) + " vertices; the mesh is not drawn");
      return;
    }
  if (m.indices.size() % 3) warn("mesh " + name + ": index count is not a multiple of 3; the rest is ignored");

  std::vector<glm::vec3> computed;
  const std::vector<glm::vec3>* normals = &m.normals;
  if (m.normals.size() != nv) {
    if (!m.normals.empty()) warn("mesh " + name + ": normal count differs from vertex count; normals recomputed");
    computed = smooth_normals(m);
    normals = &computed;
  }
  g.has_colors = m.colors.size() == nv;
  if (!m.colors.empty() && !g.has_colors) warn("mesh " + name + ": colour count differs from vertex count; ignored");
  std::vector<const std::vector<glm::vec2>*> uvs;
  for (size_t s = 0; s < m.uvs.size() && uvs.size() < size_t(kMaxUvSets); ++s) {
    if (m.uvs[s].size() != nv) {
      warn("mesh " + name + ": UV set " + std::to_string(s) + " has the wrong length; it and later sets are ignored");
      break;
    }
    uvs.push_back(&m.uvs[s]);
  }
  g.uv_sets = static_cast<int>(uvs.size());

  // One buffer, one attribute after the other.
  size_t pos_bytes = nv * sizeof(glm::vec3), col_bytes = g.has_colors ? nv * sizeof(glm::vec4) : 0;
  size_t uv_bytes = nv * sizeof(glm::vec2);
  size_t total = 2 * pos_bytes + col_bytes + uvs.size() * uv_bytes;
  glGenVertexArrays(1, &g.vao);
  glBindVertexArray(g.vao);
  glGenBuffers(1, &g.vbo);
  glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(total), nullptr, GL_STATIC_DRAW);
  size_t off = 0;
  auto attribute = [&](GLuint loc, int comps, const void* data, size_t bytes) {
    glBufferSubData(GL_ARRAY_BUFFER, GLintptr(off), GLsizeiptr(bytes), data);
    glEnableVertexAttribArray(loc);
    glVertexAttribPointer(loc, comps, GL_FLOAT, GL_FALSE, 0, reinterpret_cast<const void*>(off));
    off += bytes;
  };
  attribute(0, 3, m.positions.data(), pos_bytes);
  attribute(1, 3, normals->data(), pos_bytes);
  if (g.has_colors) attribute(2, 4, m.colors.data(), col_bytes);
  for (size_t s = 0; s < uvs.size(); ++s) attribute(GLuint(3 + s), 2, uvs[s]->data(), uv_bytes);
  glGenBuffers(1, &g.ibo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(ni * sizeof(uint32_t)), m.indices.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
  gl::check("mesh upload");
  g.index_count = static_cast<GLsizei>(ni);
  if (m.bounds.empty()) {
    for (const glm::vec3& p : m.positions) g.bounds.add(p);
  } else {
    g.bounds = m.bounds;
  }
  g.ok = true;
}

void Renderer::Impl::prepare_material(size_t index) {
  const scene::Material& m = scene.materials[index];
  MaterialState& ms = materials[index];
  std::string name = quoted(m.name, "(unnamed)");
  for (int i = 0; i < kShaderSlots; ++i) {
    auto slot = static_cast<ShaderSlot>(i);
    const scene::TextureBinding& b = m.slot(scene_slot(slot));
    if (b.texture < 0) continue;
    if (size_t(b.texture) >= scene.textures.size()) {
      warn("material " + name + ": " + slot_name(slot) + " texture " + std::to_string(b.texture) +
           " is not in the scene; slot not drawn");
      continue;
    }
    const scene::TextureHandle& h = scene.textures[b.texture];
    bool fresh = false;
    GpuTexture& t = res.textures.get(h, decoder, &fresh);
    if (b.mipmaps) res.textures.ensure_mips(t);
    if (!t.problem.empty())
      warn("texture " + quoted(h.name, "(unnamed)") + ": " + t.problem + (t.failed ? "; drawn as the placeholder" : ""));
    if (counted_textures.insert(h.name).second) {
      if (!fresh) ++stats.textures_reused;
      if (t.failed)
        ++stats.textures_failed;
      else if (t.compressed)
        ++stats.textures_compressed;
      else
        ++stats.textures_decoded;
    }
    ms.slots[i] = {t.id, t.failed ? res.textures.placeholder_sampler() : res.textures.sampler(b)};
    ms.key.textures |= uint8_t(1u << i);
    ms.uv_set[i] = b.uv_set;
  }
  ms.key.lit = m.lighting;
  ms.key.blended = m.alpha_mode == scene::AlphaMode::Blend;
  ms.key.alpha_test = m.alpha_mode == scene::AlphaMode::Test && m.alpha_test != scene::CompareFunc::Always;
  ms.key.alpha_func = ms.key.alpha_test ? m.alpha_test : scene::CompareFunc::Always;
}

void Renderer::Impl::prepare_instance(size_t index) {
  const scene::Instance& inst = scene.instances[index];
  InstanceState& is = instances[index];
  std::string who = quoted(inst.source, "(unnamed)");
  if (inst.mesh < 0 || size_t(inst.mesh) >= meshes.size() || size_t(inst.mesh) >= scene.meshes.size()) {
    warn("instance " + who + ": mesh " + std::to_string(inst.mesh) + " is not in the scene; not drawn");
    return;
  }
  if (inst.material < 0 || size_t(inst.material) >= materials.size() || size_t(inst.material) >= scene.materials.size()) {
    warn("instance " + who + ": material " + std::to_string(inst.material) + " is not in the scene; not drawn");
    return;
  }
  const GpuMesh& g = meshes[inst.mesh];
  if (!g.ok) return;
  const scene::Mesh& mesh = scene.meshes[inst.mesh];
  const scene::Material& mat = scene.materials[inst.material];
  const MaterialState& ms = materials[inst.material];
  is.key = ms.key;
  for (int i = 0; i < kShaderSlots; ++i) {
    if (!is.key.has(static_cast<ShaderSlot>(i))) continue;
    std::string what = "mesh " + quoted(mesh.name, "(unnamed)") + " with material " + quoted(mat.name, "(unnamed)");
    if (g.uv_sets == 0) {
      warn(what + ": no UV set for the " + slot_name(static_cast<ShaderSlot>(i)) + " texture; slot not drawn");
      is.key.textures &= uint8_t(~(1u << i));
      continue;
    }
    int uv = ms.uv_set[i];
    if (uv < 0 || uv >= g.uv_sets) {
      warn(what + ": UV set " + std::to_string(uv) + " missing; set 0 used");
      uv = 0;
    }
    is.key.uv[i] = static_cast<uint8_t>(uv);
  }
  if (g.has_colors) {
    if (mat.vertex_colors == scene::VertexColorMode::Emissive) is.key.vertex_colors = VertexColors::Emissive;
    if (mat.vertex_colors == scene::VertexColorMode::AmbientDiffuse) is.key.vertex_colors = VertexColors::AmbientDiffuse;
  }
  is.ok = true;
}

Renderer::Renderer(Context& context, const scene::Scene& scene, scene::TextureDecoder decoder)
    : impl_(std::make_unique<Impl>(context, scene, std::move(decoder))) {}

Renderer::~Renderer() = default;

Image Renderer::render(const scene::Camera& camera, const RasterOptions& options) {
  draw(camera, options);
  return read();
}

void Renderer::draw(const scene::Camera& camera, const RasterOptions& options) { impl_->draw(camera, options); }

Image Renderer::read() {
  impl_->context.make_current();
  if (impl_->framebuffer.width() == 0) throw Error("Renderer::read before any frame was drawn");
  auto t0 = std::chrono::steady_clock::now();
  Image img = impl_->framebuffer.read();
  impl_->stats.readback_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return img;
}

void Renderer::present(int w, int h) {
  impl_->context.make_current();
  if (impl_->framebuffer.width() == 0) return;
  impl_->framebuffer.blit_to_default(w, h);
}

const RenderStats& Renderer::stats() const { return impl_->stats; }
const std::vector<std::string>& Renderer::warnings() const { return impl_->warnings; }

std::optional<TextureInfo> Renderer::texture_info(const std::string& name) const {
  const GpuTexture* t = impl_->res.textures.find(name);
  if (!t) return std::nullopt;
  return TextureInfo{t->id, t->width, t->height, t->levels, t->compressed, t->internal_format, t->failed};
}

}  // namespace lx::raster
