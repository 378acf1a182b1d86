// Time controllers: animation attached to an object through its controller
// chain (NiObjectNET::controller, then NiTimeController::next). Their key
// data blocks live in keyframes.h.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "formats/nif/nodes.h"

namespace lx::nif {

class NiKeyframeData;
class NiFloatData;
class NiPosData;
class NiVisData;
class NiUVData;
class NiMorphData;
class NiSourceTexture;

class NiTimeController : public Block {
 public:
  // flags: 0x1 anim type, bits 1-2 cycle (0 loop, 1 reverse, 2 clamp), 0x8 active.
  Ref<NiTimeController> next;
  uint16_t flags = 0x8;
  float frequency = 1, phase = 0, start_time = 0, stop_time = 0;
  Ptr<NiObjectNET> target;
  LX_NIF_ABSTRACT(NiTimeController);
};

class NiKeyframeController : public NiTimeController {
 public:
  Ref<NiKeyframeData> data;
  LX_NIF_BLOCK(NiKeyframeController);
};

class NiAlphaController : public NiTimeController {
 public:
  Ref<NiFloatData> data;
  LX_NIF_BLOCK(NiAlphaController);
};

class NiRollController : public NiTimeController {
 public:
  Ref<NiFloatData> data;
  LX_NIF_BLOCK(NiRollController);
};

class NiLightColorController : public NiTimeController {
 public:
  Ref<NiPosData> data;
  LX_NIF_BLOCK(NiLightColorController);
};

// The colour animated is (flags >> 4) & 3: ambient, diffuse, specular, emissive.
class NiMaterialColorController : public NiTimeController {
 public:
  Ref<NiPosData> data;
  LX_NIF_BLOCK(NiMaterialColorController);
};

class NiVisController : public NiTimeController {
 public:
  Ref<NiVisData> data;
  LX_NIF_BLOCK(NiVisController);
};

class NiUVController : public NiTimeController {
 public:
  uint16_t uv_set = 0;
  Ref<NiUVData> data;
  LX_NIF_BLOCK(NiUVController);
};

// Flip-book texture animation of one NiTexturingProperty slot.
class NiFlipController : public NiTimeController {
 public:
  uint32_t texture_slot = 0;
  float accum_time = 0, delta = 0;
  std::vector<Ref<NiSourceTexture>> sources;
  LX_NIF_BLOCK(NiFlipController);
};

class NiGeomMorpherController : public NiTimeController {
 public:
  Ref<NiMorphData> data;
  uint8_t always_update = 0;
  LX_NIF_BLOCK(NiGeomMorpherController);
};

class NiLookAtController : public NiTimeController {
 public:
  Ptr<NiNode> look_at;
  LX_NIF_BLOCK(NiLookAtController);
};

class NiPathController : public NiTimeController {
 public:
  int32_t bank_direction = 0;
  float max_bank_angle = 0, smoothing = 0;
  int16_t follow_axis = 0;
  Ref<NiPosData> path_data;
  Ref<NiFloatData> percent_data;
  LX_NIF_BLOCK(NiPathController);
};

// Named animation sequences; each names its controllers by block index.
class NiKeyframeManager : public NiTimeController {
 public:
  struct Sequence {
    std::string name;
    uint8_t has_external = 0;
    std::string file_name;           // has_external
    int32_t internal[2] = {0, 0};    // !has_external
    struct Entry {
      std::string name;
      int32_t controller = -1;
    };
    std::vector<Entry> entries;
  };
  std::vector<Sequence> sequences;
  LX_NIF_BLOCK(NiKeyframeManager);
};

}  // namespace lx::nif
