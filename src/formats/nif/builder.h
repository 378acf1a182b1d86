// Writing NIFs from code: a scene root, nodes, triangle shapes and the
// properties Morrowind meshes use, with every count, flag and bound filled
// in. The result is an ordinary File (parents before children, as
// exporters write them) that File::write() turns into bytes.
//
//   Builder b;                                   // NiNode "Scene Root"
//   auto box = b.add_shape(b.root(), "Box", make_box({32, 32, 32}));
//   b.add_texture(box, "tx_crate.dds");
//   b.add_material(box, {});
//   std::vector<uint8_t> nif = b.write();
#pragma once

#include <optional>
#include <type_traits>
#include <string>
#include <unordered_map>
#include <vector>

#include "formats/nif/blocks.h"
#include "formats/nif/file.h"

namespace lx::nif {

struct Mesh {
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;   // empty or one per position
  std::vector<Color4> colors;  // empty or one per position
  std::vector<std::vector<TexCoord>> uv_sets;  // each one per position
  std::vector<Triangle> triangles;  // counter-clockwise front faces
};

// An axis-aligned box centred on the origin: 24 vertices (4 per face, so
// each face has its own normal and full 0..1 UVs) and 12 triangles.
Mesh make_box(Vec3 half_extents);
// A cylinder standing on the origin along +Z (pillars, candles): `segments`
// side quads with smooth normals and u running once round, and flat caps.
Mesh make_cylinder(float radius, float height, int segments = 16);

struct TextureSpec {
  std::string file;  // "tx_crate.dds" or "textures\\tx_crate.dds"
  uint32_t clamp_mode = TexDesc::kWrapWrap;
  uint32_t filter_mode = TexDesc::kTrilinear;
  uint32_t uv_set = 0;
};

struct TexturingSpec {
  uint32_t apply_mode = NiTexturingProperty::kModulate;
  std::optional<TextureSpec> maps[10];  // NiTexturingProperty::Slot order
  TexturingSpec& base(TextureSpec t) { return set(NiTexturingProperty::kBase, std::move(t)); }
  TexturingSpec& dark(TextureSpec t) { return set(NiTexturingProperty::kDark, std::move(t)); }
  TexturingSpec& detail(TextureSpec t) { return set(NiTexturingProperty::kDetail, std::move(t)); }
  TexturingSpec& glow(TextureSpec t) { return set(NiTexturingProperty::kGlow, std::move(t)); }
  TexturingSpec& decal(TextureSpec t) { return set(NiTexturingProperty::kDecal0, std::move(t)); }
  TexturingSpec& set(size_t slot, TextureSpec t) {
    maps[slot] = std::move(t);
    return *this;
  }
};

struct MaterialSpec {
  std::string name = "Material";
  Color3 ambient{1, 1, 1}, diffuse{1, 1, 1}, specular{0, 0, 0}, emissive{0, 0, 0};
  float glossiness = 10, alpha = 1;
};

struct AlphaSpec {
  bool blend = true;
  uint16_t source_factor = NiAlphaProperty::kSrcAlpha;
  uint16_t destination_factor = NiAlphaProperty::kInvSrcAlpha;
  bool test = false;
  uint16_t test_function = NiAlphaProperty::kGreater;
  uint8_t threshold = 0;
  bool no_sort = false;
};

// What add_particles() made: the particle object, its data and the
// controller, for a caller to fill in further (rates, angles, modifiers).
struct ParticleRefs {
  Ref<NiAutoNormalParticles> shape;
  Ref<NiAutoNormalParticlesData> data;
  Ref<NiParticleSystemController> controller;
};

class Builder {
 public:
  explicit Builder(std::string root_name = "Scene Root");

  Ref<NiNode> root() const { return Ref<NiNode>(0); }
  Ref<NiNode> add_node(Ref<NiNode> parent, std::string name, const Transform& local = {});
  // A NiBSParticleNode: its flags say whether the particle controllers
  // below run on their own (0x20 auto-play) and in which space (0x80 local).
  Ref<NiNode> add_particle_node(Ref<NiNode> parent, std::string name, uint16_t flags, const Transform& local = {});
  // A NiAutoNormalParticles with one saved particle per position (vertex i,
  // age 0, life span 1 s, sizes 1), all of them active, and an active
  // NiParticleSystemController that emits nothing yet (birth rate 0, use
  // birth rate set) from `emitter` (the parent when null).
  ParticleRefs add_particles(Ref<NiNode> parent, std::string name, const std::vector<Vec3>& positions,
                             const Transform& local = {}, Ref<NiAVObject> emitter = Ref<NiAVObject>());
  // Appends a modifier (or, for a NiParticleCollider, a collider) to the
  // controller's chain and points it back at the controller.
  template <class M>
  Ref<M> add_particle_modifier(Ref<NiParticleSystemController> controller, std::unique_ptr<M> m) {
    Ref<M> r = file_.add(std::move(m));
    chain_modifier(controller, r, std::is_base_of_v<NiParticleCollider, M>);
    return r;
  }

  // Throws FormatError when the mesh's arrays disagree in length or a
  // triangle names a missing vertex.
  Ref<NiTriShape> add_shape(Ref<NiNode> parent, std::string name, const Mesh& mesh, const Transform& local = {});

  // Properties go on any object and apply to its subtree. Texture sources
  // are shared between properties that name the same file.
  Ref<NiTexturingProperty> add_texturing(Ref<NiAVObject> target, const TexturingSpec& spec);
  Ref<NiTexturingProperty> add_texture(Ref<NiAVObject> target, std::string base_file) {
    return add_texturing(target, TexturingSpec{}.base({std::move(base_file)}));
  }
  Ref<NiMaterialProperty> add_material(Ref<NiAVObject> target, const MaterialSpec& spec);
  Ref<NiAlphaProperty> add_alpha(Ref<NiAVObject> target, const AlphaSpec& spec);
  Ref<NiVertexColorProperty> add_vertex_colors(Ref<NiAVObject> target, uint32_t vertex_mode, uint32_t lighting_mode);
  Ref<NiZBufferProperty> add_zbuffer(Ref<NiAVObject> target, bool test, bool write);
  // A NiStencilProperty with draw mode "both": no back-face culling.
  Ref<NiStencilProperty> add_two_sided(Ref<NiAVObject> target);
  // Any other property, already filled in.
  template <class P>
  Ref<P> add_property(Ref<NiAVObject> target, std::unique_ptr<P> p) {
    Ref<P> r = file_.add(std::move(p));
    attach(target, r);
    return r;
  }
  // A string on an object's extra-data list ("MRK", "NCO").
  Ref<NiStringExtraData> add_string(Ref<NiObjectNET> target, std::string value);

  File& file() { return file_; }
  const File& file() const { return file_; }
  std::vector<uint8_t> write() const { return file_.write(); }

 private:
  template <class T>
  T& at(Ref<T> r);
  void attach(Ref<NiAVObject> target, Ref<NiProperty> p);
  void chain_modifier(Ref<NiParticleSystemController> controller, Ref<NiParticleModifier> m, bool collider);
  Ref<NiSourceTexture> source(const std::string& file);

  File file_;
  std::unordered_map<std::string, Ref<NiSourceTexture>> sources_;
};

}  // namespace lx::nif
