// A renderer's view of a NIF: every drawable triangle shape with its
// vertex arrays, its model-space transform and the render state in force
// where it sits in the tree. Plain structs only; no rendering API.
//
// What is drawn follows OpenMW's Morrowind rules:
//  * the whole node tree from each footer root is walked; a root's own
//    transform is taken as identity unless the root is named "Bip01";
//  * hidden objects (flag 0x1) and RootCollisionNode subtrees are skipped;
//  * shapes named "shadow*" / "tri shadow*" are skipped, and "tri
//    editormarker*" too when the root carries an "MRK" string extra data;
//  * a NiSwitchNode shows only its active child; a NiLODNode only its
//    nearest level (the child whose range starts closest to 0);
//  * properties apply to the whole subtree below the object that lists
//    them; a property of the same type further down replaces it.
// Particle systems (NiParticles objects with an active particle controller)
// come with their render state, their frame and the particles alive at the
// time asked for (particle_sim.h). Lines and lights are not part of this view.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "formats/nif/math.h"
#include "formats/nif/particle_sim.h"
#include "formats/nif/types.h"

namespace lx::nif {

class File;
class NiPixelData;

struct TextureMap {
  bool present = false;
  // The external file name as stored ("tx_wood.tga", "textures\x.dds");
  // empty for an embedded image.
  std::string file;
  int32_t source_block = -1;  // the NiSourceTexture
  // The embedded image when the source has no file name: a pointer into
  // the File, valid while it lives.
  const NiPixelData* pixels = nullptr;
  int32_t pixels_block = -1;
  uint32_t clamp_mode = 3;   // TexDesc::kWrapWrap...
  uint32_t filter_mode = 2;  // TexDesc::kTrilinear...
  uint32_t uv_set = 0;
  bool wrap_s() const { return clamp_mode & 2; }
  bool wrap_t() const { return clamp_mode & 1; }
};

struct Texturing {
  enum Slot : size_t { kBase, kDark, kDetail, kGloss, kGlow, kBump, kDecal0, kDecal1, kDecal2, kDecal3, kSlots };
  bool present = false;
  uint32_t apply_mode = 2;  // modulate
  TextureMap maps[kSlots];
  float bump_luma_scale = 1, bump_luma_offset = 0;
  Mat22 bump_matrix;
  const TextureMap& base() const { return maps[kBase]; }
  const TextureMap& glow() const { return maps[kGlow]; }
};

struct MaterialState {
  bool present = false;
  Color3 ambient{1, 1, 1}, diffuse{1, 1, 1}, specular{0, 0, 0}, emissive{0, 0, 0};
  float glossiness = 0, alpha = 1;
};

struct AlphaState {
  bool present = false;
  uint16_t flags = 0;
  bool blend = false;
  uint16_t source_factor = 6, destination_factor = 7;  // NiAlphaProperty::Factor
  bool test = false;
  uint16_t test_function = 4;  // NiAlphaProperty::Test
  uint8_t threshold = 0;       // compare against threshold / 255
  bool no_sort = false;
};

struct VertexColorState {
  bool present = false;
  uint32_t vertex_mode = 2;    // 0 ignore, 1 emissive, 2 ambient + diffuse
  uint32_t lighting_mode = 1;  // 0 emissive only, 1 emissive + ambient + diffuse
};

struct ZBufferState {
  bool present = false;
  bool test = true, write = true;
  uint16_t function = 3;
};

struct ToggleState {
  bool present = false;
  bool enabled = false;
};

struct StencilState {
  bool present = false;
  bool enabled = false;
  uint32_t function = 0, reference = 0, mask = 0xFFFFFFFF;
  uint32_t fail_action = 0, z_fail_action = 0, pass_action = 0;
  uint32_t draw_mode = 0;  // 0 default, 1 CCW, 2 CW, 3 both
};

struct RenderState {
  Texturing texturing;
  MaterialState material;
  AlphaState alpha;
  VertexColorState vertex_color;
  ZBufferState zbuffer;
  ToggleState specular;
  ToggleState wireframe;
  StencilState stencil;
  bool dither = false, shade = false, fog = false;
  // Stencil draw mode 3 ("both") turns face culling off.
  bool two_sided() const { return stencil.present && stencil.draw_mode == 3; }
};

struct Shape {
  std::string name;
  std::string type;  // "NiTriShape" or "NiTriStrips"
  int32_t block = -1, data_block = -1;
  // Model space from the shape's own space: p_model = world.apply(p).
  Transform world;
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;          // empty or one per position
  std::vector<Color4> colors;         // empty or one per position
  std::vector<std::vector<TexCoord>> uv_sets;  // each one per position
  std::vector<uint32_t> indices;      // three per triangle, counter-clockwise front
  RenderState state;
  // The bind pose: the positions as stored, under the shape's own
  // transform (NiSkinData's skin-to-bone transforms are relative to them).
  // The file's own bones are often not at the bind pose: summing
  // bone · skin-to-bone over them, as OpenMW's RigGeometry does for an
  // animated actor, puts 52 of OAAB's 53 skinned models 5 to 175 units away.
  bool skinned = false;
  bool billboard = false;    // under a NiBillboardNode
  uint16_t billboard_mode = 0;  // (flags >> 5) & 3 of that node
  size_t triangle_count() const { return indices.size() / 3; }
};

// A NiParticles object: its particles are in its own space, `world` takes
// them to model space.
struct ParticleShape {
  std::string name;
  std::string type;  // "NiAutoNormalParticles", "NiRotatingParticles"
  int32_t block = -1, data_block = -1;
  Transform world;
  RenderState state;
  ParticleSystemDesc system;        // what simulate() needs, to run it at other times
  std::vector<Particle> particles;  // alive at build_model's time
};

struct Model {
  std::vector<Shape> shapes;
  std::vector<ParticleShape> particles;
  bool editor_markers_hidden = false;  // the root has "MRK"
  // Triangles dropped because they named a vertex that does not exist.
  size_t dropped_triangles = 0;
  size_t triangle_count() const;
};

// What one model view may hold. Nodes may share children, so a file of a
// few kilobytes can reach one shape through millions of paths, and each path
// is a copy of the shape's arrays (found by fuzzing: a 14 KB file asked for
// gigabytes). Real Morrowind models have at most a few hundred shapes and
// some tens of thousands of vertices (a megabyte or two of arrays).
inline constexpr size_t kMaxModelShapes = 1 << 16;
// Positions, normals, colours, UVs and indices, summed over the shapes.
inline constexpr size_t kMaxModelBytes = size_t{256} << 20;
// Particle systems (real models have a handful; each costs a simulation).
inline constexpr size_t kMaxModelParticleSystems = 64;

// The seed build_model simulates particle object `block` with: fixed per
// object, so that a model looks the same every time it is built.
uint64_t particle_seed(int32_t block);

// Throws FormatError when the tree is deeper than File::kMaxNodeDepth (a
// File read from bytes has been checked for that already), or when the view
// would hold more than the limits above. `time` is the seconds since the
// model appeared, for its particle systems; nothing else depends on it.
Model build_model(const File& file, float time = 0);

}  // namespace lx::nif
