#include "tes3/cell_builder.h"

#include <fmt/format.h>

#include <charconv>
#include <glm/gtc/matrix_transform.hpp>

#include "core/error.h"
#include "core/strings.h"
#include "formats/esm/cell.h"
#include "formats/esm/light.h"
#include "formats/esm/object.h"
#include "tes3/terrain.h"
#include "vfs/vfs.h"

namespace lx::tes3 {

CellSpec CellSpec::parse(std::string_view text) {
  CellSpec s;
  s.name = std::string(text);
  size_t comma = text.find(',');
  if (comma != std::string_view::npos) {
    auto num = [](std::string_view t, int32_t& out) {
      while (!t.empty() && t.front() == ' ') t.remove_prefix(1);
      while (!t.empty() && t.back() == ' ') t.remove_suffix(1);
      auto r = std::from_chars(t.data(), t.data() + t.size(), out);
      return r.ec == std::errc() && r.ptr == t.data() + t.size();
    };
    int32_t x, y;
    if (num(text.substr(0, comma), x) && num(text.substr(comma + 1), y)) s.grid = {{x, y}};
  }
  return s;
}

std::string CellSpec::label() const {
  return grid ? fmt::format("({},{})", grid->first, grid->second) : name;
}

glm::mat4 reference_transform(const esm::Transform& t, float scale, bool z_only) {
  glm::mat4 m = glm::translate(glm::mat4(1.0f), {t.pos[0], t.pos[1], t.pos[2]});
  if (!z_only) {
    m = glm::rotate(m, -t.rot[0], {1, 0, 0});
    m = glm::rotate(m, -t.rot[1], {0, 1, 0});
  }
  m = glm::rotate(m, -t.rot[2], {0, 0, 1});
  return glm::scale(m, glm::vec3(scale));
}

namespace {

bool hidden_marker(std::string_view id) {
  for (std::string_view m : {"prisonmarker", "divinemarker", "templemarker", "northmarker"})
    if (iequals(id, m)) return true;
  return false;
}

glm::vec3 rgb(uint32_t c) {
  return {(c & 0xFF) / 255.0f, ((c >> 8) & 0xFF) / 255.0f, ((c >> 16) & 0xFF) / 255.0f};
}

void interior_environment(const esm::Cell& c, scene::Environment& env) {
  env.interior = true;
  if (c.ambient) {
    env.ambient = rgb(c.ambient->ambient);
    env.sun_color = rgb(c.ambient->sunlight);
    env.fog_color = rgb(c.ambient->fog);
    float density = c.ambient->fog_density;
    env.fog = density > 0.0f;
    // OpenMW: linear fog from viewDistance * (1 - density) to viewDistance.
    env.fog_end = 7168.0f;
    env.fog_start = 7168.0f * (1.0f - std::clamp(density, 0.0f, 1.0f));
  }
  if ((c.flags & esm::cell_flags::kHasWater) && c.water_height && std::isfinite(*c.water_height))
    env.water_height = *c.water_height;
}

void exterior_environment(scene::Environment& env) {
  // A clear noon: Morrowind's weather colours live in Morrowind.ini, not the
  // plugin, so exteriors get a fixed daylight.
  env.interior = false;
  env.ambient = {0.38f, 0.40f, 0.45f};
  env.sun_color = {0.85f, 0.80f, 0.70f};
  env.sun_direction = {0.35f, -0.45f, 0.82f};
  env.fog = true;
  env.fog_color = {0.65f, 0.72f, 0.80f};
  env.fog_start = 12000.0f;
  env.fog_end = 30000.0f;
  env.water_height = 0.0f;  // exterior cells always have water at sea level
}

// Instances [first, end) become one scene::Object (a terrain block, water).
void tag_new_instances(scene::Scene& scene, size_t first, std::string name,
                       std::vector<std::pair<std::string, std::string>> tags) {
  if (first == scene.instances.size()) return;
  scene.objects.push_back({std::move(name), std::move(tags)});
  for (size_t i = first; i < scene.instances.size(); ++i)
    scene.instances[i].object = static_cast<int>(scene.objects.size()) - 1;
}

struct Builder {
  const World& world;
  const vfs::Vfs& vfs;
  SceneModels models;
  scene::Scene& scene;
  const BuildOptions& options;
  BuildReport& report;
  std::map<std::string, MissingModel> missing;

