#include "formats/nif/keyframes.h"

#include <string_view>

#include "formats/nif/blocks.h"
#include "formats/nif/stream.h"

namespace lx::nif {

namespace {

template <class T>
constexpr std::string_view value_name() {
  if constexpr (std::is_same_v<T, float>) return "float";
  if constexpr (std::is_same_v<T, Vec3>) return "vector";
  if constexpr (std::is_same_v<T, Color4>) return "colour";
  return "value";
}

// The bytes one key of `type` takes; unknown types stop the file.
template <class T>
size_t key_bytes(uint32_t type) {
  switch (type) {
    case kLinearKey:
    case kConstantKey:
      return 4 + sizeof(T);
    case kQuadraticKey:
      return 4 + 3 * sizeof(T);
    case kTcbKey:
      return 4 + sizeof(T) + sizeof(TCB);
    default:
      throw FormatError(fmt::format("key type {} is not valid for {} keys", type, value_name<T>()));
  }
}

template <class S, class T>
void key_fields(S& s, Key<T>& k, uint32_t type) {
  s.f32(k.time);
  s.pod(k.value);
  if (type == kQuadraticKey) {
    s.pod(k.in_tangent);
    s.pod(k.out_tangent);
  } else if (type == kTcbKey) {
    s.pod(k.tcb);
  }
}

template <class S, class T>
void keys(S& s, std::vector<Key<T>>& v, size_t n, uint32_t type) {
  size_t bytes = n ? key_bytes<T>(type) : 0;
  s.each(v, n, bytes, [&](Key<T>& k) { key_fields(s, k, type); });
}

// u32 count; the key type only when there are keys; the keys.
template <class S, class T>
void key_group(S& s, KeyGroup<T>& g) {
  uint32_t n = count_of<uint32_t>(g.keys);
  s.u32(n);
  if (n == 0) {
    if constexpr (S::kReading) g.keys.clear();
    return;
  }
  s.u32(g.type);
  keys(s, g.keys, n, g.type);
}

}  // namespace

template <class S>
void NiKeyframeData::fields(S& s) {
  uint32_t n = rotation_type == kXyzRotationKey ? xyz_count : count_of<uint32_t>(rotation_keys);
  s.u32(n);
  if (n != 0) {
    s.u32(rotation_type);
    if (rotation_type == kXyzRotationKey) {
      if constexpr (S::kReading) xyz_count = n;
      s.f32(xyz_order);
      for (auto& g : xyz_rotations) key_group(s, g);
    } else {
      size_t bytes = 4 + sizeof(Quat);
      if (rotation_type == kTcbKey)
        bytes += sizeof(TCB);
      else if (rotation_type != kLinearKey && rotation_type != kQuadraticKey && rotation_type != kConstantKey)
        throw FormatError(fmt::format("key type {} is not valid for rotation keys", rotation_type));
      s.each(rotation_keys, n, bytes, [&](QuatKey& k) {
        s.f32(k.time);
        s.pod(k.value);
        if (rotation_type == kTcbKey) s.pod(k.tcb);
      });
    }
  }
  key_group(s, translations);
  key_group(s, scales);
}
LX_NIF_DEFINE(NiKeyframeData)

template <class S>
void NiFloatData::fields(S& s) {
  key_group(s, keys);
}
LX_NIF_DEFINE(NiFloatData)

template <class S>
void NiPosData::fields(S& s) {
  key_group(s, keys);
}
LX_NIF_DEFINE(NiPosData)

template <class S>
void NiColorData::fields(S& s) {
  key_group(s, keys);
}
LX_NIF_DEFINE(NiColorData)

template <class S>
void NiUVData::fields(S& s) {
  for (auto& g : groups) key_group(s, g);
}
LX_NIF_DEFINE(NiUVData)

template <class S>
void NiVisData::fields(S& s) {
  s.each(keys, u32_count, 5, [&](VisKey& k) {
    s.f32(k.time);
    s.u8(k.visible);
  });
}
LX_NIF_DEFINE(NiVisData)

template <class S>
void NiMorphData::fields(S& s) {
  uint32_t n = count_of<uint32_t>(morphs);
  s.u32(n);
  s.u32(num_vertices);
  s.u8(relative_targets);
  s.each(morphs, n, 8, [&](Morph& m) {
    uint32_t k = count_of<uint32_t>(m.keys);
    s.u32(k);
    s.u32(m.type);
    keys(s, m.keys, k, m.type);
    s.pods(m.vectors, num_vertices);
  });
}
LX_NIF_DEFINE(NiMorphData)

}  // namespace lx::nif
