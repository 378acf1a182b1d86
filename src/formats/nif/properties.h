// Render-state properties attached to NiAVObjects. Each starts with
// NiObjectNET and a u16 of flags whose meaning is the subclass's own.
// NiTexturingProperty lives with the textures (textures.h).
#pragma once

#include <cstdint>

#include "formats/nif/nodes.h"

namespace lx::nif {

class NiProperty : public NiObjectNET {
 public:
  uint16_t flags = 0;
  LX_NIF_ABSTRACT(NiProperty);
};

// flags: 0x1 blend; bits 1-4 source factor, 5-8 destination factor; 0x200
// alpha test; bits 10-12 test function; 0x2000 no sorting.
class NiAlphaProperty : public NiProperty {
 public:
  enum : uint16_t { kBlend = 0x1, kTest = 0x200, kNoSort = 0x2000 };
  enum Factor : uint16_t {
    kOne = 0, kZero = 1, kSrcColor = 2, kInvSrcColor = 3, kDstColor = 4, kInvDstColor = 5,
    kSrcAlpha = 6, kInvSrcAlpha = 7, kDstAlpha = 8, kInvDstAlpha = 9, kSrcAlphaSaturate = 10
  };
  enum Test : uint16_t { kAlways = 0, kLess = 1, kEqual = 2, kLessEqual = 3, kGreater = 4, kNotEqual = 5, kGreaterEqual = 6, kNever = 7 };
  uint8_t threshold = 0;

  bool blend() const { return flags & kBlend; }
  uint16_t source_factor() const { return (flags >> 1) & 0xF; }
  uint16_t destination_factor() const { return (flags >> 5) & 0xF; }
  bool test() const { return flags & kTest; }
  uint16_t test_function() const { return (flags >> 10) & 0x7; }
  bool no_sort() const { return flags & kNoSort; }
  static uint16_t make_flags(bool blend, uint16_t src, uint16_t dst, bool test, uint16_t func, bool no_sort) {
    return static_cast<uint16_t>((blend ? kBlend : 0) | ((src & 0xF) << 1) | ((dst & 0xF) << 5) | (test ? kTest : 0) |
                                 ((func & 0x7) << 10) | (no_sort ? kNoSort : 0));
  }
  LX_NIF_BLOCK(NiAlphaProperty);
};

class NiMaterialProperty : public NiProperty {
 public:
  Color3 ambient{1, 1, 1}, diffuse{1, 1, 1}, specular{0, 0, 0}, emissive{0, 0, 0};
  float glossiness = 10;
  float alpha = 1;
  LX_NIF_BLOCK(NiMaterialProperty);
};

class NiVertexColorProperty : public NiProperty {
 public:
  enum : uint32_t { kIgnore = 0, kEmissive = 1, kAmbientDiffuse = 2 };  // vertex_mode
  enum : uint32_t { kLightEmissive = 0, kLightEmissiveAmbientDiffuse = 1 };  // lighting_mode
  uint32_t vertex_mode = kAmbientDiffuse;
  uint32_t lighting_mode = kLightEmissiveAmbientDiffuse;
  LX_NIF_BLOCK(NiVertexColorProperty);
};

// flags: 0x1 depth test, 0x2 depth write, bits 2-5 function.
class NiZBufferProperty : public NiProperty {
 public:
  bool depth_test() const { return flags & 0x1; }
  bool depth_write() const { return flags & 0x2; }
  uint16_t depth_function() const { return (flags >> 2) & 0xF; }
  LX_NIF_BLOCK_SAME(NiZBufferProperty)
};
// flags: 0x1 specular on.
class NiSpecularProperty : public NiProperty {
 public:
  LX_NIF_BLOCK_SAME(NiSpecularProperty)
};
// flags: 0x1 wireframe.
class NiWireframeProperty : public NiProperty {
 public:
  LX_NIF_BLOCK_SAME(NiWireframeProperty)
};
class NiDitherProperty : public NiProperty {
 public:
  LX_NIF_BLOCK_SAME(NiDitherProperty)
};
class NiShadeProperty : public NiProperty {
 public:
  LX_NIF_BLOCK_SAME(NiShadeProperty)
};

class NiStencilProperty : public NiProperty {
 public:
  enum : uint32_t { kDrawDefault = 0, kDrawCCW = 1, kDrawCW = 2, kDrawBoth = 3 };
  uint8_t enabled = 0;
  uint32_t function = 0, reference = 0, mask = 0xFFFFFFFF;
  uint32_t fail_action = 0, z_fail_action = 0, pass_action = 0;
  uint32_t draw_mode = kDrawDefault;
  LX_NIF_BLOCK(NiStencilProperty);
};

class NiFogProperty : public NiProperty {
 public:
  float depth = 1;
  Color3 color;
  LX_NIF_BLOCK(NiFogProperty);
};

}  // namespace lx::nif
