// NIF to renderer-neutral shapes: the nif model view gives triangles in
// model space with the properties in force; this maps those properties onto
// scene::Material (FORMATS.md 3.4, as OpenMW reads them).
#include <algorithm>
#include <functional>

#include <glm/gtc/type_ptr.hpp>

#include "core/error.h"
#include "core/strings.h"
#include "formats/nif/file.h"
#include "formats/nif/model.h"
#include "formats/nif/nodes.h"
#include "formats/nif/textures.h"
#include "tes3/models.h"

namespace lx::tes3 {

namespace {

glm::vec3 v3(const nif::Vec3& v) { return {v.x, v.y, v.z}; }
glm::vec3 c3(const nif::Color3& c) { return {c.r, c.g, c.b}; }

scene::BlendFactor blend_factor(uint16_t f) {
  using B = scene::BlendFactor;
  static constexpr B table[] = {B::One,         B::Zero,        B::SrcColor, B::InvSrcColor,
                                B::DstColor,    B::InvDstColor, B::SrcAlpha, B::InvSrcAlpha,
                                B::DstAlpha,    B::InvDstAlpha, B::SrcAlphaSaturate};
  return f < std::size(table) ? table[f] : B::One;
}

scene::Material material_of(const nif::RenderState& s, bool has_colors,
                            std::array<std::string, scene::kTextureSlots>& files) {
  scene::Material m;
  if (s.material.present) {
    m.ambient = c3(s.material.ambient);
    m.diffuse = c3(s.material.diffuse);
    m.emissive = c3(s.material.emissive);
    m.alpha = s.material.alpha;
    m.glossiness = s.material.glossiness;
  }
  // Specular stays off: Morrowind disables it and OpenMW forces it to 0 for
  // 4.0.0.2 files.
  if (s.texturing.present) {
    for (size_t slot = 0; slot < scene::kTextureSlots; ++slot) {
      const nif::TextureMap& t = s.texturing.maps[slot];
      if (!t.present || t.file.empty()) continue;
      files[slot] = t.file;
      scene::TextureBinding& b = m.textures[slot];
      b.uv_set = static_cast<int>(t.uv_set);
      b.wrap_s = t.wrap_s();
      b.wrap_t = t.wrap_t();
      // 0 nearest, 1 bilerp, 2 trilerp, 3 nearest-mip-nearest, 4 nearest-mip-lerp, 5 bilerp-mip-nearest
      b.linear = t.filter_mode != 0 && t.filter_mode != 3 && t.filter_mode != 4;
      b.mipmaps = t.filter_mode >= 2;
    }
  }
  if (s.alpha.present) {
    if (s.alpha.test) {
      m.alpha_mode = scene::AlphaMode::Test;
      m.alpha_test = static_cast<scene::CompareFunc>(std::min<uint16_t>(s.alpha.test_function, 7));
      m.alpha_threshold = s.alpha.threshold / 255.0f;
    } else if (s.alpha.blend) {
      m.alpha_mode = scene::AlphaMode::Blend;
    }
    m.src_blend = blend_factor(s.alpha.source_factor);
    m.dst_blend = blend_factor(s.alpha.destination_factor);
    if (m.dst_blend == scene::BlendFactor::DstAlpha) m.dst_blend = scene::BlendFactor::One;  // as OpenMW
    m.sort = !s.alpha.no_sort;
  }
  if (s.vertex_color.present) {
    m.vertex_colors = s.vertex_color.vertex_mode == 0   ? scene::VertexColorMode::Ignore
                      : s.vertex_color.vertex_mode == 1 ? scene::VertexColorMode::Emissive
                                                        : scene::VertexColorMode::AmbientDiffuse;
    m.lighting = s.vertex_color.lighting_mode != 0;
  } else {
    m.vertex_colors = has_colors ? scene::VertexColorMode::AmbientDiffuse : scene::VertexColorMode::Ignore;
  }
  if (s.zbuffer.present) {
    m.depth_test = s.zbuffer.test;
    m.depth_write = s.zbuffer.write;
  }
  m.two_sided = s.two_sided();
  m.wireframe = s.wireframe.present && s.wireframe.enabled;
  return m;
}

// The model-space position of the node named AttachLight, walking from the
// roots with the same root rule as the model view.
std::optional<glm::vec3> find_attach_light(const nif::File& f) {
  std::optional<glm::vec3> found;
  std::function<void(int32_t, const nif::Transform&, int)> walk = [&](int32_t index, const nif::Transform& parent,
                                                                      int depth) {
    if (found || depth > static_cast<int>(nif::File::kMaxNodeDepth)) return;
    const auto* obj = dynamic_cast<const nif::NiAVObject*>(f.block(index));
    if (!obj) return;
    bool root = depth == 0;
    nif::Transform world = (root && obj->name != "Bip01") ? parent : parent * obj->local_transform();
    if (iequals(obj->name, "AttachLight")) {
      found = v3(world.translation);
      return;
    }
    if (const auto* node = dynamic_cast<const nif::NiNode*>(obj))
      for (const auto& c : node->children) walk(c.index, world, depth + 1);
  };
  for (int32_t r : f.roots) walk(r, nif::Transform{}, 0);
  return found;
}

}  // namespace

ParsedModel parse_nif(std::span<const uint8_t> bytes, const std::string& name) {
  ParsedModel out;
  try {
    with_file(name, [&] {
      nif::File file = nif::File::read(bytes);
      nif::Model model = nif::build_model(file);
      for (const nif::Shape& s : model.shapes) {
        if (s.indices.empty()) continue;
        ModelShape ms;
        ms.mesh.name = s.name;
        ms.mesh.positions.reserve(s.positions.size());
        for (const auto& p : s.positions) ms.mesh.positions.push_back(v3(s.world.apply(p)));
        for (const auto& n : s.normals) {
          glm::vec3 d = v3(s.world.apply_direction(n));
          float len = glm::length(d);
          ms.mesh.normals.push_back(len > 0 ? d / len : glm::vec3(0, 0, 1));
        }
        for (const auto& c : s.colors) ms.mesh.colors.push_back({c.r, c.g, c.b, c.a});
        for (const auto& set : s.uv_sets) {
          std::vector<glm::vec2> uv;
          uv.reserve(set.size());
          for (const auto& t : set) uv.push_back({t.u, t.v});
          ms.mesh.uvs.push_back(std::move(uv));
        }
        ms.mesh.indices = s.indices;
        ms.mesh.compute_bounds();
        ms.material = material_of(s.state, !s.colors.empty(), ms.texture_files);
        ms.material.name = s.name;
        out.bounds.add(ms.mesh.bounds);
        out.shapes.push_back(std::move(ms));
      }
      // Particle systems: drawn with vertex colours (OpenMW applies the
      // drawable properties to a particle system as to a shape that has
      // them: nifloader.cpp handleParticleSystem).
      for (const nif::ParticleShape& p : model.particles) {
        ModelParticles mp;
        mp.system = p.system;
        float m[16];
        p.world.to_mat4(m);
        mp.transform = glm::make_mat4(m);
        mp.material = material_of(p.state, true, mp.texture_files);
        mp.material.name = p.name;
        mp.seed = nif::particle_seed(p.block);
        out.particles.push_back(std::move(mp));
      }
      out.attach_light = find_attach_light(file);
      for (const auto& b : file.blocks)
        if (const auto* src = dynamic_cast<const nif::NiSourceTexture*>(b.get()); src && src->use_external)
          if (!src->file_name.empty() &&
              std::find(out.texture_names.begin(), out.texture_names.end(), src->file_name) == out.texture_names.end())
            out.texture_names.push_back(src->file_name);
    });
  } catch (const Error& e) {
    out = ParsedModel{};
    out.error = e.what();
  }
  return out;
}

}  // namespace lx::tes3
