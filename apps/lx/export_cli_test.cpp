// lx export end to end: every file it writes passes Khronos' glTF-Validator
// (npm's gltf-validator, run through node: tools/gltf-validator, installed by
// `make deps`), and a second reader (Assimp's glTF 2 importer) finds in it
// what the scene held: its instances, triangles, lights and textures.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include "core/test_support.h"
#include "lx/cli_test_support.h"
#include "sample/sample.h"

namespace lx {
namespace {

namespace fs = std::filesystem;

using test::Sample;

struct Validation {
  int errors = -1, warnings = -1;
  std::vector<std::string> messages;
};

// One JSON line per file from tools/gltf-validator/validate.mjs.
std::map<std::string, Validation> validate(const std::vector<fs::path>& files) {
  fs::path tool = fs::path(LX_SOURCE_DIR) / "tools" / "gltf-validator";
  std::map<std::string, Validation> out;
  if (!fs::exists(tool / "node_modules" / "gltf-validator")) {
    ADD_FAILURE() << "gltf-validator is not installed in " << tool << ": run `make deps`";
    return out;
  }
  std::string cmd = "node '" + (tool / "validate.mjs").string() + "'";
  for (const auto& f : files) cmd += " '" + f.string() + "'";
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) {
    ADD_FAILURE() << "cannot run " << cmd;
    return out;
  }
  std::string text;
  char buf[4096];
  while (size_t n = std::fread(buf, 1, sizeof buf, p)) text.append(buf, n);
  ::pclose(p);
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded()) {
      ADD_FAILURE() << "validator printed: " << line;
      continue;
    }
    Validation v{j["errors"].get<int>(), j["warnings"].get<int>(), j["messages"].get<std::vector<std::string>>()};
    out[j["file"].get<std::string>()] = v;
  }
  return out;
}

void expect_valid(const std::vector<fs::path>& files) {
  auto results = validate(files);
  for (const auto& f : files) {
    auto it = results.find(f.string());
    ASSERT_NE(it, results.end()) << f << ": no validator report";
    const Validation& v = it->second;
    EXPECT_EQ(v.errors, 0) << f;
    std::cout << f.filename().string() << ": " << v.errors << " errors, " << v.warnings << " warnings\n";
    for (const auto& m : v.messages) std::cout << "  " << m << "\n";
  }
}

TEST(ExportCli, EveryKindOfExportValidates) {
  Sample s;
  fs::path out = s.dir / "out";
  std::vector<fs::path> files = {out / "hall.glb", out / "hall.gltf", out / "coast.glb", out / "model.glb"};
  for (const auto& f : {files[0], files[1]}) {
    test::CliResult r = test::run_lx(
        {"export", "--quiet", "--openmw-cfg", s.cfg, "--cell", std::string(sample::kHallName), "--out", f.string()});
    ASSERT_EQ(r.code, 0) << r.err;
  }
  test::CliResult r = test::run_lx(
      {"export", "--quiet", "--openmw-cfg", s.cfg, "--cell", "0,0", "--radius", "1", "--out", files[2].string()});
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_FALSE(s.manifest.models.empty());
  r = test::run_lx({"export", "--quiet", "--openmw-cfg", s.cfg, "--model", s.manifest.models[0], "--out",
                    files[3].string()});
  ASSERT_EQ(r.code, 0) << r.err;
  expect_valid(files);
}

TEST(ExportCli, OaabShowcaseCellValidates) {
  LX_REQUIRE_REALDATA(realdata);
  test::TempDir dir;
  fs::path data = realdata / "mods" / "oaab" / "Data Files";
  fs::path out = dir / "dwemer.glb";
  // Morrowind.esm is never here: the export warns (exit 1) and writes what resolves.
  test::CliResult r = test::run_lx({"export", "--quiet", "--data", data.string(), "--content", "OAAB_Data.esm",
                                    "--content", "OAAB_Cells.ESP", "--cell", "OAAB_Dwemer", "--out", out.string(),
                                    "--json"});
  ASSERT_LE(r.code, 1) << r.err;
  nlohmann::json j = r.json();
  EXPECT_GT(j["nodes"].get<size_t>(), 100u);
  EXPECT_GT(j["lights"].get<size_t>(), 0u);
  expect_valid({out});
}

size_t count_instances(const aiNode* n, const aiScene* s, size_t& faces) {
  size_t count = n->mNumMeshes;
  for (unsigned i = 0; i < n->mNumMeshes; ++i) faces += s->mMeshes[n->mMeshes[i]]->mNumFaces;
  for (unsigned i = 0; i < n->mNumChildren; ++i) count += count_instances(n->mChildren[i], s, faces);
  return count;
}

TEST(ExportCli, AssimpReadsBackWhatTheSceneHeld) {
  Sample s;
  fs::path out = s.dir / "hall.glb";
  test::CliResult r = test::run_lx({"export", "--quiet", "--openmw-cfg", s.cfg, "--cell", std::string(sample::kHallName),
                                    "--out", out.string(), "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  test::CliResult scene = test::run_lx({"scene", "--quiet", "--openmw-cfg", s.cfg, "--cell",
                                        std::string(sample::kHallName), "--json"});
  ASSERT_EQ(scene.code, 0) << scene.err;
  nlohmann::json sj = scene.json();

  Assimp::Importer importer;
  const aiScene* as = importer.ReadFile(out.string(), 0);
  ASSERT_NE(as, nullptr) << importer.GetErrorString();
  size_t faces = 0;
  size_t instances = count_instances(as->mRootNode, as, faces);
  // Every part of every placed model, with every triangle.
  EXPECT_EQ(instances, sj["instances"].get<size_t>());
  EXPECT_EQ(faces, sj["triangles"].get<size_t>());
  // The hall's lights but its one negative light, which glTF cannot say.
  const sample::CellManifest* hall = s.manifest.cell(sample::kHallName);
  ASSERT_NE(hall, nullptr);
  EXPECT_EQ(sj["lights"].get<size_t>(), hall->lights_after_patch);
  EXPECT_EQ(as->mNumLights, hall->lights_after_patch - 1);
  for (unsigned i = 0; i < as->mNumLights; ++i) EXPECT_EQ(as->mLights[i]->mType, aiLightSource_POINT);
  // Every texture the scene names, embedded.
  EXPECT_EQ(as->mNumTextures, sj["textures"].get<size_t>());
  EXPECT_EQ(as->mNumCameras, 1u);
}

TEST(ExportCli, BadOutputNameIsAClearError) {
  Sample s;
  test::CliResult r =
      test::run_lx({"export", "--quiet", "--openmw-cfg", s.cfg, "--cell", std::string(sample::kHallName), "--out",
                    (s.dir / "hall.fbx").string()});
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("must end in .glb or .gltf"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace lx
