#include "formats/nif/model.h"

#include <fmt/format.h>

#include "core/error.h"
#include "core/strings.h"
#include "formats/nif/blocks.h"
#include "formats/nif/file.h"
#include "formats/nif/pose.h"

namespace lx::nif {

size_t Model::triangle_count() const {
  size_t n = 0;
  for (const Shape& s : shapes) n += s.triangle_count();
  return n;
}

namespace {

// The properties in force at a point of the tree, one per type.
struct Inherited {
  const NiTexturingProperty* texturing = nullptr;
  const NiMaterialProperty* material = nullptr;
  const NiAlphaProperty* alpha = nullptr;
  const NiVertexColorProperty* vertex_color = nullptr;
  const NiZBufferProperty* zbuffer = nullptr;
  const NiSpecularProperty* specular = nullptr;
  const NiWireframeProperty* wireframe = nullptr;
  const NiStencilProperty* stencil = nullptr;
  const NiDitherProperty* dither = nullptr;
  const NiShadeProperty* shade = nullptr;
  const NiFogProperty* fog = nullptr;

  void take(const NiProperty* p) {
    if (auto* x = dynamic_cast<const NiTexturingProperty*>(p)) texturing = x;
    else if (auto* x = dynamic_cast<const NiMaterialProperty*>(p)) material = x;
    else if (auto* x = dynamic_cast<const NiAlphaProperty*>(p)) alpha = x;
    else if (auto* x = dynamic_cast<const NiVertexColorProperty*>(p)) vertex_color = x;
    else if (auto* x = dynamic_cast<const NiZBufferProperty*>(p)) zbuffer = x;
    else if (auto* x = dynamic_cast<const NiSpecularProperty*>(p)) specular = x;
    else if (auto* x = dynamic_cast<const NiWireframeProperty*>(p)) wireframe = x;
    else if (auto* x = dynamic_cast<const NiStencilProperty*>(p)) stencil = x;
    else if (auto* x = dynamic_cast<const NiDitherProperty*>(p)) dither = x;
    else if (auto* x = dynamic_cast<const NiShadeProperty*>(p)) shade = x;
    else if (auto* x = dynamic_cast<const NiFogProperty*>(p)) fog = x;
  }
};

TextureMap texture_map(const File& f, const NiTexturingProperty::Map& m) {
  TextureMap t;
  t.present = true;
  t.clamp_mode = m.desc.clamp_mode;
  t.filter_mode = m.desc.filter_mode;
  t.uv_set = m.desc.uv_set;
  t.source_block = m.desc.source.index;
  if (const auto* src = f.get(m.desc.source)) {
    if (src->use_external) {
      t.file = src->file_name;
    } else if (src->use_internal) {
      t.pixels = f.get(src->pixel_data);
      t.pixels_block = t.pixels ? src->pixel_data.index : -1;
    }
  }
  return t;
}

RenderState render_state(const File& f, const Inherited& in) {
  RenderState s;
  if (const auto* p = in.texturing) {
    s.texturing.present = true;
    s.texturing.apply_mode = p->apply_mode;
    for (size_t i = 0; i < p->maps.size() && i < Texturing::kSlots; ++i) {
      if (!p->maps[i].has) continue;
      s.texturing.maps[i] = texture_map(f, p->maps[i]);
      if (i == Texturing::kBump) {
        s.texturing.bump_luma_scale = p->maps[i].luma_scale;
        s.texturing.bump_luma_offset = p->maps[i].luma_offset;
        s.texturing.bump_matrix = p->maps[i].bump_matrix;
      }
    }
  }
  if (const auto* p = in.material) {
    s.material = {true, p->ambient, p->diffuse, p->specular, p->emissive, p->glossiness, p->alpha};
  }
  if (const auto* p = in.alpha) {
    s.alpha = {true,          p->flags,  p->blend(),      p->source_factor(), p->destination_factor(),
               p->test(),     p->test_function(), p->threshold, p->no_sort()};
  }
  if (const auto* p = in.vertex_color) s.vertex_color = {true, p->vertex_mode, p->lighting_mode};
  if (const auto* p = in.zbuffer) s.zbuffer = {true, p->depth_test(), p->depth_write(), p->depth_function()};
  if (const auto* p = in.specular) s.specular = {true, (p->flags & 1) != 0};
  if (const auto* p = in.wireframe) s.wireframe = {true, (p->flags & 1) != 0};
  if (const auto* p = in.stencil) {
    s.stencil = {true,           p->enabled != 0,  p->function,    p->reference, p->mask,
                 p->fail_action, p->z_fail_action, p->pass_action, p->draw_mode};
  }
  s.dither = in.dither != nullptr;
  s.shade = in.shade != nullptr;
  s.fog = in.fog != nullptr;
  return s;
}

bool has_marker_string(const File& f, const NiObjectNET& root) {
  // The chain is acyclic in a checked file; the bound guards one built in
  // code that was never checked.
  Ref<NiExtraData> e = root.extra_data;
  for (size_t steps = 0; steps <= f.size() && !e.null(); ++steps) {
    const NiExtraData* x = f.get(e);
    if (!x) break;
    if (auto* s = dynamic_cast<const NiStringExtraData*>(x); s && s->value.starts_with("MRK")) return true;
    e = x->next;
  }
  return false;
}

class Walker {
 public:
  Walker(const File& f, Model& m) : f_(f), m_(m), objects_(f.size()) {}

