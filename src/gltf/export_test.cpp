// The glTF writer on small scenes made here, read back with tinygltf's
// loader: what each scene part becomes, value by value. The CLI tests read
// whole cells back with a second reader (Assimp) and run Khronos' validator.
#include "gltf/export.h"

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include "core/error.h"
#include "scene/lighting.h"

namespace lx::gltf {
namespace {

namespace fs = std::filesystem;

// A quad in the XY plane, 100 units a side, with UVs and vertex colours.
scene::Mesh quad() {
  scene::Mesh m;
  m.name = "quad";
  m.positions = {{0, 0, 0}, {100, 0, 0}, {100, 100, 0}, {0, 100, 0}};
  m.normals = {{0, 0, 2}, {0, 0, 2}, {0, 0, 2}, {0, 0, 0}};  // not unit, and one zero
  m.uvs = {{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
  m.colors = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {2, 2, 2, 1}};  // one out of range
  m.indices = {0, 1, 2, 0, 2, 3};
  m.compute_bounds();
  return m;
}

scene::TextureData checker(const scene::TextureHandle&, bool) {
  scene::TextureData d;
  d.levels.push_back({2, 2, std::vector<uint8_t>(16, 200)});
  return d;
}

// Not a real PNG: the loader below takes image bytes as they are.
std::vector<uint8_t> fake_png(uint32_t w, uint32_t h, const std::vector<uint8_t>& rgba) {
  std::vector<uint8_t> out = {0x89, 'P', 'N', 'G'};
  out.push_back(static_cast<uint8_t>(w));
  out.push_back(static_cast<uint8_t>(h));
  out.insert(out.end(), rgba.begin(), rgba.end());
  return out;
}

struct Fixture {
  scene::Scene s;
  Fixture() {
    s.name = "Test Cell \xE9";  // Latin-1 e-acute: names reach JSON as UTF-8
    s.meshes.push_back(quad());
    s.textures.push_back({"textures\\..\\..\\tx_wood.dds", scene::TextureFormat::Dds, nullptr});
    s.textures.push_back({"textures\\missing.dds", scene::TextureFormat::Dds, nullptr});
    scene::Material wood;
    wood.name = "wood";
    wood.diffuse = {0.5f, 0.25f, 1.0f};
    wood.slot(scene::TextureSlot::Base).texture = 0;
    wood.slot(scene::TextureSlot::Dark).texture = 0;
    wood.alpha_mode = scene::AlphaMode::Test;
    wood.alpha_threshold = 0.5f;
    wood.emissive = {0.125f, 0.125f, 0.125f};
    scene::Material glass;
    glass.name = "glass";
    glass.alpha = 0.25f;
    glass.alpha_mode = scene::AlphaMode::Blend;
    glass.two_sided = true;
    glass.lighting = false;
    glass.emissive = {0.25f, 0.5f, 0.75f};
    glass.vertex_colors = scene::VertexColorMode::Ignore;
    glass.slot(scene::TextureSlot::Base).texture = 1;
    s.materials = {wood, glass};
    s.objects.push_back({"chest_01", {{"base", "chest_01"}, {"refnum", "7"}}});
    s.objects.push_back({"chest_01", {{"base", "chest_01"}, {"refnum", "8"}}});
    // Two references of one model with two parts: two nodes, one mesh.
    for (int o = 0; o < 2; ++o) {
      glm::mat4 xf = glm::translate(glm::mat4(1.0f), glm::vec3(70.0f * o, 140.0f, 210.0f));
      s.instances.push_back({0, 0, xf, "chest_01", false, -1, o});
      s.instances.push_back({0, 1, xf, "chest_01", false, -1, o});
    }
    scene::PointLight torch;
    torch.name = "torch";
    torch.position = {0, 69.99125f, 0};
    torch.color = {1.0f, 0.5f, 0.25f};
    torch.radius = 256;
    torch.object = 0;
    scene::PointLight dark = torch;
    dark.name = "shadow";
    dark.flags.negative = true;
    s.lights = {torch, dark};
    s.camera.position = {0, -500, 100};
    s.camera.target = {0, 0, 100};
  }
};

ExportOptions options() {
  ExportOptions o;
  o.decode = [](const scene::TextureHandle& h, bool keep) {
    if (h.name.find("missing") != std::string::npos) throw Error(h.name + ": not found");
    return checker(h, keep);
  };
  o.encode_png = fake_png;
  return o;
}

tinygltf::Model load(const fs::path& path) {
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader([](tinygltf::Image* img, const int, std::string*, std::string*, int, int, const unsigned char* bytes,
                           int size, void*) {
    img->image.assign(bytes, bytes + size);
    return true;
  },
                        nullptr);
  tinygltf::Model m;
  std::string err, warn;
  bool ok = path.extension() == ".glb" ? loader.LoadBinaryFromFile(&m, &err, &warn, path.string())
                                      : loader.LoadASCIIFromFile(&m, &err, &warn, path.string());
  EXPECT_TRUE(ok) << err;
  return m;
}

class GltfExport : public ::testing::Test {
 protected:
  fs::path dir = fs::temp_directory_path() / ("lx_gltf_test_" + std::to_string(::getpid()));
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }
};

TEST_F(GltfExport, SharesMeshesAndNamesNodes) {
  Fixture f;
  ExportReport r = write_gltf(f.s, dir / "cell.glb", options());
  tinygltf::Model m = load(dir / "cell.glb");
  ASSERT_EQ(m.meshes.size(), 1u);              // one model, written once
  ASSERT_EQ(m.meshes[0].primitives.size(), 2u);  // its two parts
  std::vector<const tinygltf::Node*> mesh_nodes;
  for (const auto& n : m.nodes)
    if (n.mesh >= 0) mesh_nodes.push_back(&n);
  ASSERT_EQ(mesh_nodes.size(), 2u);
  EXPECT_EQ(mesh_nodes[0]->mesh, mesh_nodes[1]->mesh);
  EXPECT_EQ(mesh_nodes[0]->name, "chest_01");
  EXPECT_EQ(mesh_nodes[1]->extras.Get("refnum").Get<std::string>(), "8");
  EXPECT_EQ(m.scenes[0].name, "Test Cell \xC3\xA9");
  EXPECT_EQ(r.instances, 4u);
  EXPECT_EQ(r.triangles, 8u);
  EXPECT_EQ(r.nodes, m.nodes.size());
}

TEST_F(GltfExport, ConvertsZUpUnitsToYUpMetres) {
  Fixture f;
  write_gltf(f.s, dir / "cell.glb", options());
  tinygltf::Model m = load(dir / "cell.glb");
  const tinygltf::Node& n = m.nodes[0];
  ASSERT_EQ(n.translation.size(), 3u);
  float u = kUnitsPerMetre;
  // (x, y, z) = (0, 140, 210) units -> (x, z, -y) metres.
  EXPECT_NEAR(n.translation[0], 0.0, 1e-6);
  EXPECT_NEAR(n.translation[1], 210.0 / u, 1e-5);
  EXPECT_NEAR(n.translation[2], -140.0 / u, 1e-5);
  ASSERT_EQ(n.scale.size(), 3u);
  for (double s : n.scale) EXPECT_NEAR(s, 1.0 / u, 1e-7);
  // -90 degrees about X: w = cos 45, x = -sin 45.
  ASSERT_EQ(n.rotation.size(), 4u);
  EXPECT_NEAR(std::abs(n.rotation[0]), std::sqrt(0.5), 1e-6);
  EXPECT_NEAR(std::abs(n.rotation[3]), std::sqrt(0.5), 1e-6);
  EXPECT_LT(n.rotation[0] * n.rotation[3], 0.0);
  EXPECT_NEAR(m.asset.extras.Get("units_per_metre").GetNumberAsDouble(), u, 1e-3);
}

TEST_F(GltfExport, WritesUnitNormalsAndClampedColours) {
  Fixture f;
  write_gltf(f.s, dir / "cell.glb", options());
  tinygltf::Model m = load(dir / "cell.glb");
  const tinygltf::Primitive& p = m.meshes[0].primitives[0];
  auto floats = [&](int accessor) {
    const tinygltf::Accessor& a = m.accessors[accessor];
    const tinygltf::BufferView& v = m.bufferViews[a.bufferView];
    const float* f = reinterpret_cast<const float*>(m.buffers[0].data.data() + v.byteOffset + a.byteOffset);
    return std::vector<float>(f, f + a.count * tinygltf::GetNumComponentsInType(a.type));
  };
  std::vector<float> n = floats(p.attributes.at("NORMAL"));
  for (size_t i = 0; i < n.size(); i += 3) EXPECT_NEAR(n[i] * n[i] + n[i + 1] * n[i + 1] + n[i + 2] * n[i + 2], 1.0f, 1e-6);
  std::vector<float> c = floats(p.attributes.at("COLOR_0"));
  for (float x : c) EXPECT_LE(x, 1.0f);
  const tinygltf::Accessor& pos = m.accessors[p.attributes.at("POSITION")];
  EXPECT_EQ(pos.maxValues, (std::vector<double>{100, 100, 0}));
  // Vertex colours that are not ambient/diffuse are not written.
  EXPECT_EQ(m.meshes[0].primitives[1].attributes.count("COLOR_0"), 0u);
}

TEST_F(GltfExport, Materials) {
  Fixture f;
  ExportReport r = write_gltf(f.s, dir / "cell.glb", options());
  tinygltf::Model m = load(dir / "cell.glb");
  ASSERT_EQ(m.materials.size(), 2u);
  const tinygltf::Material& wood = m.materials[0];
  EXPECT_EQ(wood.alphaMode, "MASK");
  EXPECT_DOUBLE_EQ(wood.alphaCutoff, 0.5);
  EXPECT_EQ(wood.pbrMetallicRoughness.baseColorFactor, (std::vector<double>{0.5, 0.25, 1.0, 1.0}));
  EXPECT_EQ(wood.pbrMetallicRoughness.metallicFactor, 0.0);
  ASSERT_GE(wood.pbrMetallicRoughness.baseColorTexture.index, 0);
  // The emissive term is multiplied by the texture, as in Morrowind.
  EXPECT_EQ(wood.emissiveTexture.index, wood.pbrMetallicRoughness.baseColorTexture.index);
  EXPECT_EQ(wood.emissiveFactor, (std::vector<double>{0.125, 0.125, 0.125}));
  const tinygltf::Material& glass = m.materials[1];
  EXPECT_EQ(glass.alphaMode, "BLEND");
  EXPECT_TRUE(glass.doubleSided);
  EXPECT_EQ(glass.extensions.count("KHR_materials_unlit"), 1u);
  // Unlit, Morrowind shows texture x emissive: the base colour carries it.
  EXPECT_EQ(glass.pbrMetallicRoughness.baseColorFactor, (std::vector<double>{0.25, 0.5, 0.75, 0.25}));
  EXPECT_EQ(glass.pbrMetallicRoughness.baseColorTexture.index, -1);  // its texture could not be had
  EXPECT_EQ(r.missing_textures.count("textures\\missing.dds"), 1u);
  bool dark_warned = false;
  for (const auto& w : r.warnings) dark_warned |= w.find("dark map dropped") != std::string::npos;
  EXPECT_TRUE(dark_warned);
  // The texture's bytes are the encoder's, in the buffer.
  ASSERT_EQ(m.images.size(), 1u);
  EXPECT_EQ(m.images[0].mimeType, "image/png");
  EXPECT_EQ(m.images[0].image, fake_png(2, 2, std::vector<uint8_t>(16, 200)));
}

TEST_F(GltfExport, LightsFollowThePhysicalAttenuation) {
  Fixture f;
  ExportReport r = write_gltf(f.s, dir / "cell.glb", options());
  tinygltf::Model m = load(dir / "cell.glb");
  ASSERT_EQ(m.lights.size(), 1u);  // the negative one is dropped
  bool negative_warned = false;
  for (const auto& w : r.warnings) negative_warned |= w.find("negative light") != std::string::npos;
  EXPECT_TRUE(negative_warned);
  const tinygltf::Light& l = m.lights[0];
  EXPECT_EQ(l.type, "point");
  EXPECT_EQ(l.color, (std::vector<double>{1.0, 0.5, 0.25}));
  float u = kUnitsPerMetre;
  EXPECT_NEAR(l.range, 1.75 * 256 / u, 1e-5);
  // I / d^2 at d metres equals (R / 3d)^2 at d * u units, away from the window.
  for (float d_units : {10.0f, 40.0f, 100.0f}) {
    double d = d_units / u;
    double window = std::pow(1.0 - std::pow(d_units / (1.75 * 256.0), 4.0), 2.0);
    EXPECT_NEAR(l.intensity / (d * d) * window, scene::attenuation(scene::Attenuation::Physical, 256, d_units), 1e-4);
  }
  // The light's node is where the light is: (0, 70, 0) units is 1 m north, -Z.
  const tinygltf::Node* node = nullptr;
  for (const auto& n : m.nodes)
    if (n.extensions.count("KHR_lights_punctual")) node = &n;
  ASSERT_NE(node, nullptr);
  EXPECT_NEAR(node->translation[2], -1.0, 1e-5);
  EXPECT_EQ(node->extras.Get("refnum").Get<std::string>(), "7");
}

TEST_F(GltfExport, CameraLooksWhereTheSceneCameraLooks) {
  Fixture f;
  write_gltf(f.s, dir / "cell.glb", options());
  tinygltf::Model m = load(dir / "cell.glb");
  ASSERT_EQ(m.cameras.size(), 1u);
  EXPECT_NEAR(m.cameras[0].perspective.yfov, glm::radians(60.0), 1e-6);
  const tinygltf::Node* node = nullptr;
  for (const auto& n : m.nodes)
    if (n.camera == 0) node = &n;
  ASSERT_NE(node, nullptr);
  // The camera looks along its local -Z; the scene's looks north (+Y),
  // which is glTF's -Z: no turn at all.
  glm::quat q(float(node->rotation[3]), float(node->rotation[0]), float(node->rotation[1]), float(node->rotation[2]));
  glm::vec3 forward = q * glm::vec3(0, 0, -1);
  EXPECT_NEAR(forward.z, -1.0f, 1e-5);
  EXPECT_NEAR(node->translation[2], 500.0 / kUnitsPerMetre, 1e-4);
}

TEST_F(GltfExport, GltfKeepsItsFilesInTheFolder) {
  Fixture f;
  ExportReport r = write_gltf(f.s, dir / "out" / "my cell.gltf", options());
  for (const auto& file : r.files) {
    EXPECT_TRUE(fs::exists(file)) << file;
    std::string rel = fs::relative(file, dir / "out").string();
    EXPECT_EQ(rel.find(".."), std::string::npos) << rel;
  }
  // The texture named textures\..\..\tx_wood.dds stays in the textures folder.
  EXPECT_TRUE(fs::exists(dir / "out" / "my_cell_textures" / "______tx_wood.png"));
  tinygltf::Model m = load(dir / "out" / "my cell.gltf");
  ASSERT_EQ(m.images.size(), 1u);
  EXPECT_EQ(m.images[0].uri, "my_cell_textures/______tx_wood.png");
  EXPECT_EQ(m.buffers.size(), 1u);
}

// Streaming: each texture is encoded before the next is decoded, so at most
// one decoded image exists at a time, however many the scene has.
TEST_F(GltfExport, DecodesOneTextureAtATime) {
  Fixture f;
  for (int i = 0; i < 20; ++i) {
    f.s.textures.push_back({"textures\\t" + std::to_string(i) + ".dds", scene::TextureFormat::Dds, nullptr});
    scene::Material m;
    m.slot(scene::TextureSlot::Base).texture = static_cast<int>(f.s.textures.size()) - 1;
    f.s.materials.push_back(m);
    f.s.instances.push_back({0, static_cast<int>(f.s.materials.size()) - 1, glm::mat4(1.0f), "t", false, -1, -1});
  }
  int decoded = 0, encoded = 0, most_pending = 0;
  ExportOptions o = options();
  auto decode = o.decode;
  o.decode = [&](const scene::TextureHandle& h, bool keep) {
    scene::TextureData d = decode(h, keep);
    most_pending = std::max(most_pending, ++decoded - encoded);
    return d;
  };
  o.encode_png = [&](uint32_t w, uint32_t h, const std::vector<uint8_t>& rgba) {
    ++encoded;
    return fake_png(w, h, rgba);
  };
  ExportReport r = write_gltf(f.s, dir / "many.glb", o);
  EXPECT_EQ(r.textures, 21u);
  EXPECT_EQ(encoded, 21);
  EXPECT_EQ(most_pending, 1);
}

TEST_F(GltfExport, RefusesOtherExtensions) {
  Fixture f;
  EXPECT_THROW(write_gltf(f.s, dir / "cell.obj", options()), Error);
}

TEST_F(GltfExport, EmptySceneIsStillAFile) {
  scene::Scene s;
  ExportOptions o;
  o.camera = false;
  ExportReport r = write_gltf(s, dir / "empty.glb", o);
  tinygltf::Model m = load(dir / "empty.glb");
  EXPECT_EQ(m.nodes.size(), 0u);
  EXPECT_EQ(r.files.size(), 1u);
}

}  // namespace
}  // namespace lx::gltf
