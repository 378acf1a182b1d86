// A scene to glTF 2.0 (.glb, or .gltf with a .bin and PNG files beside it),
// through tinygltf. Like the renderers, this layer sees the scene only: the
// application passes in the texture decoder and the PNG encoder, and a
// function that turns the scene's names into UTF-8.
//
//   gltf::ExportOptions o;
//   o.decode = tes3::texture_decoder();
//   o.encode_png = tes3::png_encoder();
//   gltf::ExportReport r = gltf::write_gltf(scene, "hall.glb", o);
//
// What the file holds (docs/EXPORT.md says it for users):
//  * one glTF mesh per distinct set of (mesh, material) parts, shared by
//    every node that places it; one node per scene::Object (a reference),
//    named by it, its tags in the node's extras;
//  * Morrowind's Z-up game units as glTF's Y-up metres: (x, y, z) ->
//    (x, z, -y) / units_per_metre, in each node's transform (vertices keep
//    their units, so a mesh shared by many nodes is written once);
//  * materials as metallic-roughness (metallic 0, roughness 1), base colour
//    texture and vertex colours, MASK or BLEND, double-sided, emissive (glow
//    maps, emissive colour), KHR_materials_unlit for unlit materials; dark,
//    detail, gloss, bump and decal maps are dropped with a warning;
//  * point lights through KHR_lights_punctual (see light_intensity below);
//  * the camera the scene carries (the caller's framing), as a glTF camera.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "scene/scene.h"
#include "scene/texture_data.h"

namespace lx::gltf {

// OpenMW's Constants::UnitsPerMeter (components/misc/constants.hpp): 21.33
// units a foot.
constexpr float kUnitsPerMetre = 69.99125f;

// RGBA8 rows, top first, to the bytes of a PNG file.
using PngEncoder = std::function<std::vector<uint8_t>(uint32_t width, uint32_t height, const std::vector<uint8_t>& rgba)>;

struct ExportOptions {
  scene::TextureDecoder decode;  // null: no textures are written
  PngEncoder encode_png;         // null: no textures are written
  // Scene names (IDs, paths) are bytes in the data's code page; this turns
  // them into UTF-8, which JSON needs. Null: bytes above 0x7F are taken as
  // Latin-1.
  std::function<std::string(std::string_view)> to_utf8;
  float units_per_metre = kUnitsPerMetre;
  float aspect = 16.0f / 9.0f;  // of the camera
  bool camera = true;           // write scene.camera
  std::string generator = "lxengine";
  // Written into the asset's extras as they are (say, what was exported).
  std::map<std::string, std::string> asset_extras;
};

struct ExportReport {
  size_t nodes = 0, meshes = 0, primitives = 0, materials = 0, textures = 0, lights = 0;
  size_t instances = 0, triangles = 0;  // scene instances written, and their triangles
  uint64_t bytes = 0;                   // every file written, together
  std::vector<std::filesystem::path> files;
  std::vector<std::string> warnings;             // what was dropped, and why (UTF-8)
  std::map<std::string, size_t> missing_textures;  // texture -> materials that use it
};

// KHR_lights_punctual intensity (candela) for a light of `radius` game
// units: with this, the extension's inverse-square falloff I / d^2 (d in
// metres) equals lxengine's physical attenuation (R / 3d)^2 (scene/lighting.h)
// at every distance, and its recommended window at `range` =
// influence_radius(Physical) is the same window too.
double light_intensity(float radius, float units_per_metre = kUnitsPerMetre);

// Writes `path` (.glb or .gltf by its extension) and, for .gltf, PATH.bin
// and the textures in STEM_textures/ beside it. Textures are decoded one at
// a time and only their PNG bytes are kept. Throws lx::Error when the file
// cannot be written.
ExportReport write_gltf(const scene::Scene& scene, const std::filesystem::path& path, const ExportOptions& options);

}  // namespace lx::gltf
