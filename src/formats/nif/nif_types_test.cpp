// The block registry: every type of FORMATS.md §3.5 (OpenMW's 4.0.0.2
// list) is known, and every known type writes and reads back symmetrically.
#include <gtest/gtest.h>

#include <algorithm>

#include "formats/nif/blocks.h"
#include "formats/nif/file.h"

namespace lx::nif {
namespace {

TEST(NifTypes, MorrowindBlockTypesAreKnown) {
  const char* types[] = {
      "NiNode", "AvoidNode", "NiBillboardNode", "NiBSAnimationNode", "NiBSParticleNode", "NiCollisionSwitch",
      "NiSortAdjustNode", "RootCollisionNode", "NiSwitchNode", "NiFltAnimationNode", "NiLODNode",
      "NiSequenceStreamHelper", "NiCamera", "NiAlphaAccumulator", "NiClusterAccumulator", "NiAlphaController",
      "NiBSPArrayController", "NiFlipController", "NiGeomMorpherController", "NiKeyframeController",
      "NiLookAtController", "NiLightColorController", "NiMaterialColorController", "NiPathController",
      "NiRollController", "NiUVController", "NiVisController", "NiParticleSystemController", "NiColorData",
      "NiFloatData", "NiKeyframeData", "NiMorphData", "NiPalette", "NiPixelData", "NiPosData", "NiSourceTexture",
      "NiUVData", "NiVisData", "NiAmbientLight", "NiDirectionalLight", "NiPointLight", "NiSpotLight",
      "NiTextureEffect", "NiExtraData", "NiStringExtraData", "NiTextKeyExtraData", "NiVertWeightsExtraData",
      "NiLines", "NiLinesData", "NiSkinData", "NiSkinInstance", "NiSkinPartition", "NiTriShape", "NiTriShapeData",
      "NiTriStrips", "NiTriStripsData", "NiAutoNormalParticles", "NiAutoNormalParticlesData", "NiParticles",
      "NiParticlesData", "NiRotatingParticles", "NiRotatingParticlesData", "NiGravity", "NiParticleBomb",
      "NiParticleColorModifier", "NiParticleGrowFade", "NiParticleRotation", "NiPlanarCollider",
      "NiSphericalCollider", "NiAlphaProperty", "NiDitherProperty", "NiFogProperty", "NiMaterialProperty",
      "NiShadeProperty", "NiSpecularProperty", "NiStencilProperty", "NiTexturingProperty", "NiVertexColorProperty",
      "NiWireframeProperty", "NiZBufferProperty",
      // rarer ones (tes3's list)
      "BrickNiExtraData", "BSMirroredNode", "NiBSPNode", "NiTriShapeDynamicData", "TES3ObjectExtraData"};
  for (const char* t : types) {
    auto b = make_block(t);
    ASSERT_NE(b, nullptr) << t;
    EXPECT_EQ(b->type(), t);
  }
  EXPECT_EQ(make_block("NiTriShapeX"), nullptr);
  EXPECT_EQ(make_block(""), nullptr);
}

TEST(NifTypes, EveryKnownTypeWritesAndReadsBack) {
  auto names = known_block_types();
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  for (std::string_view name : names) {
    SCOPED_TRACE(std::string(name));
    File f;
    f.blocks.push_back(make_block(name));
    f.roots = {0};
    std::vector<uint8_t> bytes = f.write();
    File back = File::read(bytes);
    ASSERT_EQ(back.size(), 1u);
    EXPECT_EQ(back.blocks[0]->type(), name);
    EXPECT_EQ(back.spans[0].end, bytes.size() - 8);  // then the footer: 1 root
    EXPECT_EQ(back.write(), bytes);
  }
}

}  // namespace
}  // namespace lx::nif