  void add_ref(const MergedRef& mr, const std::string& cell_label) {
    const esm::CellRef& ref = mr.ref;
    if (hidden_marker(ref.id)) {
      ++report.skipped;
      return;
    }
    auto base = world.find_object(ref.id);
    if (!base) {
      ++report.skipped;
      ++report.unresolved_ids[to_lower(ref.id)];
      report.warnings.push_back(fmt::format("{}: reference {} names '{}', which no loaded plugin defines",
                                            cell_label, ref.ref_num.index, printable(ref.id)));
      return;
    }
    const esm::Plugin& plugin = world.plugins()[base->file];
    esm::FourCC type = base->record.type();
    bool z_only = type == esm::FourCC("NPC_") || type == esm::FourCC("CREA");
    glm::mat4 xf = reference_transform(ref.pos, ref.effective_scale(), z_only);

    std::string model;
    std::optional<esm::Light> light;
    if (type == esm::Light::kType) {
      light = plugin.load<esm::Light>(base->record);
      model = light->model;
    } else {
      model = plugin.load<esm::Object>(base->record).model;
    }
    if (model.empty() && !light) {
      ++report.skipped;  // an NPC built from body parts, or a record without a mesh
      return;
    }
    int object = add_object(mr, type, cell_label);
    const ParsedModel* parsed = nullptr;
    if (!model.empty()) {
      std::string path = vfs::Vfs::resolve_mesh(model);
      const PlacedModel& placed = models.place(path);
      parsed = placed.model;
      if (parsed && parsed->ok() && !placed.drawable()) {
        // Read, with nothing to draw: editor markers, models of collision
        // or empty nodes alone. OpenMW draws nothing for them either
        // (components/nifosg/nifloader.cpp skips RootCollisionNode and
        // EditorMarker subtrees), so no placeholder, and lx check agrees
        // that nothing is missing.
      } else if (!parsed || !parsed->ok()) {
        MissingModel& m = missing[path];
        m.path = path;
        m.cell = cell_label;
        ++m.references;
        if (parsed && !parsed->ok()) m.error = parsed->error;
        auto [mesh, mat] = models.placeholder();
        scene.instances.push_back({mesh, mat, xf, ref.id, true, -1, object});
      } else {
        for (auto [mesh, mat] : placed.parts) scene.instances.push_back({mesh, mat, xf, ref.id, false, -1, object});
        models.add_particles(placed, xf, ref.id);
      }
    }
    if (light) {
      add_light(*light, xf, parsed);
      scene.lights.back().object = object;
    }
    ++report.references;
  }

  // The reference as a scene::Object, for the tools that map what they
  // show back to the plugins (lx export's node names and extras). Tags:
  // base (the record ID), type (its FourCC), cell, refnum (the index in
  // the file that created the reference), content_file (that file) and
  // file (the one whose block this is: the last to edit it).
  int add_object(const MergedRef& mr, esm::FourCC type, const std::string& cell_label) {
    const auto& plugins = world.plugins();
    std::string creator;
    if (mr.key.from_missing_master()) {
      size_t master = mr.key.master();
      const auto& masters = plugins[mr.key.naming_file()].header().masters;
      creator = master >= 1 && master <= masters.size() ? masters[master - 1].name : "";
    } else if (mr.key.file < plugins.size()) {
      creator = plugins[mr.key.file].name();
    }
    scene::Object o;
    o.name = mr.ref.id;
    o.tags = {{"base", mr.ref.id},
              {"type", type.str()},
              {"cell", cell_label},
              {"refnum", std::to_string(mr.ref.ref_num.index)},
              {"content_file", creator},
              {"file", mr.file < plugins.size() ? plugins[mr.file].name() : ""}};
    scene.objects.push_back(std::move(o));
    return static_cast<int>(scene.objects.size()) - 1;
  }

