// lx export [data options] (--cell C [--radius N] | --model M | --nif FILE) --out FILE.glb|FILE.gltf:
// a cell, or one model, as glTF 2.0 for Blender, Godot, Unreal or a web
// page (docs/EXPORT.md). The scene is built as lx render builds it; the
// writer (src/gltf) sees only the scene.
#include <filesystem>

#include <fmt/format.h>

#include "core/error.h"
#include "formats/image/raster_writer.h"
#include "gltf/export.h"
#include "lx/cli.h"
#include "lx/render_options.h"
#include "lx/world_loader.h"
#include "lx/world_options.h"
#include "scene/camera.h"
#include "scene/particles.h"
#include "tes3/textures.h"

namespace lx::cli {

namespace {

struct ExportArgs {
  DataOptions data;
  CellOptions cell;
  std::string model, nif, out, view = "auto";
  float time = 0;
  int width = 1280, height = 720;  // the camera's aspect
  bool json = false;
};

void run_export(ExportArgs& a, Context& ctx) {
  if (a.out.empty()) throw Error("lx export: --out FILE.glb or FILE.gltf is required");
  if (!a.nif.empty()) {
    if (!a.model.empty()) throw Error("lx export: --nif and --model go apart");
    if (!std::filesystem::is_regular_file(a.nif)) throw Error(fmt::format("lx export: --nif '{}' is not a file", a.nif));
    a.model = a.nif;
  }
  BuiltScene built = build_scene(a.data, a.cell, a.model, a.time, ctx, "lx export");
  scene::Scene& s = built.scene;

  RenderChoices choices;
  choices.view = a.view;
  choices.width = a.width;
  choices.height = a.height;
  scene::Framing framing;
  if (built.model) {
    s.camera = scene::frame_object(s, float(a.width) / float(a.height), 45.0f);
    framing.description = "the model from the front";
  } else {
    s.camera = choose_camera(s, choices, &framing);
  }
  // Particle systems become quads facing the exported camera.
  size_t quads = scene::bake_particles(s, s.camera);

  gltf::ExportOptions o;
  o.decode = tes3::texture_decoder();
  o.encode_png = [](uint32_t w, uint32_t h, const std::vector<uint8_t>& rgba) { return image::encode_png(w, h, rgba); };
  CodePage cp = built.lw.encoding;
  o.to_utf8 = [cp](std::string_view bytes) { return to_utf8(bytes, cp); };
  o.aspect = float(a.width) / float(a.height);
  o.generator = "lxengine " LX_VERSION;
  o.asset_extras["source"] = built.model ? a.model : to_utf8(s.name, cp);
  o.asset_extras["view"] = framing.description;
  gltf::ExportReport r = gltf::write_gltf(s, a.out, o);
  for (const auto& w : r.warnings) ctx.warn(fmt::format("{}: {}", a.out, w));
  for (const auto& [t, n] : r.missing_textures)
    ctx.warn(fmt::format("{}: texture {} not written ({} material{})", a.out, t, n, n == 1 ? "" : "s"));

  nlohmann::json j;
  j["out"] = a.out;
  j["cell"] = to_utf8(s.name, cp);
  j["nodes"] = r.nodes;
  j["meshes"] = r.meshes;
  j["primitives"] = r.primitives;
  j["instances"] = r.instances;
  j["triangles"] = r.triangles;
  j["materials"] = r.materials;
  j["textures"] = r.textures;
  j["lights"] = r.lights;
  j["particle_quads"] = quads;
  j["bytes"] = r.bytes;
  j["files"] = nlohmann::json::array();
  for (const auto& f : r.files) j["files"].push_back(f.string());
  j["warnings"] = r.warnings;
  j["missing"] = built.missing;
  j["load_ms"] = built.load_ms;
  j["build_ms"] = built.build_ms;
  if (a.json) {
    ctx.print_json(j);
    return;
  }
  ctx.out << fmt::format("{}: {} ({} nodes, {} meshes, {} triangles, {} textures, {} lights), {:.1f} MB\n", a.out,
                         j["cell"].get<std::string>(), r.nodes, r.meshes, r.triangles, r.textures, r.lights,
                         r.bytes / 1e6);
}

}  // namespace

void add_export(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand("export", "Export a cell or a model to glTF 2.0 (.glb or .gltf) with its lights");
  cmd->footer(
      "Examples:\n"
      "  lx export --cell \"Lx Sample Hall\" --out hall.glb\n"
      "  lx export --data \"Data Files\" --content Morrowind.esm --cell -2,-9 --radius 1 --out balmora.glb\n"
      "  lx export --nif meshes/x/ex_common_house.nif --out house.gltf");
  auto a = std::make_shared<ExportArgs>();
  add_data_options(cmd, a->data);
  add_cell_options(cmd, a->cell, true);
  cmd->add_option("--model", a->model, "One model instead of a cell: a VFS path (meshes\\x\\y.nif) or a file");
  cmd->add_option("--nif", a->nif, "One model file (NIF, or any format --model takes)");
  cmd->add_option("--out", a->out, "FILE.glb (one file, textures inside) or FILE.gltf (with .bin and PNGs beside)")
      ->required();
  cmd->add_option("--view", a->view, "The exported camera: auto (as lx render frames the cell) or top")
      ->check(CLI::IsMember({"auto", "top"}));
  cmd->add_option("--time", a->time, "Seconds since the cell loaded: where particle systems are");
  cmd->add_flag("--json", a->json, "Machine-readable summary");
  cmd->callback([&ctx, a] { run_export(*a, ctx); });
}

}  // namespace lx::cli
