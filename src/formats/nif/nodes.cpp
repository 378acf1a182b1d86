#include "formats/nif/nodes.h"

#include "formats/nif/blocks.h"
#include "formats/nif/stream.h"

namespace lx::nif {

namespace {

// Unions nest; a hostile file could nest them deep enough to exhaust the
// stack, and real files have no reason to go past a couple of levels.
constexpr int kMaxBoundNesting = 16;

template <class S>
void bound_volume_fields(S& s, BoundingVolume& bv, int depth) {
  if (depth > kMaxBoundNesting) throw FormatError(fmt::format("bounding volumes nested deeper than {}", kMaxBoundNesting));
  s.u32(bv.type);
  switch (bv.type) {
    case BoundingVolume::kSphere:
      s.pod(bv.sphere);
      break;
    case BoundingVolume::kBox:
      s.pod(bv.box);
      break;
    case BoundingVolume::kCapsule:
      s.pod(bv.capsule);
      break;
    case BoundingVolume::kUnion:
      s.each(bv.members, u32_count, 4, [&](BoundingVolume& m) { bound_volume_fields(s, m, depth + 1); });
      break;
    case BoundingVolume::kHalfSpace:
      s.pod(bv.half_space);
      break;
    default:
      throw FormatError(fmt::format("unknown bounding volume type {}", bv.type));
  }
}

}  // namespace

template <class S>
void NiObjectNET::fields(S& s) {
  s.str(name);
  s.ref(extra_data);
  s.ref(controller);
}
LX_NIF_INSTANTIATE(NiObjectNET)

template <class S>
void NiAVObject::fields(S& s) {
  NiObjectNET::fields(s);
  s.u16(flags);
  s.pod(translation);
  s.pod(rotation);
  s.f32(scale);
  s.pod(velocity);
  s.refs(properties, u32_count);
  s.u32(has_bounding_volume);
  if (has_bounding_volume) bound_volume_fields(s, bounding_volume, 0);
}
LX_NIF_INSTANTIATE(NiAVObject)

template <class S>
void NiNode::fields(S& s) {
  NiAVObject::fields(s);
  s.refs(children, u32_count);
  s.refs(effects, u32_count);
}
LX_NIF_INSTANTIATE(NiNode)
LX_NIF_DEFINE(NiNode)
LX_NIF_DEFINE(AvoidNode)
LX_NIF_DEFINE(NiBillboardNode)
LX_NIF_DEFINE(NiBSAnimationNode)
LX_NIF_DEFINE(NiBSParticleNode)
LX_NIF_DEFINE(NiCollisionSwitch)
LX_NIF_DEFINE(RootCollisionNode)
LX_NIF_DEFINE(BSMirroredNode)
LX_NIF_DEFINE(NiBSAnimationManager)

template <class S>
void NiSwitchNode::fields(S& s) {
  NiNode::fields(s);
  s.u32(index);
}
LX_NIF_DEFINE(NiSwitchNode)

template <class S>
void NiFltAnimationNode::fields(S& s) {
  NiSwitchNode::fields(s);
  s.f32(period);
}
LX_NIF_DEFINE(NiFltAnimationNode)

template <class S>
void NiLODNode::fields(S& s) {
  NiSwitchNode::fields(s);
  s.pod(center);
  s.pods(ranges, u32_count);
}
LX_NIF_DEFINE(NiLODNode)

template <class S>
void NiSortAdjustNode::fields(S& s) {
  NiNode::fields(s);
  s.u32(sorting_mode);
  s.ref(accumulator);
}
LX_NIF_DEFINE(NiSortAdjustNode)

template <class S>
void NiAccumulator::fields(S&) {}
LX_NIF_DEFINE(NiAlphaAccumulator)
LX_NIF_DEFINE(NiClusterAccumulator)

template <class S>
void NiBSPNode::fields(S& s) {
  NiNode::fields(s);
  s.pod(plane);
}
LX_NIF_DEFINE(NiBSPNode)

template <class S>
void NiCamera::fields(S& s) {
  NiAVObject::fields(s);
  for (float& f : frustum) s.f32(f);
  for (float& f : viewport) s.f32(f);
  s.f32(lod_adjust);
  s.ref(scene);
  s.refs(screen_polygons, u32_count);
}
LX_NIF_DEFINE(NiCamera)

LX_NIF_DEFINE(NiSequenceStreamHelper)

}  // namespace lx::nif
