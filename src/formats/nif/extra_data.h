// Extra data: a singly linked list hanging off NiObjectNET::extra_data.
// In 4.0.0.2 it has no name; each entry starts with the next link and a
// byte count (the size of what the subclass adds).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "formats/nif/block.h"

namespace lx::nif {

class NiExtraData : public Block {
 public:
  Ref<NiExtraData> next;
  uint32_t num_bytes = 0;
  LX_NIF_ABSTRACT(NiExtraData);
};

// The generic type, and two Morrowind-specific ones with no known fields:
// their payload is num_bytes opaque bytes (OpenMW reads NiExtraData so).
class NiBinaryExtraData : public NiExtraData {
 public:
  std::vector<uint8_t> payload;
  LX_NIF_ABSTRACT(NiBinaryExtraData);
};
class NiGenericExtraData : public NiBinaryExtraData {
 public:
  static constexpr std::string_view kTypeName = "NiExtraData";
  std::string_view type() const override { return kTypeName; }
  void read(NifIn& in) override;
  void write(NifOut& out) const override;
  void check_links(LinkCheck& check) override;
};
class BrickNiExtraData : public NiBinaryExtraData {
 public:
  LX_NIF_BLOCK_SAME(BrickNiExtraData)
};
class TES3ObjectExtraData : public NiBinaryExtraData {
 public:
  LX_NIF_BLOCK_SAME(TES3ObjectExtraData)
};

// "MRK" (editor markers hidden), "NC..." (no collision), "RCN", "BONE"...
class NiStringExtraData : public NiExtraData {
 public:
  std::string value;
  LX_NIF_BLOCK(NiStringExtraData);
};

// Animation text keys ("Idle: Start").
class NiTextKeyExtraData : public NiExtraData {
 public:
  struct TextKey {
    float time = 0;
    std::string text;
  };
  std::vector<TextKey> keys;
  LX_NIF_BLOCK(NiTextKeyExtraData);
};

class NiVertWeightsExtraData : public NiExtraData {
 public:
  std::vector<float> weights;
  LX_NIF_BLOCK(NiVertWeightsExtraData);
};

}  // namespace lx::nif