  void root(int32_t index) {
    const auto* o = dynamic_cast<const NiAVObject*>(f_.block(index));
    if (!o) return;
    markers_ = has_marker_string(f_, *o);
    m_.editor_markers_hidden = m_.editor_markers_hidden || markers_;
    Transform local = iequals(o->name, "Bip01") ? o->local_transform() : Transform{};
    visit(*o, index, local, Inherited{}, {}, 0);
  }

  // After every root: the particle systems, now that every emitter node's
  // transform is known (an emitter may come after its particles).
  void particle_systems(float time) {
    for (const Pending& p : pending_) {
      const auto& g = static_cast<const NiGeometry&>(*f_.block(p.index));
      std::optional<ParticleSystemDesc> d = describe_particles(f_, p.index, p.world, p.anim_flags, objects_);
      if (!d) continue;
      ParticleShape ps;
      ps.name = g.name;
      ps.type = std::string(g.type());
      ps.block = p.index;
      ps.data_block = g.data.index;
      ps.world = p.world;
      ps.state = render_state(f_, p.props);
      ps.particles = simulate(*d, time, particle_seed(p.index));
      ps.system = std::move(*d);
      m_.particles.push_back(std::move(ps));
    }
  }

 private:
  struct Billboard {
    bool on = false;
    uint16_t mode = 0;
    // The flags of the nearest NiBSAnimationNode / NiBSParticleNode above
    // (OpenMW's animflags: auto-play, local-space particles).
    uint16_t anim_flags = 0;
  };
  struct Pending {
    int32_t index;
    Transform world;
    Inherited props;
    uint16_t anim_flags;
  };

  void child(int32_t index, const Transform& parent, const Inherited& props, Billboard bb, size_t depth) {
    const auto* o = dynamic_cast<const NiAVObject*>(f_.block(index));
    if (o) visit(*o, index, parent * o->local_transform(), props, bb, depth);
  }

  void visit(const NiAVObject& o, int32_t index, const Transform& world, Inherited props, Billboard bb, size_t depth) {
    if (++visits_ > kMaxVisits)
      throw FormatError(fmt::format("scene graph has more than {} objects to walk (shared subtrees)", kMaxVisits));
    if (depth > File::kMaxNodeDepth)
      throw FormatError(fmt::format("node tree deeper than {} levels at {}", File::kMaxNodeDepth, f_.describe(index)));
    if (o.hidden() || dynamic_cast<const RootCollisionNode*>(&o)) return;
    for (const auto& p : o.properties) props.take(f_.get(p));
    if (auto& slot = objects_[static_cast<size_t>(index)]; !slot) slot = world;

    if (const auto* node = dynamic_cast<const NiNode*>(&o)) {
      if (dynamic_cast<const NiBillboardNode*>(node)) {
        bb.on = true;
        bb.mode = static_cast<uint16_t>((node->flags >> 5) & 3);
      }
      if (dynamic_cast<const NiBSAnimationNode*>(node) || dynamic_cast<const NiBSParticleNode*>(node))
        bb.anim_flags = node->flags;
      if (const auto* lod = dynamic_cast<const NiLODNode*>(node)) {
        size_t best = 0;
        for (size_t i = 1; i < lod->ranges.size() && i < node->children.size(); ++i)
          if (lod->ranges[i].near_extent < lod->ranges[best].near_extent) best = i;
        if (best < node->children.size()) child(node->children[best].index, world, props, bb, depth + 1);
      } else if (const auto* sw = dynamic_cast<const NiSwitchNode*>(node)) {
        if (sw->index < node->children.size()) child(node->children[sw->index].index, world, props, bb, depth + 1);
      } else {
        for (const auto& c : node->children) child(c.index, world, props, bb, depth + 1);
      }
      return;
    }
    if (dynamic_cast<const NiTriShape*>(&o) || dynamic_cast<const NiTriStrips*>(&o))
      shape(static_cast<const NiGeometry&>(o), index, world, props, bb);
    if (dynamic_cast<const NiParticles*>(&o)) {
      if (pending_.size() >= kMaxModelParticleSystems)
        too_big(fmt::format("{} particle systems", kMaxModelParticleSystems), index);
      pending_.push_back({index, world, props, bb.anim_flags});
    }
  }

