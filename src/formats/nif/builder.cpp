#include "formats/nif/builder.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace lx::nif {

Mesh make_box(Vec3 h) {
  Mesh m;
  m.uv_sets.resize(1);
  // Each face: its normal and two in-plane axes (u, v) with u × v = normal,
  // so corners listed (-u-v, +u-v, +u+v, -u+v) run counter-clockwise seen
  // from outside.
  struct Face {
    Vec3 n, u, v;
  };
  const Face faces[6] = {
      {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}},  {{-1, 0, 0}, {0, -1, 0}, {0, 0, 1}}, {{0, 1, 0}, {-1, 0, 0}, {0, 0, 1}},
      {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}, {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},   {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
  };
  auto scaled = [&](Vec3 a) { return Vec3{a.x * h.x, a.y * h.y, a.z * h.z}; };
  for (const Face& f : faces) {
    auto base = static_cast<uint16_t>(m.positions.size());
    const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (const auto& c : corners) {
      m.positions.push_back(scaled(f.n + f.u * c[0] + f.v * c[1]));
      m.normals.push_back(f.n);
      // v = 0 is the top of the image (D3D convention).
      m.uv_sets[0].push_back({(c[0] + 1) / 2, (1 - c[1]) / 2});
    }
    m.triangles.push_back({base, static_cast<uint16_t>(base + 1), static_cast<uint16_t>(base + 2)});
    m.triangles.push_back({base, static_cast<uint16_t>(base + 2), static_cast<uint16_t>(base + 3)});
  }
  return m;
}

Mesh make_cylinder(float radius, float height, int segments) {
  if (segments < 3 || segments > 4000) throw FormatError(fmt::format("cylinder of {} segments (3 to 4000)", segments));
  Mesh m;
  m.uv_sets.resize(1);
  auto add = [&](Vec3 p, Vec3 n, TexCoord uv) {
    m.positions.push_back(p);
    m.normals.push_back(n);
    m.uv_sets[0].push_back(uv);
    return static_cast<uint16_t>(m.positions.size() - 1);
  };
  auto tri = [&](uint16_t a, uint16_t b, uint16_t c) { m.triangles.push_back({a, b, c}); };
  const float kTwoPi = 6.28318531f;
  // The side: the seam column is doubled so that u can run from 0 to 1.
  std::vector<uint16_t> bottom, top;
  for (int i = 0; i <= segments; ++i) {
    float a = kTwoPi * static_cast<float>(i) / static_cast<float>(segments);
    Vec3 n{std::cos(a), std::sin(a), 0};
    float u = static_cast<float>(i) / static_cast<float>(segments);
    bottom.push_back(add({n.x * radius, n.y * radius, 0}, n, {u, 1}));
    top.push_back(add({n.x * radius, n.y * radius, height}, n, {u, 0}));
  }
  for (int i = 0; i < segments; ++i) {
    // Seen from outside, angle grows to the right: bottom-left,
    // bottom-right, top-right is counter-clockwise.
    tri(bottom[i], bottom[i + 1], top[i + 1]);
    tri(bottom[i], top[i + 1], top[i]);
  }
  for (int cap = 0; cap < 2; ++cap) {
    float z = cap ? height : 0;
    Vec3 n{0, 0, cap ? 1.0f : -1.0f};
    uint16_t centre = add({0, 0, z}, n, {0.5f, 0.5f});
    std::vector<uint16_t> rim;
    for (int i = 0; i <= segments; ++i) {
      float a = kTwoPi * static_cast<float>(i) / static_cast<float>(segments);
      float c = std::cos(a), s = std::sin(a);
      rim.push_back(add({c * radius, s * radius, z}, n, {0.5f + 0.5f * c, 0.5f - 0.5f * s}));
    }
    for (int i = 0; i < segments; ++i) {
      if (cap)
        tri(centre, rim[i], rim[i + 1]);  // counter-clockwise seen from above
      else
        tri(centre, rim[i + 1], rim[i]);  // and from below
    }
  }
  return m;
}

Builder::Builder(std::string root_name) {
  auto [ref, node] = file_.emplace<NiNode>();
  node->name = std::move(root_name);
  file_.roots = {ref.index};
}

template <class T>
T& Builder::at(Ref<T> r) {
  T* p = file_.get_mut(r);
  if (!p) throw FormatError(fmt::format("builder: block {} is not a {}", r.index, T::kTypeName));
  return *p;
}

void Builder::attach(Ref<NiAVObject> target, Ref<NiProperty> p) { at(target).properties.push_back(p); }

