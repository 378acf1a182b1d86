// lx batch [data options] --cells all|interiors|exteriors|CELL... --out DIR [render options] [--shard I/N]
// lx batch --merge DIR
//
// Every chosen cell to DIR/cells/NAME.png, framed as lx render frames it,
// then DIR/batch.json (per cell: the camera, timings, what was missing) and
// a contact sheet (contact.png, contact.html). Shards, stamps and reruns
// work as lx map's (cmd_map.cpp): a cell whose inputs and options hash as
// before and whose picture is there is not rendered again.
#include <chrono>
#include <filesystem>
#include <memory>

#include <fmt/format.h>

#include "core/error.h"
#include "core/hash.h"
#include "core/mapped_file.h"
#include "core/shared_write.h"
#include "core/progress.h"
#include "core/strings.h"
#include "formats/image/raster_writer.h"
#include "lx/batch_sheet.h"
#include "lx/cli.h"
#include "lx/render_options.h"
#include "lx/scene_renderer.h"
#include "lx/world_loader.h"
#include "lx/world_options.h"
#include "map/scheme.h"
#include "scene/camera.h"
#include "scene/particles.h"
#include "tes3/cell_builder.h"
#include "tes3/cell_inputs.h"
#include "tes3/content_check.h"

namespace lx::cli {

namespace {

namespace fs = std::filesystem;

struct BatchArgs {
  DataOptions data;
  std::vector<std::string> cells;
  std::string out, merge, shard;
  RenderChoices render;
  bool json = false;
};

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void write_text(const fs::path& p, const std::string& text) {
  write_file(p, std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

std::vector<const tes3::MergedCell*> choose_cells(const std::vector<std::string>& list, const LoadedWorld& lw) {
  const tes3::World& w = *lw.world;
  std::vector<const tes3::MergedCell*> all = w.cells(), out;
  if (list.empty()) throw Error("lx batch: --cells is required: all, interiors, exteriors, or cell names and X,Y grids");
  for (const std::string& item : list) {
    if (item == "all" || item == "interiors" || item == "exteriors") {
      for (const tes3::MergedCell* c : all)
        if (item == "all" || c->interior() == (item == "interiors")) out.push_back(c);
      continue;
    }
    tes3::CellSpec spec = tes3::CellSpec::parse(from_utf8(item, lw.encoding));
    const tes3::MergedCell* c = spec.grid ? w.exterior(spec.grid->first, spec.grid->second) : w.interior(spec.name);
    if (!c) throw Error(fmt::format("lx batch: --cells '{}': the load order has no such cell (lx cells lists them)", item));
    out.push_back(c);
  }
  // Each cell once, in the order first named.
  std::vector<const tes3::MergedCell*> unique;
  std::set<const tes3::MergedCell*> seen;
  for (const tes3::MergedCell* c : out)
    if (seen.insert(c).second) unique.push_back(c);
  return unique;
}

// A file name for each cell: its label reduced to [A-Za-z0-9_-], exteriors as
// X_Y, and -2, -3, ... where two labels reduce to the same name.
std::vector<std::string> file_names(const std::vector<const tes3::MergedCell*>& cells) {
  std::vector<std::string> names;
  std::map<std::string, int> used;
  for (const tes3::MergedCell* c : cells) {
    std::string base;
    if (c->interior()) {
      for (char ch : c->header.name) base += std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' ? ch : '_';
      if (base.empty()) base = "cell";
    } else {
      base = fmt::format("ext_{}_{}", c->header.grid_x, c->header.grid_y);
    }
    int n = ++used[to_lower(base)];
    names.push_back(n == 1 ? base : fmt::format("{}-{}", base, n));
  }
  return names;
}

nlohmann::json check_missing_json(const tes3::CellCheck& c, CodePage cp) {
  nlohmann::json out = nlohmann::json::array();
  for (const tes3::ModelCheck& m : c.models)
    if (!m.ok())
      out.push_back({{"kind", "model"}, {"path", to_utf8(m.path, cp)}, {"references", m.references}, {"error", m.error},
                     {"present", m.present}});
  for (const tes3::TextureCheck& t : c.textures)
    if (!t.resolved) out.push_back({{"kind", "texture"}, {"path", to_utf8(t.name, cp)}, {"models", t.models}});
  for (const tes3::TerrainTextureCheck& t : c.terrain)
    if (!t.resolved || t.unknown_index)
      out.push_back({{"kind", "terrain texture"}, {"path", to_utf8(t.name, cp)}, {"index", t.index}, {"tiles", t.tiles},
                     {"unknown_index", t.unknown_index}});
  for (const auto& [id, n] : c.unresolved_ids) out.push_back({{"kind", "record"}, {"id", to_utf8(id, cp)}, {"references", n}});
  return out;
}

tes3::CellSpec spec_of(const tes3::MergedCell& c) {
  tes3::CellSpec s;
  if (c.interior())
    s.name = c.header.name;
  else
    s.grid = {{c.header.grid_x, c.header.grid_y}};
  return s;
}

struct BatchStats {
  size_t cells = 0, rendered = 0, skipped = 0, failed = 0;
  double seconds = 0;
};

BatchStats render_cells(const BatchArgs& a, const map::Shard& shard, const fs::path& root, Context& ctx) {
  auto t0 = std::chrono::steady_clock::now();
  LoadedWorld lw = load_world(a.data, ctx);
  const tes3::World& w = *lw.world;
  std::vector<const tes3::MergedCell*> cells = choose_cells(a.cells, lw);
  std::vector<std::string> names = file_names(cells);
  fs::create_directories(root / "state" / "cells");
  fs::create_directories(root / "cells");
  nlohmann::json list = nlohmann::json::array();
  for (size_t i = 0; i < cells.size(); ++i) list.push_back({{"name", names[i]}, {"label", to_utf8(cells[i]->label(), lw.encoding)}});
  nlohmann::json plan = {{"format", "lxengine-batch-plan"}, {"version", 1}, {"renderer", a.render.renderer},
                         {"width", a.render.width}, {"height", a.render.height}, {"cells", list}};
  std::string plan_text = plan.dump(1) + "\n";  // every shard writes the same plan, perhaps at the same moment
  write_file_shared(root / "state" / "plan.json", std::span(reinterpret_cast<const uint8_t*>(plan_text.data()), plan_text.size()));

  SceneRenderer renderer(a.render, "lx batch");
  tes3::ModelLibrary library(*lw.vfs);
  tes3::InputHasher inputs(w, *lw.vfs, library);
  std::string options = picture_key(a.render);
  std::vector<size_t> mine;
  for (size_t i = 0; i < cells.size(); ++i)
    if (shard.owns(i)) mine.push_back(i);
  BatchStats st;
  st.cells = mine.size();
  Progress bar(fmt::format("batch {}", shard.label()), mine.size());
  for (size_t n = 0; n < mine.size(); ++n) {
    size_t i = mine[n];
    const tes3::MergedCell& c = *cells[i];
    fs::path png = root / "cells" / (names[i] + ".png");
    fs::path stamp = root / "state" / "cells" / (names[i] + ".json");
    Hasher h;
    tes3::CellCheck check;
    h.text("lx batch cell v1").text(LX_VERSION).text(options).text(names[i]).text(inputs.cell(c, &check));
    std::string key = h.hex();
    bool done = false;
    if (fs::exists(stamp) && fs::exists(png)) {
      try {
        done = nlohmann::json::parse(read_file(stamp)).value("hash", "") == key;
      } catch (const std::exception&) {
        done = false;
      }
    }
    nlohmann::json entry = {{"name", names[i]},
                            {"label", to_utf8(c.label(), lw.encoding)},
                            {"interior", c.interior()},
                            {"grid", c.interior() ? nlohmann::json(nullptr) : nlohmann::json::array({c.header.grid_x, c.header.grid_y})},
                            {"file", "cells/" + names[i] + ".png"}};
    if (done) {
      ++st.skipped;
    } else {
      try {
        auto tb = std::chrono::steady_clock::now();
        tes3::BuildReport report;
        scene::Scene s = tes3::build_cell(w, *lw.vfs, library, spec_of(c), {}, report);
        double build_ms = ms_since(tb);
        apply_scene_choices(s, a.render);
        scene::Framing framing;
        scene::Camera cam = choose_camera(s, a.render, &framing);
        scene::bake_particles(s, cam);
        auto tr = std::chrono::steady_clock::now();
        image::Image img = renderer.render(s, cam, a.render.width, a.render.height, ctx);
        double render_ms = ms_since(tr);
        write_file(png, image::encode_png(img));
        entry["camera"] = {{"position", {cam.position.x, cam.position.y, cam.position.z}},
                           {"target", {cam.target.x, cam.target.y, cam.target.z}},
                           {"fov", cam.fov_degrees},
                           {"orthographic", cam.orthographic}};
        entry["view"] = framing.description;
        entry["instances"] = s.instances.size();
        entry["lights"] = s.lights.size();
        entry["timings"] = {{"build_ms", build_ms}, {"render_ms", render_ms}};
        // What the cell needs and the data lacks, by lx check's rules (every
        // model a reference names, every texture those models name), and,
        // of that, what the picture went without.
        entry["missing"] = check_missing_json(check, lw.encoding);
        entry["dropped"] = missing_json(report, lw.encoding);
        ++st.rendered;
      } catch (const Error& e) {
        // One cell that cannot be built or drawn does not stop the others.
        ctx.warn(fmt::format("lx batch: {}: {}", to_utf8(c.label(), lw.encoding), e.what()));
        ctx.status = 1;
        entry["error"] = e.what();
        entry["file"] = nullptr;
        ++st.failed;
      }
      write_text(stamp, nlohmann::json({{"hash", entry.contains("error") ? "failed" : key}, {"entry", entry}}).dump(1) + "\n");
    }
    bar.advance();
    double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    bar.set_status(fmt::format("{:.1f} cells/s, {:.0f} s left", double(n + 1) / secs,
                               secs / double(n + 1) * double(mine.size() - n - 1)));
  }
  bar.finish();
  st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return st;
}

nlohmann::json merge_batch(const fs::path& root, Context& ctx) {
  fs::path plan_file = root / "state" / "plan.json";
  if (!fs::exists(plan_file))
    throw Error(fmt::format("{}: no batch here ({} is missing): run lx batch --out {} (or its shards) first",
                            root.string(), plan_file.string(), root.string()));
  nlohmann::json plan;
  try {
    plan = nlohmann::json::parse(read_file(plan_file));
    if (plan.value("format", "") != "lxengine-batch-plan") throw Error("not an lxengine batch plan");
  } catch (const std::exception& e) {
    throw Error(fmt::format("{}: {}", plan_file.string(), e.what()));
  }
  nlohmann::json entries = nlohmann::json::array();
  size_t unfinished = 0;
  std::string first;
  std::vector<SheetItem> sheet;
  for (const auto& item : plan["cells"]) {
    std::string name = item["name"];
    fs::path stamp = root / "state" / "cells" / (name + ".json");
    nlohmann::json s;
    try {
      if (fs::exists(stamp)) s = nlohmann::json::parse(read_file(stamp));
    } catch (const std::exception&) {
      s = nullptr;
    }
    if (!s.is_object() || !s.contains("entry")) {
      if (!unfinished++) first = item["label"];
      continue;
    }
    entries.push_back(s["entry"]);
    if (s["entry"]["file"].is_string()) sheet.push_back({root / s["entry"]["file"].get<std::string>(), item["label"]});
  }
  if (unfinished)
    throw Error(fmt::format("{}: {} of {} cells are not finished, the first '{}': run every shard "
                            "(lx batch --shard I/N) to the end before lx batch --merge",
                            root.string(), unfinished, plan["cells"].size(), first));
  nlohmann::json contact = write_contact_sheet(root, sheet);
  size_t missing = 0, failed = 0;
  for (const auto& e : entries) {
    if (e.contains("missing")) missing += e["missing"].size();
    if (e.contains("error")) ++failed;
  }
  nlohmann::json batch = {{"format", "lxengine-batch"}, {"version", 1},         {"renderer", plan["renderer"]},
                          {"width", plan["width"]},     {"height", plan["height"]}, {"cells", entries},
                          {"missing", missing},         {"failed", failed},     {"contact", contact}};
  write_text(root / "batch.json", batch.dump(1) + "\n");
  return {{"cells", entries.size()}, {"missing", missing}, {"failed", failed}, {"contact", contact}};
}

void run_batch(BatchArgs& a, Context& ctx) {
  if (!a.merge.empty()) {
    if (!a.shard.empty()) throw Error("lx batch: --merge and --shard go apart (merge after every shard)");
    nlohmann::json j = merge_batch(a.merge, ctx);
    if (a.json) return ctx.print_json(j);
    ctx.out << fmt::format("{}: batch.json and contact.png for {} cells ({} missing items, {} failed)\n", a.merge,
                           j["cells"].get<size_t>(), j["missing"].get<size_t>(), j["failed"].get<size_t>());
    return;
  }
  if (a.out.empty()) throw Error("lx batch: --out DIR is required (or --merge DIR)");
  map::Shard shard = a.shard.empty() ? map::Shard{} : map::Shard::parse(a.shard);
  fs::path root(a.out);
  BatchStats st = render_cells(a, shard, root, ctx);
  nlohmann::json j = {{"out", a.out},           {"shard", shard.label()}, {"cells", st.cells},
                      {"rendered", st.rendered}, {"skipped", st.skipped}, {"failed", st.failed},
                      {"seconds", st.seconds},
                      {"cells_per_second", st.seconds > 0 ? double(st.rendered + st.skipped) / st.seconds : 0.0}};
  if (a.shard.empty()) j["merge"] = merge_batch(root, ctx);
  if (a.json) return ctx.print_json(j);
  ctx.out << fmt::format("{}: shard {}: {} cells: {} rendered, {} unchanged, {} failed, in {:.1f} s\n", a.out,
                         shard.label(), st.cells, st.rendered, st.skipped, st.failed, st.seconds);
  if (a.shard.empty())
    ctx.out << fmt::format("{}: batch.json, contact.png, contact.html\n", a.out);
  else
    ctx.out << fmt::format("then, once every shard is done: lx batch --merge {}\n", a.out);
}

}  // namespace

void add_batch(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand("batch", "Render many cells to PNG, with batch.json and a contact sheet");
  auto a = std::make_shared<BatchArgs>();
  a->render.width = 640, a->render.height = 360;
  add_data_options(cmd, a->data);
  cmd->add_option("--cells", a->cells, "all, interiors, exteriors, or cell names and X,Y grids (repeatable)");
  cmd->add_option("-o,--out", a->out, "Output folder (cells/, batch.json, contact.png)");
  cmd->add_option("--merge", a->merge, "Only write batch.json and the contact sheet of DIR, after its shards");
  cmd->add_option("--shard", a->shard, "Render only share I of N (0 <= I < N), e.g. 0/4; then lx batch --merge DIR");
  add_render_options(cmd, a->render, false);
  cmd->add_flag("--json", a->json, "Print a summary as JSON");
  cmd->footer(
      "Examples:\n"
      "  lx batch --openmw-cfg openmw.cfg --cells interiors --out sheets\n"
      "  lx batch --openmw-cfg openmw.cfg --cells \"Balmora, Guild of Mages\" --cells -3,-2 --renderer trace --out two");
  cmd->callback([&ctx, a] { run_batch(*a, ctx); });
}

}  // namespace lx::cli
