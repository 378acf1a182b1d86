// Dynamic effects: lights and projected-texture effects. A NiNode lists the
// effects that light its subtree; they are rare in Morrowind models (the
// game lights meshes from LIGH records instead).
#pragma once

#include <cstdint>
#include <vector>

#include "formats/nif/nodes.h"

namespace lx::nif {

class NiSourceTexture;

class NiDynamicEffect : public NiAVObject {
 public:
  // Raw pointers the exporter's process had; meaningless in a file.
  std::vector<uint32_t> affected_nodes;
  LX_NIF_ABSTRACT(NiDynamicEffect);
};

class NiLight : public NiDynamicEffect {
 public:
  float dimmer = 1;
  Color3 ambient, diffuse{1, 1, 1}, specular;
  LX_NIF_ABSTRACT(NiLight);
};

class NiAmbientLight : public NiLight {
 public:
  LX_NIF_BLOCK_SAME(NiAmbientLight)
};
class NiDirectionalLight : public NiLight {
 public:
  LX_NIF_BLOCK_SAME(NiDirectionalLight)
};

class NiPointLight : public NiLight {
 public:
  float constant_attenuation = 1, linear_attenuation = 0, quadratic_attenuation = 0;
  LX_NIF_BLOCK(NiPointLight);
};

class NiSpotLight : public NiPointLight {
 public:
  float outer_spot_angle = 0, exponent = 1;
  LX_NIF_BLOCK(NiSpotLight);
};

class NiTextureEffect : public NiDynamicEffect {
 public:
  Mat33 projection_matrix;
  Vec3 projection_translation;
  uint32_t filter_mode = 2;
  uint32_t clamp_mode = 3;
  uint32_t texture_type = 0;
  uint32_t coordinate_generation = 0;
  Ref<NiSourceTexture> source;
  uint8_t enable_plane = 0;
  Plane plane;
  int16_t ps2_l = 0, ps2_k = -75;
  uint16_t unknown = 0;
  LX_NIF_BLOCK(NiTextureEffect);
};

}  // namespace lx::nif
