#include "trace/trace_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <mutex>
#include <set>

#include <glm/gtc/type_ptr.hpp>

#include "core/error.h"
#include "trace/surface.h"

namespace lx::trace {

namespace {

struct DeviceErrors {
  std::mutex m;
  std::vector<std::string> list;
};

void on_embree_error(void* user, RTCError code, const char* str) {
  auto* e = static_cast<DeviceErrors*>(user);
  std::lock_guard lock(e->m);
  e->list.push_back("Embree error " + std::to_string(static_cast<int>(code)) + ": " + (str ? str : "?"));
}

// Both filters: rejecting a candidate hit makes the ray go on past it.
void filter_hits(const RTCFilterFunctionNArguments* args) {
  const auto* ctx = reinterpret_cast<const RayContext*>(args->context);
  const TraceScene* s = ctx->scene;
  if (!s) return;
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    unsigned inst = RTCHitN_instID(args->hit, args->N, i, 0);
    if (inst >= s->instances.size() || !s->instances[inst].mesh) continue;
    const MaterialInfo& m = material_of(*s, inst);
    if (m.blend) {
      // Primary rays stop at blended surfaces and composite them; bounce
      // rays see through them; shadow rays pass additive ones and thin parts.
      if (ctx->kind == RayKind::Primary) continue;
      if (ctx->kind == RayKind::Bounce || m.additive) {
        args->valid[i] = 0;
        continue;
      }
    } else if (!m.alpha_test) {
      continue;
    }
    const InstanceInfo& info = s->instances[inst];
    TrianglePoint tri = triangle_point(*info.info, RTCHitN_primID(args->hit, args->N, i), RTCHitN_u(args->hit, args->N, i),
                                       RTCHitN_v(args->hit, args->N, i));
    // The ray here is in the instance's space; t is the same as in world
    // space, and the cosine is unchanged by rotation and uniform scale.
    glm::vec3 dir(RTCRayN_dir_x(args->ray, args->N, i), RTCRayN_dir_y(args->ray, args->N, i),
                  RTCRayN_dir_z(args->ray, args->N, i));
    float denom = glm::length(dir) * tri.mesh_area2();
    float cos_i = denom > 0.0f ? std::abs(glm::dot(dir, tri.mesh_normal)) / denom : 1.0f;
    float t = RTCRayN_tfar(args->ray, args->N, i);
    float footprint = (ctx->cone_width + t * ctx->cone_spread) / std::max(cos_i, 1e-3f);
    float a = hit_alpha(m, tri, lod_log2(footprint) + info.lod_scale);
    bool opaque = m.alpha_test ? alpha_test_passes(m.material.alpha_test, a, m.material.alpha_threshold) : a >= 0.5f;
    if (!opaque) args->valid[i] = 0;
  }
}

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

TraceScene::TraceScene(const scene::Scene& sc, const scene::TextureDecoder& decoder) : source(sc) {
  try {
    build(sc, decoder);
  } catch (...) {
    release();
    throw;
  }
}

void TraceScene::build(const scene::Scene& sc, const scene::TextureDecoder& decoder) {
  std::vector<std::string> notes;

  // Materials, with the default one last for instances that name none.
  materials.resize(sc.materials.size() + 1);
  for (size_t i = 0; i < sc.materials.size(); ++i) materials[i].material = sc.materials[i];
  const int default_material = static_cast<int>(sc.materials.size());

  std::vector<bool> mesh_used(sc.meshes.size(), false), material_used(materials.size(), false);
  instances.resize(sc.instances.size());
  for (size_t i = 0; i < sc.instances.size(); ++i) {
    const scene::Instance& in = sc.instances[i];
    std::string who = "instance " + std::to_string(i) + (in.source.empty() ? "" : " ('" + in.source + "')");
    if (in.mesh < 0 || static_cast<size_t>(in.mesh) >= sc.meshes.size()) {
      notes.push_back(who + ": mesh " + std::to_string(in.mesh) + " does not exist (of " +
                      std::to_string(sc.meshes.size()) + "); skipped");
      continue;
    }
    int mat = in.material;
    if (mat < 0) {
      mat = default_material;
    } else if (static_cast<size_t>(mat) >= sc.materials.size()) {
      notes.push_back(who + ": material " + std::to_string(mat) + " does not exist; drawn with the default");
      mat = default_material;
    }
    glm::mat3 l(in.transform);
    float det = glm::determinant(l);
    bool ok = std::isfinite(det) && std::abs(det) > 1e-12f;
    for (int c = 0; c < 4 && ok; ++c) ok = finite(glm::vec3(in.transform[c])) && std::isfinite(in.transform[c].w);
    if (!ok) {
      notes.push_back(who + ": transform is singular or not finite; skipped");
      continue;
    }
    InstanceInfo& inst = instances[i];
    inst.mesh = &sc.meshes[in.mesh];
    inst.material = mat;
    inst.to_world = in.transform;
    inst.normal_to_world = glm::transpose(glm::inverse(l));
    inst.winding = det < 0.0f ? -1.0f : 1.0f;
    inst.lod_scale = -std::log2(std::abs(det)) / 3.0f;
    mesh_used[in.mesh] = true;
    material_used[mat] = true;
  }

  // Overlays: kept out of the BVH and listed on their base, when the base
  // is valid, comes earlier, and has the same vertices and triangles (they are shaded at
  // the base's triangle and barycentrics).
  for (size_t i = 0; i < sc.instances.size(); ++i) {
    int base = sc.instances[i].overlay_of;
    if (base < 0 || !instances[i].mesh) continue;
    instances[i].overlay = true;
    std::string who = "instance " + std::to_string(i) + " (overlay of " + std::to_string(base) + ")";
    if (static_cast<size_t>(base) >= i || !instances[base].mesh || instances[base].overlay) {
      notes.push_back(who + ": the base is not an earlier, valid instance; skipped");
      instances[i].mesh = nullptr;
    } else if (instances[base].mesh->indices != instances[i].mesh->indices ||
               instances[base].mesh->positions != instances[i].mesh->positions) {
      notes.push_back(who + ": its triangles are not the base's; skipped");
      instances[i].mesh = nullptr;
    } else {
      instances[base].overlays.push_back(static_cast<unsigned>(i));
    }
  }

  // Textures that a placed material uses.
  std::vector<bool> wanted(sc.textures.size(), false);
  for (size_t m = 0; m < materials.size(); ++m) {
    if (!material_used[m]) continue;
    for (size_t slot = 0; slot < scene::kTextureSlots; ++slot) {
      int t = materials[m].material.textures[slot].texture;
      if (t < 0) continue;
      if (static_cast<size_t>(t) >= sc.textures.size()) {
        notes.push_back("material '" + materials[m].material.name + "': texture " + std::to_string(t) +
                        " does not exist; slot ignored");
        materials[m].material.textures[slot].texture = -1;
        continue;
      }
      wanted[t] = true;
    }
  }
  textures = TextureCache(sc, decoder, wanted, notes);
  for (MaterialInfo& m : materials) {
    for (size_t slot = 0; slot < scene::kTextureSlots; ++slot) {
      m.textures[slot] = textures.get(m.material.textures[slot].texture);
      m.textured = m.textured || m.textures[slot];
      if (const Texture* t = m.textures[slot])
        m.texel_lod[slot] =
            0.5f * std::log2(static_cast<float>(t->levels.front().width) * static_cast<float>(t->levels.front().height));
    }
    m.base_only = m.textures[static_cast<size_t>(scene::TextureSlot::Base)] &&
                  std::count(m.textures.begin(), m.textures.end(), nullptr) == scene::kTextureSlots - 1;
    m.alpha_test = m.material.alpha_mode == scene::AlphaMode::Test;
    m.blend = m.material.alpha_mode == scene::AlphaMode::Blend;
    m.additive = m.blend && m.material.dst_blend == scene::BlendFactor::One;
  }

  // Which meshes need the filters: any placement with a material whose
  // alpha decides what a ray meets.
  std::vector<bool> needs_filter(sc.meshes.size(), false);
  for (const InstanceInfo& inst : instances)
    if (inst.mesh) {
      const MaterialInfo& m = materials[inst.material];
      if (m.alpha_test || m.blend) needs_filter[inst.mesh - sc.meshes.data()] = true;
    }

  auto errors = std::make_unique<DeviceErrors>();
  // LX_EMBREE_CONFIG, when set, is Embree's device configuration (its
  // rtcNewDevice string, e.g. "isa=avx2"): benchmarks use it to time the
  // kernels a CPU without AVX-512 runs on one that has it.
  const char* config = std::getenv("LX_EMBREE_CONFIG");
  device = rtcNewDevice(config && *config ? config : nullptr);
  if (!device)
    throw Error("Embree: cannot create a device (error " + std::to_string(rtcGetDeviceError(nullptr)) + ")" +
                (config && *config ? std::string(" with LX_EMBREE_CONFIG '") + config + "'" : std::string()));
  rtcSetDeviceErrorFunction(device, on_embree_error, errors.get());

  meshes.resize(sc.meshes.size());
  mesh_scenes.assign(sc.meshes.size(), nullptr);
  for (size_t mi = 0; mi < sc.meshes.size(); ++mi) {
    const scene::Mesh& mesh = sc.meshes[mi];
    MeshInfo& info = meshes[mi];
    info.mesh = &mesh;
    if (!mesh_used[mi]) continue;
    std::string who = "mesh '" + mesh.name + "'";
    size_t nv = mesh.positions.size();
    for (const auto& set : mesh.uvs) {
      if (set.size() != nv) {
        notes.push_back(who + ": UV set " + std::to_string(info.uv_sets) + " has " + std::to_string(set.size()) +
                        " entries for " + std::to_string(nv) + " vertices; it and later sets ignored");
        break;
      }
      ++info.uv_sets;
    }
    info.normals = !mesh.normals.empty() && mesh.normals.size() == nv;
    if (!mesh.normals.empty() && !info.normals)
      notes.push_back(who + ": " + std::to_string(mesh.normals.size()) + " normals for " + std::to_string(nv) +
                      " vertices; face normals used");
    info.colors = !mesh.colors.empty() && mesh.colors.size() == nv;
    if (!mesh.colors.empty() && !info.colors)
      notes.push_back(who + ": " + std::to_string(mesh.colors.size()) + " colours for " + std::to_string(nv) +
                      " vertices; ignored");
    if (mesh.indices.size() % 3)
      notes.push_back(who + ": " + std::to_string(mesh.indices.size()) + " indices is not a whole number of triangles");
    size_t nt = mesh.indices.size() / 3;
    if (nv == 0 || nt == 0) continue;
    if (nv > 0xffffffffu) {
      notes.push_back(who + ": too many vertices; skipped");
      continue;
    }
    fill_uv_lod(info);

    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), nv));
    auto* ix = static_cast<uint32_t*>(
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(uint32_t), nt));
    if (!v || !ix) {
      rtcReleaseGeometry(g);
      throw Error("Embree: cannot allocate buffers for " + who);
    }
    std::vector<bool> bad_vertex(nv, false);
    for (size_t k = 0; k < nv; ++k) {
      const glm::vec3& p = mesh.positions[k];
      bad_vertex[k] = !finite(p);
      v[3 * k] = bad_vertex[k] ? 0.0f : p.x;
      v[3 * k + 1] = bad_vertex[k] ? 0.0f : p.y;
      v[3 * k + 2] = bad_vertex[k] ? 0.0f : p.z;
    }
    size_t out_of_range = 0, not_finite = 0;
    for (size_t t = 0; t < nt; ++t) {
      uint32_t a = mesh.indices[3 * t], b = mesh.indices[3 * t + 1], c = mesh.indices[3 * t + 2];
      bool ok = a < nv && b < nv && c < nv;
      if (!ok) ++out_of_range;
      if (ok && (bad_vertex[a] || bad_vertex[b] || bad_vertex[c])) {
        ok = false;
        ++not_finite;
      }
      // A triangle with three equal corners is never hit, and keeps the
      // primitive IDs of the others.
      ix[3 * t] = ok ? a : 0;
      ix[3 * t + 1] = ok ? b : 0;
      ix[3 * t + 2] = ok ? c : 0;
    }
    if (out_of_range)
      notes.push_back(who + ": " + std::to_string(out_of_range) + " triangles refer to vertices past " +
                      std::to_string(nv) + "; skipped");
    if (not_finite) notes.push_back(who + ": " + std::to_string(not_finite) + " triangles have non-finite corners; skipped");
    if (needs_filter[mi]) {
      rtcSetGeometryIntersectFilterFunction(g, filter_hits);
      rtcSetGeometryOccludedFilterFunction(g, filter_hits);
    }
    rtcCommitGeometry(g);
    RTCScene ms = rtcNewScene(device);
    rtcAttachGeometry(ms, g);
    rtcReleaseGeometry(g);
    rtcCommitScene(ms);
    mesh_scenes[mi] = ms;
  }

  root = rtcNewScene(device);
  for (size_t i = 0; i < instances.size(); ++i) {
    InstanceInfo& inst = instances[i];
    if (!inst.mesh) continue;
    size_t mi = static_cast<size_t>(inst.mesh - sc.meshes.data());
    if (!mesh_scenes[mi]) {
      inst.mesh = nullptr;
      continue;
    }
    inst.info = &meshes[mi];
    if (inst.overlay) continue;  // shaded through its base, never hit
    inst.bounds = inst.mesh->bounds.empty() ? scene::Bounds{} : inst.mesh->bounds.transformed(inst.to_world);
    if (inst.mesh->bounds.empty()) {
      scene::Bounds b;
      for (const auto& p : inst.mesh->positions)
        if (finite(p)) b.add(p);
      inst.bounds = b.transformed(inst.to_world);
    }
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(g, mesh_scenes[mi]);
    rtcSetGeometryTransform(g, 0, RTC_FORMAT_FLOAT4X4_COLUMN_MAJOR, glm::value_ptr(inst.to_world));
    rtcCommitGeometry(g);
    rtcAttachGeometryByID(root, g, static_cast<unsigned>(i));
    rtcReleaseGeometry(g);
    triangles += inst.mesh->triangle_count();
  }
  rtcCommitScene(root);

  {
    std::lock_guard lock(errors->m);
    if (!errors->list.empty()) {
      std::string first = errors->list.front();
      rtcSetDeviceErrorFunction(device, nullptr, nullptr);
      throw Error(first);
    }
  }
  rtcSetDeviceErrorFunction(device, nullptr, nullptr);

  // Each distinct message once, in the order met.
  std::set<std::string> seen;
  for (auto& n : notes)
    if (seen.insert(n).second) warnings.push_back(std::move(n));
}

TraceScene::~TraceScene() { release(); }

void TraceScene::release() {
  if (device) rtcSetDeviceErrorFunction(device, nullptr, nullptr);
  if (root) rtcReleaseScene(root);
  root = nullptr;
  for (RTCScene& s : mesh_scenes)
    if (s) rtcReleaseScene(s);
  mesh_scenes.clear();
  if (device) rtcReleaseDevice(device);
  device = nullptr;
}

}  // namespace lx::trace