Ref<NiNode> Builder::add_node(Ref<NiNode> parent, std::string name, const Transform& local) {
  // Looked up before anything is added; blocks live on the heap, so the
  // reference survives the block list growing.
  NiNode& par = at(parent);
  auto [ref, node] = file_.emplace<NiNode>();
  node->name = std::move(name);
  node->rotation = local.rotation;
  node->translation = local.translation;
  node->scale = local.scale;
  par.children.push_back(ref);
  return ref;
}

Ref<NiNode> Builder::add_particle_node(Ref<NiNode> parent, std::string name, uint16_t flags,
                                       const Transform& local) {
  NiNode& par = at(parent);
  auto [ref, node] = file_.emplace<NiBSParticleNode>();
  node->name = std::move(name);
  node->flags = flags;
  node->rotation = local.rotation;
  node->translation = local.translation;
  node->scale = local.scale;
  par.children.push_back(ref);
  return ref;
}

ParticleRefs Builder::add_particles(Ref<NiNode> parent, std::string name, const std::vector<Vec3>& positions,
                                    const Transform& local, Ref<NiAVObject> emitter) {
  NiNode& par = at(parent);
  if (positions.size() > 0xFFFF)
    throw FormatError(fmt::format("builder: {} particles (at most 65535)", positions.size()));
  auto n = static_cast<uint16_t>(positions.size());
  auto [shape_ref, shape] = file_.emplace<NiAutoNormalParticles>();
  shape->name = std::move(name);
  shape->rotation = local.rotation;
  shape->translation = local.translation;
  shape->scale = local.scale;
  auto [data_ref, data] = file_.emplace<NiAutoNormalParticlesData>();
  data->vertices = positions;
  data->sync_counts();
  data->num_particles = n;
  data->num_active = n;
  data->has_sizes = 1;
  data->sizes.assign(n, 1.0f);
  shape->data = data_ref;
  auto [ctrl_ref, ctrl] = file_.emplace<NiParticleSystemController>();
  ctrl->flags = 0x8;  // active, looping
  ctrl->target = Ptr<NiObjectNET>(shape_ref.index);
  ctrl->emitter = Ptr<NiAVObject>(emitter.null() ? parent.index : emitter.index);
  ctrl->use_birth_rate = 1;
  ctrl->emit_stop_time = 1e9f;
  ctrl->stop_time = 1e9f;
  ctrl->lifetime = 1;
  for (uint16_t i = 0; i < n; ++i) {
    ParticleInfo p;
    p.life_span = 1;
    p.code = i;
    ctrl->particles.push_back(p);
  }
  ctrl->num_valid = n;
  shape->controller = ctrl_ref;
  par.children.push_back(shape_ref);
  return {shape_ref, data_ref, ctrl_ref};
}

void Builder::chain_modifier(Ref<NiParticleSystemController> controller, Ref<NiParticleModifier> m, bool collider) {
  NiParticleSystemController& c = at(controller);
  at(m).controller = Ptr<NiParticleSystemController>(controller.index);
  Ref<NiParticleModifier> head = collider ? Ref<NiParticleModifier>(c.particle_collider) : c.particle_modifier;
  if (head.null()) {
    if (collider)
      c.particle_collider = Ref<NiParticleCollider>(m.index);
    else
      c.particle_modifier = m;
    return;
  }
  // Appended at the end: modifiers act in chain order.
  NiParticleModifier* last = &at(head);
  for (size_t steps = 0; !last->next.null() && steps <= file_.size(); ++steps) last = &at(last->next);
  last->next = m;
}

Ref<NiTriShape> Builder::add_shape(Ref<NiNode> parent, std::string name, const Mesh& mesh, const Transform& local) {
  NiNode& par = at(parent);
  size_t n = mesh.positions.size();
  auto check = [&](size_t have, const char* what) {
    if (have != 0 && have != n)
      throw FormatError(fmt::format("builder: shape '{}' has {} {} for {} vertices", name, have, what, n));
  };
  check(mesh.normals.size(), "normals");
  check(mesh.colors.size(), "colours");
  for (const auto& set : mesh.uv_sets)
    if (set.size() != n) throw FormatError(fmt::format("builder: shape '{}' has a UV set of {} for {} vertices", name, set.size(), n));
  for (const Triangle& t : mesh.triangles)
    if (t.a >= n || t.b >= n || t.c >= n)
      throw FormatError(fmt::format("builder: shape '{}' has a triangle ({}, {}, {}) past its {} vertices", name, t.a, t.b, t.c, n));

  auto [shape_ref, shape] = file_.emplace<NiTriShape>();
  shape->name = std::move(name);
  shape->rotation = local.rotation;
  shape->translation = local.translation;
  shape->scale = local.scale;
  auto [data_ref, data] = file_.emplace<NiTriShapeData>();
  data->vertices = mesh.positions;
  data->normals = mesh.normals;
  data->colors = mesh.colors;
  data->uv_sets = mesh.uv_sets;
  data->triangles = mesh.triangles;
  data->sync_counts();
  // The bounding sphere: the vertices' centroid and the farthest vertex.
  Vec3 c;
  for (const Vec3& p : mesh.positions) c = c + p;
  if (n) c = c * (1.0f / static_cast<float>(n));
  float r = 0;
  for (const Vec3& p : mesh.positions) r = std::max(r, length(p - c));
  data->bound = {c, r};
  shape->data = data_ref;
  par.children.push_back(shape_ref);
  return shape_ref;
}

