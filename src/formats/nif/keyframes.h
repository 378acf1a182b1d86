// Animation key data: key groups and the data blocks that hold them
// (NiKeyframeData for transforms, NiFloatData, NiPosData, NiColorData,
// NiUVData, NiVisData, NiMorphData). Evaluation is in keyframe_eval.h.
#pragma once

#include <cstdint>
#include <vector>

#include "formats/nif/block.h"
#include "formats/nif/types.h"

namespace lx::nif {

// How the keys of a group are interpolated.
enum KeyType : uint32_t { kLinearKey = 1, kQuadraticKey = 2, kTcbKey = 3, kXyzRotationKey = 4, kConstantKey = 5 };

template <class T>
struct Key {
  float time = 0;
  T value{};
  // Quadratic keys only, stored in this order: the tangent arriving at the
  // key, then the one leaving it (nif.xml calls them forward and backward).
  T in_tangent{}, out_tangent{};
  TCB tcb;  // TCB keys only
};

template <class T>
struct KeyGroup {
  uint32_t type = kLinearKey;  // stored only when there are keys
  std::vector<Key<T>> keys;
};

// Quaternion keys: quadratic ones carry no tangents.
struct QuatKey {
  float time = 0;
  Quat value;
  TCB tcb;  // TCB keys only
};

class NiKeyframeData : public Block {
 public:
  uint32_t rotation_type = kLinearKey;
  std::vector<QuatKey> rotation_keys;  // unless rotation_type is kXyzRotationKey
  // For kXyzRotationKey: the rotation key count field (1 in practice), an
  // axis-order value, and one float group of angles (radians) per axis.
  uint32_t xyz_count = 1;
  float xyz_order = 0;
  KeyGroup<float> xyz_rotations[3];
  KeyGroup<Vec3> translations;
  KeyGroup<float> scales;

  bool has_rotation() const {
    return rotation_type == kXyzRotationKey ? xyz_count != 0 : !rotation_keys.empty();
  }
  LX_NIF_BLOCK(NiKeyframeData);
};

class NiFloatData : public Block {
 public:
  KeyGroup<float> keys;
  LX_NIF_BLOCK(NiFloatData);
};

class NiPosData : public Block {
 public:
  KeyGroup<Vec3> keys;
  LX_NIF_BLOCK(NiPosData);
};

class NiColorData : public Block {
 public:
  KeyGroup<Color4> keys;
  LX_NIF_BLOCK(NiColorData);
};

// U offset, V offset, U tiling, V tiling.
class NiUVData : public Block {
 public:
  KeyGroup<float> groups[4];
  LX_NIF_BLOCK(NiUVData);
};

class NiVisData : public Block {
 public:
  struct VisKey {
    float time = 0;
    uint8_t visible = 1;
  };
  std::vector<VisKey> keys;
  LX_NIF_BLOCK(NiVisData);
};

class NiMorphData : public Block {
 public:
  struct Morph {
    uint32_t type = kLinearKey;  // stored even when there are no keys
    std::vector<Key<float>> keys;
    std::vector<Vec3> vectors;  // num_vertices of them
  };
  uint32_t num_vertices = 0;
  uint8_t relative_targets = 1;
  std::vector<Morph> morphs;
  LX_NIF_BLOCK(NiMorphData);
};

}  // namespace lx::nif
