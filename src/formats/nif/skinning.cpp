#include "formats/nif/skinning.h"

#include "formats/nif/blocks.h"
#include "formats/nif/stream.h"

namespace lx::nif {

static_assert(sizeof(SkinTransform) == 52, "SkinTransform must match its 52 bytes on disk");

template <class S>
void NiSkinInstance::fields(S& s) {
  s.ref(data);
  s.ptr(skeleton_root);
  s.ptrs(bones, u32_count);
}
LX_NIF_DEFINE(NiSkinInstance)

template <class S>
void NiSkinData::fields(S& s) {
  s.pod(transform);
  uint32_t num_bones = count_of<uint32_t>(bones);
  s.u32(num_bones);
  s.ref(partition);
  s.each(bones, num_bones, sizeof(SkinTransform) + sizeof(Bound) + 2, [&](Bone& b) {
    s.pod(b.transform);
    s.pod(b.bound);
    s.pods(b.weights, u16_count);
  });
}
LX_NIF_DEFINE(NiSkinData)

template <class S>
void NiSkinPartition::fields(S& s) {
  s.each(partitions, u32_count, 11, [&](Partition& p) {
    uint16_t num_triangles = count_of<uint16_t>(p.triangles);
    uint16_t num_bones = count_of<uint16_t>(p.bones);
    uint16_t num_strips = count_of<uint16_t>(p.strips);
    s.u16(p.num_vertices);
    s.u16(num_triangles);
    s.u16(num_bones);
    s.u16(num_strips);
    s.u16(p.num_weights_per_vertex);
    size_t per_vertex = size_t{p.num_vertices} * p.num_weights_per_vertex;
    s.pods(p.bones, num_bones);
    s.pods(p.vertex_map, p.num_vertices);
    s.pods(p.weights, per_vertex);
    s.pods(p.triangles, num_triangles);
    std::vector<uint16_t> lengths;
    if constexpr (!S::kReading)
      for (const auto& strip : p.strips) lengths.push_back(count_of<uint16_t>(strip));
    s.pods(lengths, num_strips);
    size_t i = 0;
    s.each(p.strips, num_strips, 0, [&](std::vector<uint16_t>& strip) { s.pods(strip, lengths[i++]); });
    s.u8(p.has_bone_indices);
    if (p.has_bone_indices) s.pods(p.bone_indices, per_vertex);
  });
}
LX_NIF_DEFINE(NiSkinPartition)

}  // namespace lx::nif
