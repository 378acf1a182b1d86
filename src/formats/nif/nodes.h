// Scene-graph blocks: the NiObjectNET / NiAVObject bases, NiNode and its
// variants, NiCamera and NiSequenceStreamHelper (the root of .kf files).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "formats/nif/block.h"
#include "formats/nif/math.h"
#include "formats/nif/types.h"

namespace lx::nif {

class NiExtraData;
class NiTimeController;
class NiProperty;
class NiDynamicEffect;
class NiScreenPolygon;
class NiAccumulator;

// A collision bound; rare in Morrowind files. `type` picks the member used.
struct BoundingVolume {
  enum : uint32_t { kSphere = 0, kBox = 1, kCapsule = 2, kUnion = 4, kHalfSpace = 5 };
  struct Box {
    Vec3 center;
    Vec3 axes[3];
    Vec3 extents;
  };
  struct Capsule {
    Vec3 center, origin;
    float extent = 0, radius = 0;
  };
  uint32_t type = kSphere;
  Bound sphere;
  Box box;
  Capsule capsule;
  std::vector<BoundingVolume> members;  // kUnion
  Plane half_space;                     // kHalfSpace: only the plane in 4.0.0.2
};

class NiObjectNET : public Block {
 public:
  std::string name;
  Ref<NiExtraData> extra_data;      // head of a list chained through NiExtraData::next
  Ref<NiTimeController> controller;  // head of a list chained through NiTimeController::next
  LX_NIF_ABSTRACT(NiObjectNET);
};

class NiAVObject : public NiObjectNET {
 public:
  enum : uint16_t { kHidden = 0x1 };
  uint16_t flags = 0;
  Vec3 translation;
  Mat33 rotation;
  float scale = 1;
  Vec3 velocity;
  std::vector<Ref<NiProperty>> properties;
  uint32_t has_bounding_volume = 0;
  BoundingVolume bounding_volume;

  Transform local_transform() const { return {rotation, translation, scale}; }
  bool hidden() const { return (flags & kHidden) != 0; }
  LX_NIF_ABSTRACT(NiAVObject);
};

class NiNode : public NiAVObject {
 public:
  std::vector<Ref<NiAVObject>> children;
  std::vector<Ref<NiDynamicEffect>> effects;
  LX_NIF_BLOCK(NiNode);
};

// Same layout as NiNode; they differ in meaning only.
class AvoidNode : public NiNode {
 public:
  LX_NIF_BLOCK_SAME(AvoidNode)
};
// Billboard mode = (flags >> 5) & 3.
class NiBillboardNode : public NiNode {
 public:
  LX_NIF_BLOCK_SAME(NiBillboardNode)
};
class NiBSAnimationNode : public NiNode {
 public:
  LX_NIF_BLOCK_SAME(NiBSAnimationNode)
};
class NiBSParticleNode : public NiNode {
 public:
  LX_NIF_BLOCK_SAME(NiBSParticleNode)
};
class NiCollisionSwitch : public NiNode {
 public:
  LX_NIF_BLOCK_SAME(NiCollisionSwitch)
};
// The collision mesh: never drawn.
class RootCollisionNode : public NiNode {
 public:
  LX_NIF_BLOCK_SAME(RootCollisionNode)
};
class BSMirroredNode : public NiNode {
 public:
  LX_NIF_BLOCK_SAME(BSMirroredNode)
};
class NiBSAnimationManager : public NiNode {
 public:
  LX_NIF_BLOCK_SAME(NiBSAnimationManager)
};

// Draws only the child at `index`.
class NiSwitchNode : public NiNode {
 public:
  uint32_t index = 0;
  LX_NIF_BLOCK(NiSwitchNode);
};

class NiFltAnimationNode : public NiSwitchNode {
 public:
  float period = 0;
  LX_NIF_BLOCK(NiFltAnimationNode);
};

// Child i is drawn between ranges[i].near and ranges[i].far from `center`.
class NiLODNode : public NiSwitchNode {
 public:
  struct Range {
    float near_extent = 0, far_extent = 0;
  };
  Vec3 center;
  std::vector<Range> ranges;
  LX_NIF_BLOCK(NiLODNode);
};

class NiSortAdjustNode : public NiNode {
 public:
  uint32_t sorting_mode = 0;
  Ref<NiAccumulator> accumulator;
  LX_NIF_BLOCK(NiSortAdjustNode);
};

// Sorting helpers a NiSortAdjustNode may name; no fields.
class NiAccumulator : public Block {
 public:
  LX_NIF_ABSTRACT(NiAccumulator);
};
class NiAlphaAccumulator : public NiAccumulator {
 public:
  LX_NIF_BLOCK_SAME(NiAlphaAccumulator)
};
class NiClusterAccumulator : public NiAlphaAccumulator {
 public:
  LX_NIF_BLOCK_SAME(NiClusterAccumulator)
};

class NiBSPNode : public NiNode {
 public:
  Plane plane;
  LX_NIF_BLOCK(NiBSPNode);
};

class NiCamera : public NiAVObject {
 public:
  float frustum[6] = {};   // left, right, top, bottom, near, far
  float viewport[4] = {};  // left, right, top, bottom
  float lod_adjust = 1;
  Ref<NiAVObject> scene;
  std::vector<Ref<NiScreenPolygon>> screen_polygons;
  LX_NIF_BLOCK(NiCamera);
};

// The root of a .kf animation file: a name, extra data (text keys) and a
// chain of keyframe controllers.
class NiSequenceStreamHelper : public NiObjectNET {
 public:
  LX_NIF_BLOCK_SAME(NiSequenceStreamHelper)
};

}  // namespace lx::nif