  void add_light(const esm::Light& l, const glm::mat4& xf, const ParsedModel* model) {
    scene::PointLight p;
    p.name = l.id;
    glm::vec3 local = (model && model->ok() && model->attach_light) ? *model->attach_light : glm::vec3(0.0f);
    p.position = glm::vec3(xf * glm::vec4(local, 1.0f));
    p.color = rgb(l.color);
    p.radius = static_cast<float>(l.radius);
    p.flags.negative = l.has(esm::light_flags::kNegative);
    p.flags.flicker = l.has(esm::light_flags::kFlicker);
    p.flags.flicker_slow = l.has(esm::light_flags::kFlickerSlow);
    p.flags.pulse = l.has(esm::light_flags::kPulse);
    p.flags.pulse_slow = l.has(esm::light_flags::kPulseSlow);
    p.flags.off_by_default = l.has(esm::light_flags::kOffByDefault);
    p.flags.fire = l.has(esm::light_flags::kFire);
    p.emitter_radius = options.default_light_size;
    if (model && model->ok() && !model->bounds.empty()) {
      // The flame is a fraction of the model; a quarter of its largest side,
      // kept to a sensible range, stands for the emitting sphere.
      glm::vec3 e = model->bounds.extent();
      float scale = glm::length(glm::vec3(xf[0]));
      p.emitter_radius = std::clamp(0.25f * std::max({e.x, e.y, e.z}) * scale, 2.0f, 32.0f);
    }
    scene.lights.push_back(p);
  }
};

}  // namespace

scene::Scene build_cell(const World& world, const vfs::Vfs& vfs, ModelLibrary& library, const CellSpec& spec,
                        const BuildOptions& options, BuildReport& report) {
  scene::Scene scene;
  Builder b{world, vfs, SceneModels(scene, library, vfs, options.time), scene, options, report, {}};

  std::vector<const MergedCell*> cells;
  GridRange around, ground;
  if (spec.grid) {
    auto [gx, gy] = *spec.grid;
    around = options.cells.value_or(GridRange{gx - options.radius, gy - options.radius, gx + options.radius, gy + options.radius});
    ground = options.terrain.value_or(around);
    for (int y = around.y0; y <= around.y1; ++y)
      for (int x = around.x0; x <= around.x1; ++x)
        if (const MergedCell* c = world.exterior(x, y)) cells.push_back(c);
    if (cells.empty() && !world.land(gx, gy))
      throw Error(fmt::format("no exterior cell at {},{}", gx, gy));
    exterior_environment(scene.environment);
    scene.name = spec.label();
  } else {
    const MergedCell* c = world.interior(spec.name);
    if (!c) throw Error(fmt::format("no interior cell named '{}'", spec.name));
    cells.push_back(c);
    interior_environment(c->header, scene.environment);
    scene.name = c->header.name;
  }
  report.cell = scene.name;

  size_t total = 0, done = 0;
  for (const MergedCell* c : cells) total += c->refs.size();
  if (options.progress) options.progress(0, total);
  for (const MergedCell* c : cells)
    for (const auto& [key, ref] : c->refs) {
      b.add_ref(ref, c->label());
      if (options.progress) options.progress(++done, total);
    }

  if (spec.grid) {
    for (int y = ground.y0; y <= ground.y1; ++y)
      for (int x = ground.x0; x <= ground.x1; ++x) {
        std::string grid = fmt::format("{},{}", x, y);
        size_t first = scene.instances.size();
        add_terrain(world, x, y, b.models, scene);
        tag_new_instances(scene, first, "LAND " + grid, {{"type", "LAND"}, {"grid", grid}});
        glm::vec2 mn(x * esm::kLandCellSize, y * esm::kLandCellSize);
        first = scene.instances.size();
        add_water(scene, mn, mn + glm::vec2(esm::kLandCellSize), 0.0f);
        tag_new_instances(scene, first, "water " + grid, {{"type", "water"}, {"grid", grid}});
      }
  } else if (scene.environment.water_height) {
    scene::Bounds bb = scene.bounds();
    size_t first = scene.instances.size();
    if (!bb.empty()) add_water(scene, glm::vec2(bb.min), glm::vec2(bb.max), *scene.environment.water_height);
    tag_new_instances(scene, first, "water", {{"type", "water"}, {"cell", scene.name}});
  }

  for (auto& [path, m] : b.missing) report.missing_models.push_back(m);
  report.missing_textures = b.models.missing_textures();
  return scene;
}

}  // namespace lx::tes3
