// The block types this reader knows: OpenMW's 4.0.0.2 list, the rarer ones
// found in Morrowind-era files (greatness7/tes3's list), and their bases.
#include <algorithm>
#include <array>

#include "formats/nif/blocks.h"
#include "formats/nif/file.h"

namespace lx::nif {

namespace {

struct Entry {
  std::string_view name;
  std::unique_ptr<Block> (*make)();
};

template <class T>
std::unique_ptr<Block> make() {
  return std::make_unique<T>();
}

#define LX_NIF_TYPE(T) Entry{T::kTypeName, &make<T>}

constexpr auto kTypes = [] {
  std::array types{
      // nodes
      LX_NIF_TYPE(NiNode), LX_NIF_TYPE(AvoidNode), LX_NIF_TYPE(NiBillboardNode), LX_NIF_TYPE(NiBSAnimationNode),
      LX_NIF_TYPE(NiBSParticleNode), LX_NIF_TYPE(NiCollisionSwitch), LX_NIF_TYPE(RootCollisionNode),
      LX_NIF_TYPE(BSMirroredNode), LX_NIF_TYPE(NiBSAnimationManager), LX_NIF_TYPE(NiSwitchNode),
      LX_NIF_TYPE(NiFltAnimationNode), LX_NIF_TYPE(NiLODNode), LX_NIF_TYPE(NiSortAdjustNode), LX_NIF_TYPE(NiBSPNode),
      LX_NIF_TYPE(NiCamera), LX_NIF_TYPE(NiSequenceStreamHelper),
      // accumulators
      LX_NIF_TYPE(NiAlphaAccumulator), LX_NIF_TYPE(NiClusterAccumulator),
      // geometry
      LX_NIF_TYPE(NiTriShape), LX_NIF_TYPE(NiTriStrips), LX_NIF_TYPE(NiLines), LX_NIF_TYPE(NiTriShapeData),
      LX_NIF_TYPE(NiTriShapeDynamicData), LX_NIF_TYPE(NiTriStripsData), LX_NIF_TYPE(NiLinesData),
      LX_NIF_TYPE(NiScreenPolygon),
      // properties and textures
      LX_NIF_TYPE(NiAlphaProperty), LX_NIF_TYPE(NiMaterialProperty), LX_NIF_TYPE(NiVertexColorProperty),
      LX_NIF_TYPE(NiZBufferProperty), LX_NIF_TYPE(NiSpecularProperty), LX_NIF_TYPE(NiWireframeProperty),
      LX_NIF_TYPE(NiDitherProperty), LX_NIF_TYPE(NiShadeProperty), LX_NIF_TYPE(NiStencilProperty),
      LX_NIF_TYPE(NiFogProperty), LX_NIF_TYPE(NiTexturingProperty), LX_NIF_TYPE(NiSourceTexture),
      LX_NIF_TYPE(NiPixelData), LX_NIF_TYPE(NiPalette), LX_NIF_TYPE(NiBltSource), LX_NIF_TYPE(NiDX8Renderer),
      // effects
      LX_NIF_TYPE(NiAmbientLight), LX_NIF_TYPE(NiDirectionalLight), LX_NIF_TYPE(NiPointLight),
      LX_NIF_TYPE(NiSpotLight), LX_NIF_TYPE(NiTextureEffect),
      // controllers
      LX_NIF_TYPE(NiKeyframeController), LX_NIF_TYPE(NiAlphaController), LX_NIF_TYPE(NiRollController),
      LX_NIF_TYPE(NiLightColorController), LX_NIF_TYPE(NiMaterialColorController), LX_NIF_TYPE(NiVisController),
      LX_NIF_TYPE(NiUVController), LX_NIF_TYPE(NiFlipController), LX_NIF_TYPE(NiGeomMorpherController),
      LX_NIF_TYPE(NiLookAtController), LX_NIF_TYPE(NiPathController), LX_NIF_TYPE(NiKeyframeManager),
      // key data
      LX_NIF_TYPE(NiKeyframeData), LX_NIF_TYPE(NiFloatData), LX_NIF_TYPE(NiPosData), LX_NIF_TYPE(NiColorData),
      LX_NIF_TYPE(NiUVData), LX_NIF_TYPE(NiVisData), LX_NIF_TYPE(NiMorphData),
      // particles
      LX_NIF_TYPE(NiParticles), LX_NIF_TYPE(NiAutoNormalParticles), LX_NIF_TYPE(NiRotatingParticles),
      LX_NIF_TYPE(NiParticlesData), LX_NIF_TYPE(NiAutoNormalParticlesData), LX_NIF_TYPE(NiRotatingParticlesData),
      LX_NIF_TYPE(NiParticleSystemController), LX_NIF_TYPE(NiBSPArrayController), LX_NIF_TYPE(NiEmitterModifier),
      LX_NIF_TYPE(NiGravity), LX_NIF_TYPE(NiParticleBomb), LX_NIF_TYPE(NiParticleColorModifier),
      LX_NIF_TYPE(NiParticleGrowFade), LX_NIF_TYPE(NiParticleRotation), LX_NIF_TYPE(NiPlanarCollider),
      LX_NIF_TYPE(NiSphericalCollider),
      // extra data
      LX_NIF_TYPE(NiGenericExtraData), LX_NIF_TYPE(BrickNiExtraData), LX_NIF_TYPE(TES3ObjectExtraData),
      LX_NIF_TYPE(NiStringExtraData), LX_NIF_TYPE(NiTextKeyExtraData), LX_NIF_TYPE(NiVertWeightsExtraData),
      // skinning
      LX_NIF_TYPE(NiSkinInstance), LX_NIF_TYPE(NiSkinData), LX_NIF_TYPE(NiSkinPartition),
  };
  std::sort(types.begin(), types.end(), [](const Entry& a, const Entry& b) { return a.name < b.name; });
  return types;
}();

}  // namespace

std::unique_ptr<Block> make_block(std::string_view type) {
  auto it = std::lower_bound(kTypes.begin(), kTypes.end(), type,
                             [](const Entry& e, std::string_view name) { return e.name < name; });
  if (it == kTypes.end() || it->name != type) return nullptr;
  return it->make();
}

std::vector<std::string_view> known_block_types() {
  std::vector<std::string_view> out;
  for (const Entry& e : kTypes) out.push_back(e.name);
  return out;
}

}  // namespace lx::nif
