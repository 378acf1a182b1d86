// The state of one export, shared by export.cpp (nodes, meshes, lights,
// camera, files) and materials.cpp (materials, textures, images). Internal
// to the gltf layer.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include <tiny_gltf.h>

#include "gltf/export.h"

namespace lx::gltf {

struct Builder {
  const scene::Scene& scene;
  const ExportOptions& options;
  ExportReport& report;
  bool binary = true;               // .glb: images in the buffer; .gltf: PNG files beside
  std::filesystem::path image_dir;  // .gltf: where the PNG files go
  std::string image_uri_prefix;     // .gltf: image_dir relative to the file, with a slash

  tinygltf::Model model;
  std::map<int, int> materials;  // scene material -> glTF material
  std::map<int, int> textures;   // scene texture -> glTF texture, -1 when it could not be had
  std::map<std::tuple<bool, bool, bool, bool>, int> samplers;
  std::map<std::pair<int, int>, int> gltf_textures;  // (image, sampler) -> glTF texture
  std::map<std::string, size_t> image_names;  // file names used so far
  std::map<std::string, size_t> dropped_maps;  // "dark map" -> materials that had one
  size_t approximated_tests = 0;               // alpha tests MASK cannot say

  Builder(const scene::Scene& s, const ExportOptions& o, ExportReport& r);

  std::string utf8(std::string_view bytes) const;
  // Appends bytes to the one buffer (4-byte aligned) and returns the view.
  int add_view(const void* data, size_t bytes, int target);

  // materials.cpp
  int material(int scene_material);           // -1 for none
  int texture(const scene::TextureBinding& b);  // -1 when it could not be had
  void finish_materials();                    // the warnings for dropped maps
};

}  // namespace lx::gltf