Ref<NiSourceTexture> Builder::source(const std::string& file) {
  if (auto it = sources_.find(file); it != sources_.end()) return it->second;
  auto [ref, src] = file_.emplace<NiSourceTexture>();
  src->use_external = 1;
  src->file_name = file;
  sources_.emplace(file, ref);
  return ref;
}

Ref<NiTexturingProperty> Builder::add_texturing(Ref<NiAVObject> target, const TexturingSpec& spec) {
  at(target);
  // Morrowind files carry 7 maps (base to decal 0), more only for further decals.
  size_t count = 7;
  for (size_t i = 7; i < 10; ++i)
    if (spec.maps[i]) count = i + 1;
  std::vector<NiTexturingProperty::Map> maps(count);
  for (size_t i = 0; i < count; ++i) {
    if (!spec.maps[i]) continue;
    maps[i].has = 1;
    maps[i].desc.source = source(spec.maps[i]->file);
    maps[i].desc.clamp_mode = spec.maps[i]->clamp_mode;
    maps[i].desc.filter_mode = spec.maps[i]->filter_mode;
    maps[i].desc.uv_set = spec.maps[i]->uv_set;
  }
  auto p = std::make_unique<NiTexturingProperty>();
  p->apply_mode = spec.apply_mode;
  p->maps = std::move(maps);
  return add_property(target, std::move(p));
}

Ref<NiMaterialProperty> Builder::add_material(Ref<NiAVObject> target, const MaterialSpec& spec) {
  auto p = std::make_unique<NiMaterialProperty>();
  p->name = spec.name;
  p->ambient = spec.ambient;
  p->diffuse = spec.diffuse;
  p->specular = spec.specular;
  p->emissive = spec.emissive;
  p->glossiness = spec.glossiness;
  p->alpha = spec.alpha;
  return add_property(target, std::move(p));
}

Ref<NiAlphaProperty> Builder::add_alpha(Ref<NiAVObject> target, const AlphaSpec& spec) {
  auto p = std::make_unique<NiAlphaProperty>();
  p->flags = NiAlphaProperty::make_flags(spec.blend, spec.source_factor, spec.destination_factor, spec.test,
                                         spec.test_function, spec.no_sort);
  p->threshold = spec.threshold;
  return add_property(target, std::move(p));
}

Ref<NiVertexColorProperty> Builder::add_vertex_colors(Ref<NiAVObject> target, uint32_t vertex_mode,
                                                      uint32_t lighting_mode) {
  auto p = std::make_unique<NiVertexColorProperty>();
  p->vertex_mode = vertex_mode;
  p->lighting_mode = lighting_mode;
  return add_property(target, std::move(p));
}

Ref<NiZBufferProperty> Builder::add_zbuffer(Ref<NiAVObject> target, bool test, bool write) {
  auto p = std::make_unique<NiZBufferProperty>();
  p->flags = static_cast<uint16_t>((test ? 1 : 0) | (write ? 2 : 0) | (3 << 2));  // function: less or equal
  return add_property(target, std::move(p));
}

Ref<NiStencilProperty> Builder::add_two_sided(Ref<NiAVObject> target) {
  auto p = std::make_unique<NiStencilProperty>();
  p->draw_mode = NiStencilProperty::kDrawBoth;
  return add_property(target, std::move(p));
}

Ref<NiStringExtraData> Builder::add_string(Ref<NiObjectNET> target, std::string value) {
  NiObjectNET& obj = at(target);
  auto [ref, x] = file_.emplace<NiStringExtraData>();
  // num_bytes is the size of what the subclass adds: the string with its length.
  x->num_bytes = static_cast<uint32_t>(value.size() + 4);
  x->value = std::move(value);
  // New entries go at the head of the list.
  x->next = obj.extra_data;
  obj.extra_data = ref;
  return ref;
}

}  // namespace lx::nif
