// Skinning: which bones move which vertices of a NiTriShape.
#pragma once

#include <cstdint>
#include <vector>

#include "formats/nif/nodes.h"

namespace lx::nif {

class NiSkinData;
class NiSkinPartition;

class NiSkinInstance : public Block {
 public:
  Ref<NiSkinData> data;
  Ptr<NiNode> skeleton_root;
  std::vector<Ptr<NiNode>> bones;
  LX_NIF_BLOCK(NiSkinInstance);
};

// Stored rotation, translation, scale: not NiAVObject's order.
struct SkinTransform {
  Mat33 rotation;
  Vec3 translation;
  float scale = 1;
};

class NiSkinData : public Block {
 public:
  struct Bone {
    SkinTransform transform;
    Bound bound;
    std::vector<VertexWeight> weights;
  };
  SkinTransform transform;
  Ref<NiSkinPartition> partition;
  std::vector<Bone> bones;
  LX_NIF_BLOCK(NiSkinData);
};

// Hardware-skinning partitions; usually absent from Morrowind files.
class NiSkinPartition : public Block {
 public:
  struct Partition {
    uint16_t num_vertices = 0;
    uint16_t num_weights_per_vertex = 0;
    std::vector<uint16_t> bones;
    std::vector<uint16_t> vertex_map;  // num_vertices
    std::vector<float> weights;        // num_vertices × num_weights_per_vertex
    std::vector<Triangle> triangles;
    std::vector<std::vector<uint16_t>> strips;
    uint8_t has_bone_indices = 0;
    std::vector<uint8_t> bone_indices;  // num_vertices × num_weights_per_vertex
  };
  std::vector<Partition> partitions;
  LX_NIF_BLOCK(NiSkinPartition);
};

}  // namespace lx::nif