  [[noreturn]] void too_big(const std::string& limit, int32_t index) const {
    throw FormatError(fmt::format("model would draw more than {} (at {}; shared subtrees repeat a shape once per path)",
                                  limit, f_.describe(static_cast<size_t>(index))));
  }

  bool skipped(const std::string& name) const {
    return istarts_with(name, "shadow") || istarts_with(name, "tri shadow") ||
           (markers_ && istarts_with(name, "tri editormarker"));
  }

  void shape(const NiGeometry& g, int32_t index, const Transform& world, const Inherited& props, Billboard bb) {
    if (skipped(g.name)) return;
    const auto* data = dynamic_cast<const NiTriBasedGeomData*>(f_.block(g.data.index));
    // Checked before anything is copied: shared subtrees repeat a shape
    // once per path, so the output is not bounded by the file's size.
    if (m_.shapes.size() >= kMaxModelShapes) too_big(fmt::format("{} shapes", kMaxModelShapes), index);
    if (data) {
      size_t n = data->vertices.size() * sizeof(Vec3) + data->normals.size() * sizeof(Vec3) +
                 data->colors.size() * sizeof(Color4);
      for (const auto& set : data->uv_sets) n += set.size() * sizeof(TexCoord);
      if ((bytes_ += n) > kMaxModelBytes) too_big(fmt::format("{} MiB of vertex data", kMaxModelBytes >> 20), index);
    }
    Shape s;
    s.name = g.name;
    s.type = std::string(g.type());
    s.block = index;
    s.data_block = g.data.index;
    s.world = world;
    s.state = render_state(f_, props);
    s.skinned = !g.skin_instance.null();
    s.billboard = bb.on;
    s.billboard_mode = bb.mode;
    if (data) {
      size_t n = data->num_vertices;
      if (data->has_vertices) s.positions = data->vertices;
      if (data->has_normals && data->normals.size() == n) s.normals = data->normals;
      if (data->has_colors && data->colors.size() == n) s.colors = data->colors;
      if (data->has_uv) s.uv_sets = data->uv_sets;
      std::vector<Triangle> strip_tris;
      const std::vector<Triangle>* tris = nullptr;
      if (const auto* ts = dynamic_cast<const NiTriShapeData*>(data)) {
        tris = &ts->triangles;
      } else if (const auto* st = dynamic_cast<const NiTriStripsData*>(data)) {
        strip_tris = st->triangulate();
        tris = &strip_tris;
      }
      if (tris && (bytes_ += tris->size() * 3 * sizeof(uint32_t)) > kMaxModelBytes)
        too_big(fmt::format("{} MiB of vertex data", kMaxModelBytes >> 20), index);
      if (tris) {
        s.indices.reserve(tris->size() * 3);
        size_t nv = s.positions.size();
        for (const Triangle& t : *tris) {
          if (t.a >= nv || t.b >= nv || t.c >= nv) {
            ++m_.dropped_triangles;
            continue;
          }
          s.indices.insert(s.indices.end(), {t.a, t.b, t.c});
        }
      }
    }
    m_.shapes.push_back(std::move(s));
  }

  // Nodes may share children, so a small file could still describe an
  // exponential number of paths; real models have a few thousand objects.
  static constexpr size_t kMaxVisits = 1 << 20;

  const File& f_;
  Model& m_;
  bool markers_ = false;
  size_t visits_ = 0;
  size_t bytes_ = 0;  // of arrays copied into m_ so far
  ObjectTransforms objects_;  // model space, per block, first path found
  std::vector<Pending> pending_;
};

}  // namespace

uint64_t particle_seed(int32_t block) { return 0x6C78'7061'7274'0000ull ^ static_cast<uint32_t>(block); }

Model build_model(const File& file, float time) {
  Model m;
  Walker w(file, m);
  for (int32_t r : file.roots) w.root(r);
  w.particle_systems(time);
  // Each shape's controllers at `time`: base shape, UV transform (pose.h).
  for (Shape& s : m.shapes) {
    const auto* g = dynamic_cast<const NiGeometry*>(file.block(s.block));
    if (!g) continue;
    pose_morph_base(file, *g, s);
    pose_uv(file, *g, time, s);
  }
  return m;
}

}  // namespace lx::nif
