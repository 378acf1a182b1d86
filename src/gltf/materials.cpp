// Scene materials as glTF metallic-roughness materials, and their textures
// as PNG images: in the .glb's buffer, or as files beside a .gltf.
#include <algorithm>
#include <cctype>
#include <exception>
#include <fstream>

#include <fmt/format.h>

#include "core/error.h"
#include "gltf/builder.h"

namespace lx::gltf {
namespace {

constexpr int kRepeat = 10497, kClamp = 33071;
constexpr int kNearest = 9728, kLinear = 9729, kLinearMipmapLinear = 9987, kNearestMipmapNearest = 9984;

// A file name that is safe anywhere: the texture's path below textures\,
// separators and odd bytes as '_', with .png.
std::string image_file_name(std::string_view path) {
  std::string p(path);
  std::transform(p.begin(), p.end(), p.begin(), [](unsigned char c) { return std::tolower(c); });
  if (p.rfind("textures\\", 0) == 0 || p.rfind("textures/", 0) == 0) p = p.substr(9);
  if (auto dot = p.rfind('.'); dot != std::string::npos && dot > 0) p.resize(dot);
  for (char& c : p)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
  if (p.empty()) p = "texture";
  return p;
}

const char* slot_name(scene::TextureSlot s) {
  switch (s) {
    case scene::TextureSlot::Dark: return "dark map";
    case scene::TextureSlot::Detail: return "detail map";
    case scene::TextureSlot::Gloss: return "gloss map";
    case scene::TextureSlot::Bump: return "bump map";
    default: return "decal map";
  }
}

double clamp01(float v) { return std::clamp(static_cast<double>(v), 0.0, 1.0); }

}  // namespace

int Builder::texture(const scene::TextureBinding& b) {
  if (b.texture < 0 || b.texture >= static_cast<int>(scene.textures.size())) return -1;
  int image = -1;
  if (auto it = textures.find(b.texture); it != textures.end()) {
    image = it->second;
  } else {
    const scene::TextureHandle& h = scene.textures[b.texture];
    if (options.decode && options.encode_png) {
      try {
        // One texture decoded at a time: only the PNG bytes outlive this block.
        std::vector<uint8_t> png;
        {
          scene::TextureData d = options.decode(h, false);
          if (d.levels.empty() || d.format != scene::PixelFormat::RGBA8)
            throw Error(fmt::format("{}: decoder gave no RGBA8 image", h.name));
          const scene::TextureLevel& top = d.levels.front();
          png = options.encode_png(top.width, top.height, top.bytes);
        }
        tinygltf::Image img;
        std::string name = image_file_name(h.name);
        if (size_t n = image_names[name]++; n > 0) name += fmt::format("_{}", n);
        img.name = name;
        img.mimeType = "image/png";
        if (binary) {
          img.bufferView = add_view(png.data(), png.size(), 0);
        } else {
          std::filesystem::create_directories(image_dir);
          std::filesystem::path file = image_dir / (name + ".png");
          std::ofstream out(file, std::ios::binary);
          out.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
          if (!out) throw Error(fmt::format("{}: cannot write", file.string()));
          report.files.push_back(file);
          img.uri = image_uri_prefix + name + ".png";
        }
        image = static_cast<int>(model.images.size());
        model.images.push_back(std::move(img));
      } catch (const std::exception& e) {
        report.warnings.push_back(utf8(e.what()));
      }
    }
    if (image < 0) ++report.missing_textures[utf8(h.name)];
    textures[b.texture] = image;
  }
  if (image < 0) return -1;

  auto key = std::make_tuple(b.wrap_s, b.wrap_t, b.mipmaps, b.linear);
  auto [sit, fresh] = samplers.try_emplace(key, static_cast<int>(model.samplers.size()));
  if (fresh) {
    tinygltf::Sampler s;
    s.wrapS = b.wrap_s ? kRepeat : kClamp;
    s.wrapT = b.wrap_t ? kRepeat : kClamp;
    s.magFilter = b.linear ? kLinear : kNearest;
    s.minFilter = b.mipmaps ? (b.linear ? kLinearMipmapLinear : kNearestMipmapNearest) : (b.linear ? kLinear : kNearest);
    model.samplers.push_back(s);
  }
  // One glTF texture per (image, sampler) pair.
  auto [tit, added] = gltf_textures.try_emplace({image, sit->second}, static_cast<int>(model.textures.size()));
  if (added) {
    tinygltf::Texture t;
    t.source = image;
    t.sampler = sit->second;
    model.textures.push_back(t);
  }
  return tit->second;
}

int Builder::material(int index) {
  if (index < 0 || index >= static_cast<int>(scene.materials.size())) return -1;
  if (auto it = materials.find(index); it != materials.end()) return it->second;
  const scene::Material& m = scene.materials[index];
  tinygltf::Material g;
  g.name = utf8(m.name);
  g.pbrMetallicRoughness.baseColorFactor = {clamp01(m.diffuse.r), clamp01(m.diffuse.g), clamp01(m.diffuse.b),
                                            clamp01(m.alpha)};
  // Morrowind's surfaces are Lambertian with an optional Phong highlight
  // that no content relies on: a rough dielectric.
  g.pbrMetallicRoughness.metallicFactor = 0.0;
  g.pbrMetallicRoughness.roughnessFactor = 1.0;
  if (int t = texture(m.slot(scene::TextureSlot::Base)); t >= 0) {
    g.pbrMetallicRoughness.baseColorTexture.index = t;
    g.pbrMetallicRoughness.baseColorTexture.texCoord = m.slot(scene::TextureSlot::Base).uv_set;
  }
  g.emissiveFactor = {clamp01(m.emissive.r), clamp01(m.emissive.g), clamp01(m.emissive.b)};
  // Morrowind multiplies its emissive term by the base texture (colour =
  // base x (E + ...)); glTF's emissive is added as it is, so the base
  // texture is the emissive texture too.
  if (m.emissive != glm::vec3(0.0f) && g.pbrMetallicRoughness.baseColorTexture.index >= 0)
    g.emissiveTexture = g.pbrMetallicRoughness.baseColorTexture;
  if (int t = texture(m.slot(scene::TextureSlot::Glow)); t >= 0) {
    // A glow map adds its texels (scene/lighting.h: + glow).
    g.emissiveTexture.index = t;
    g.emissiveTexture.texCoord = m.slot(scene::TextureSlot::Glow).uv_set;
    g.emissiveFactor = {1.0, 1.0, 1.0};
  }
  switch (m.alpha_mode) {
    case scene::AlphaMode::Opaque: g.alphaMode = "OPAQUE"; break;
    case scene::AlphaMode::Test:
      g.alphaMode = "MASK";
      g.alphaCutoff = clamp01(m.alpha_threshold);
      if (m.alpha_test != scene::CompareFunc::GreaterEqual && m.alpha_test != scene::CompareFunc::Greater)
        ++approximated_tests;
      break;
    case scene::AlphaMode::Blend: g.alphaMode = "BLEND"; break;
  }
  g.doubleSided = m.two_sided;
  if (!m.lighting) {
    // Lighting off (NiVertexColorProperty's emissive-only mode): the colour
    // is texture x emissive, where vertex colours, when they are the
    // emissive term, come in as COLOR_0 (export.cpp). Unlit glTF shows
    // texture x base colour x COLOR_0.
    glm::vec3 e = m.vertex_colors == scene::VertexColorMode::Emissive ? glm::vec3(1.0f) : m.emissive;
    g.pbrMetallicRoughness.baseColorFactor = {clamp01(e.r), clamp01(e.g), clamp01(e.b), clamp01(m.alpha)};
    g.extensions["KHR_materials_unlit"] = tinygltf::Value(tinygltf::Value::Object());
    if (std::find(model.extensionsUsed.begin(), model.extensionsUsed.end(), "KHR_materials_unlit") ==
        model.extensionsUsed.end())
      model.extensionsUsed.push_back("KHR_materials_unlit");
  }
  for (auto s : {scene::TextureSlot::Dark, scene::TextureSlot::Detail, scene::TextureSlot::Gloss, scene::TextureSlot::Bump,
                 scene::TextureSlot::Decal0, scene::TextureSlot::Decal1, scene::TextureSlot::Decal2,
                 scene::TextureSlot::Decal3})
    if (m.slot(s).texture >= 0) ++dropped_maps[slot_name(s)];
  int out = static_cast<int>(model.materials.size());
  model.materials.push_back(std::move(g));
  materials[index] = out;
  return out;
}

void Builder::finish_materials() {
  for (const auto& [what, n] : dropped_maps)
    report.warnings.push_back(fmt::format("{} material{}: {} dropped (glTF's metallic-roughness has no such map)", n,
                                          n == 1 ? "" : "s", what));
  if (approximated_tests)
    report.warnings.push_back(fmt::format("{} material{}: an alpha test other than 'greater' written as MASK (glTF "
                                          "keeps texels at or above the cutoff)",
                                          approximated_tests, approximated_tests == 1 ? "" : "s"));
}

}  // namespace lx::gltf
