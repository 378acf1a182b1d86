// lxengine.World and lxengine.Scene: the load order merged (engine::load_world)
// and a cell built into an engine-neutral scene (tes3::build_cell), with the
// scene's arrays handed to NumPy.
//
//   w = lxengine.World(openmw_cfg="openmw.cfg")      # no arguments: the sample data set
//   w.cells()                                        # as `lx cells --json`
//   s = w.scene("Lx Sample Hall")                    # or (x, y), or "x,y"
//   s.meshes[0]["positions"], s.instances["transform"], s.lights["position"]
#include "py_world.h"

#include <fmt/format.h>

#include "core/strings.h"
#include "formats/esm/decode.h"
#include "formats/esm/light.h"
#include "py_esm_fields.h"

namespace lx::python {

namespace {

// glm is column-major (m[column][row]); NumPy users expect m[row, column],
// with `m @ [x, y, z, 1]` mapping mesh space to world space.
void put_mat4(float* out, const glm::mat4& m) {
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out[r * 4 + c] = m[c][r];
}

py::tuple vec(const glm::vec3& v) { return py::make_tuple(v.x, v.y, v.z); }

// A World and the Vfs it hands out (world.vfs) share one WorldState.
struct PyWorld {
  WorldPtr state;
};

py::list cells(const PyWorld& pw) {
  const tes3::World& w = *pw.state->lw.world;
  CodePage cp = pw.state->lw.encoding;
  py::list out;
  for (const tes3::MergedCell* c : w.cells()) {
    size_t lights = 0;
    for (const auto& [k, r] : c->refs)
      if (auto f = w.find_object(r.ref.id); f && f->record.type() == esm::Light::kType) ++lights;
    py::dict d;
    d["name"] = text(c->label(), cp);  // an interior's name; "(x,y)" and region for exteriors
    d["id"] = text(c->header.name, cp);
    d["grid"] = c->interior() ? py::object(py::none()) : py::object(py::make_tuple(c->header.grid_x, c->header.grid_y));
    d["interior"] = c->interior();
    d["region"] = c->header.region.empty() ? py::object(py::none()) : py::object(text(c->header.region, cp));
    d["references"] = c->refs.size();
    d["lights"] = lights;
    out.append(d);
  }
  return out;
}

std::string cell_text(const py::object& cell) {
  if (py::isinstance<py::str>(cell)) return cell.cast<std::string>();
  if (py::isinstance<py::sequence>(cell) && py::len(cell) == 2) {
    auto seq = cell.cast<py::sequence>();
    return fmt::format("{},{}", seq[0].cast<int32_t>(), seq[1].cast<int32_t>());
  }
  throw py::type_error("a cell is an interior's name, an exterior's (x, y), or \"x,y\"");
}

std::shared_ptr<PyScene> build_scene(const PyWorld& pw, const py::object& cell, int radius, float time) {
  if (radius < 0) throw py::value_error("radius is 0 or more");
  auto out = std::make_shared<PyScene>();
  out->state = pw.state;
  tes3::BuildOptions bo;
  bo.radius = radius;
  bo.time = time;
  std::string name = cell.is_none() ? std::string() : cell_text(cell);
  WorldState& st = *pw.state;
  {
    // Models are parsed (and cached in st.models, which is thread-safe) and
    // the scene is assembled without touching Python.
    py::gil_scoped_release unlocked;
    tes3::CellSpec spec = engine::cell_spec_of(name, st.lw);
    out->scene = tes3::build_cell(*st.lw.world, *st.lw.vfs, *st.models, spec, bo, out->report);
  }
  return out;
}

py::dict mesh_dict(const scene::Mesh& m) {
  py::dict d;
  d["name"] = m.name;
  d["positions"] = array2d<float>(m.positions, 3);
  d["normals"] = array2d<float>(m.normals, 3);
  d["colors"] = array2d<float>(m.colors, 4);
  py::list uvs;
  for (const auto& set : m.uvs) uvs.append(array2d<float>(set, 2));
  d["uvs"] = uvs;
  d["indices"] = array2d<uint32_t>(m.indices, 3);
  return d;
}

const char* const kSlots[scene::kTextureSlots] = {"base", "dark",   "detail", "gloss",  "glow",
                                                  "bump", "decal0", "decal1", "decal2", "decal3"};

py::dict material_dict(const scene::Material& m, const scene::Scene& s) {
  py::dict d;
  d["name"] = m.name;
  d["diffuse"] = vec(m.diffuse);
  d["ambient"] = vec(m.ambient);
  d["emissive"] = vec(m.emissive);
  d["specular"] = vec(m.specular);
  d["alpha"] = m.alpha;
  d["alpha_mode"] = m.alpha_mode == scene::AlphaMode::Opaque ? "opaque"
                    : m.alpha_mode == scene::AlphaMode::Test ? "test"
                                                             : "blend";
  d["two_sided"] = m.two_sided;
  py::dict tex;
  for (size_t i = 0; i < scene::kTextureSlots; ++i) {
    int t = m.textures[i].texture;
    if (t >= 0 && static_cast<size_t>(t) < s.textures.size()) tex[kSlots[i]] = s.textures[t].name;
  }
  d["textures"] = tex;  // slot -> VFS path
  return d;
}

// Per-instance values as parallel arrays: a cell has hundreds of instances,
// and a (N, 4, 4) array is what a NumPy user wants to multiply with.
py::dict instances_dict(const scene::Scene& s) {
  size_t n = s.instances.size();
  py::array_t<int32_t> mesh(n), material(n), overlay(n);
  py::array_t<bool> placeholder(n);
  py::array_t<float> xf({n, size_t{4}, size_t{4}});
  py::list source;
  for (size_t i = 0; i < n; ++i) {
    const scene::Instance& in = s.instances[i];
    mesh.mutable_at(i) = in.mesh;
    material.mutable_at(i) = in.material;
    overlay.mutable_at(i) = in.overlay_of;
    placeholder.mutable_at(i) = in.placeholder;
    put_mat4(xf.mutable_data() + i * 16, in.transform);
    source.append(in.source);
  }
  py::dict d;
  d["mesh"] = mesh;
  d["material"] = material;
  d["transform"] = xf;
  d["overlay_of"] = overlay;
  d["placeholder"] = placeholder;
  d["source"] = source;
  return d;
}

py::dict lights_dict(const scene::Scene& s) {
  size_t n = s.lights.size();
  py::array_t<float> pos({n, size_t{3}}), color({n, size_t{3}}), radius(n);
  py::array_t<bool> negative(n);
  py::list names;
  for (size_t i = 0; i < n; ++i) {
    const scene::PointLight& l = s.lights[i];
    std::memcpy(pos.mutable_data() + i * 3, &l.position, 12);
    std::memcpy(color.mutable_data() + i * 3, &l.color, 12);
    radius.mutable_at(i) = l.radius;
    negative.mutable_at(i) = l.flags.negative;
    names.append(l.name);
  }
  py::dict d;
  d["position"] = pos;
  d["color"] = color;  // 0..1
  d["radius"] = radius;
  d["negative"] = negative;
  d["name"] = names;
  return d;
}

py::dict report_dict(const tes3::BuildReport& r, CodePage cp) {
  py::list models;
  for (const tes3::MissingModel& m : r.missing_models) {
    py::dict d;
    d["path"] = text(m.path, cp);
    d["cell"] = text(m.cell, cp);
    d["references"] = m.references;
    d["error"] = m.error;
    models.append(d);
  }
  py::dict textures, ids;
  for (const auto& [t, n] : r.missing_textures) textures[text(t, cp)] = n;
  for (const auto& [t, n] : r.unresolved_ids) ids[text(t, cp)] = n;
  py::dict d;
  d["cell"] = text(r.cell, cp);
  d["references"] = r.references;
  d["skipped"] = r.skipped;
  d["missing_models"] = models;
  d["missing_textures"] = textures;
  d["unresolved_ids"] = ids;
  d["warnings"] = r.warnings;
  return d;
}

}  // namespace

void bind_world(py::module_& m) {
  py::class_<PyWorld, std::shared_ptr<PyWorld>>(m, "World", "A load order merged as the game merges it")
      .def(py::init([](const std::vector<std::filesystem::path>& data, const std::vector<std::string>& content,
                       const std::vector<std::string>& archives, const std::optional<std::filesystem::path>& openmw_cfg,
                       const std::optional<std::filesystem::path>& morrowind_ini,
                       const std::optional<std::string>& encoding) {
             engine::DataSources s = data_sources(data, archives, content, openmw_cfg, morrowind_ini, encoding);
             auto state = std::make_shared<WorldState>();
             {
               py::gil_scoped_release unlocked;
               state->lw = engine::load_world(s, state->diag);
               state->models = std::make_unique<tes3::ModelLibrary>(*state->lw.vfs);
             }
             warn_errors(state->diag);
             return std::make_shared<PyWorld>(PyWorld{state});
           }),
           py::kw_only(), py::arg("data") = std::vector<std::filesystem::path>{},
           py::arg("content") = std::vector<std::string>{}, py::arg("archives") = std::vector<std::string>{},
           py::arg("openmw_cfg") = py::none(), py::arg("morrowind_ini") = py::none(), py::arg("encoding") = py::none(),
           "The data as Vfs() takes it, and `content`: plugins in load order. With no argument at all, lxengine's "
           "sample data set (written on first use). Plugins that cannot be read give a RuntimeWarning and are "
           "merged without.")
      .def_property_readonly("vfs", [](const PyWorld& w) { return std::make_shared<PyVfs>(PyVfs{w.state}); })
      .def_property_readonly("encoding",
                             [](const PyWorld& w) { return std::string(code_page_name(w.state->lw.encoding)); })
      .def_property_readonly(
          "sample", [](const PyWorld& w) { return w.state->lw.sample; },
          "True when no data was named and the sample data set stands in")
      .def_property_readonly(
          "plugins",
          [](const PyWorld& w) {
            std::vector<std::string> names;
            for (const esm::Plugin& p : w.state->lw.world->plugins()) names.push_back(p.name());
            return names;
          },
          "The plugins merged, in load order")
      .def_property_readonly("warnings", [](const PyWorld& w) { return w.state->diag.warnings; })
      .def_property_readonly("errors", [](const PyWorld& w) { return w.state->diag.errors; })
      .def_property_readonly(
          "missing_masters", [](const PyWorld& w) { return w.state->lw.world->missing_masters(); },
          "[(plugin, master)] for each master no earlier plugin provides")
      .def("cells", &cells,
           "Every cell, interiors by name then exteriors by grid: {'name', 'id', 'grid', 'interior', 'region', "
           "'references', 'lights'} (name, grid, interior, references and lights as `lx cells --json`)")
      .def(
          "record",
          [](const PyWorld& w, const std::string& type, const std::string& id) -> py::object {
            esm::FourCC t;
            if (!esm::FourCC::parse(type, t)) throw py::value_error("a record type is four characters: '" + type + "'");
            CodePage cp = w.state->lw.encoding;
            auto f = w.state->lw.world->find(t, from_utf8(id, cp));
            if (!f) return py::none();
            const esm::Plugin& plugin = w.state->lw.world->plugins()[f->file];
            py::dict d;
            d["type"] = type;
            d["id"] = text(f->record.id(), cp);
            d["plugin"] = plugin.name();
            d["offset"] = f->record.offset();
            auto typed = with_file(plugin.name(), [&] { return esm::decode(f->record); });
            d["fields"] = typed ? py::object(typed_fields(*typed, cp)) : py::object(py::none());
            return d;
          },
          py::arg("type"), py::arg("id"),
          "The winning record of a type and ID after the merge, as {'type', 'id', 'plugin', 'offset', 'fields'}, "
          "or None when absent or deleted")
      .def("scene", &build_scene, py::arg("cell") = py::none(), py::kw_only(), py::arg("radius") = 0,
           py::arg("time") = 0.0f,
           "Builds a cell into a Scene: an interior's name (any case), an exterior's (x, y) or \"x,y\"; None is the "
           "sample hall (sample data only). `radius`: exteriors, the cells this many steps around too. `time`: "
           "seconds since the cell loaded, for particle systems. Raises lxengine.Error for an unknown cell.");

  py::class_<PyScene, std::shared_ptr<PyScene>>(m, "Scene", "A built cell: meshes, materials, instances, lights")
      .def_property_readonly("name", [](const PyScene& s) { return text(s.scene.name, s.state->lw.encoding); })
      .def_property_readonly(
          "meshes",
          [](const PyScene& s) {
            py::list out;
            for (const scene::Mesh& m : s.scene.meshes) out.append(mesh_dict(m));
            return out;
          },
          "[{'name', 'positions' (N,3) float32, 'normals', 'colors' (N,4), 'uvs' [(N,2)], "
          "'indices' (M,3) uint32}] in mesh space")
      .def_property_readonly("materials",
                             [](const PyScene& s) {
                               py::list out;
                               for (const scene::Material& m : s.scene.materials) out.append(material_dict(m, s.scene));
                               return out;
                             })
      .def_property_readonly(
          "textures",
          [](const PyScene& s) {
            std::vector<std::string> out;
            for (const auto& t : s.scene.textures) out.push_back(t.name);
            return out;
          },
          "The VFS paths of the textures the materials use")
      .def_property_readonly(
          "instances", [](const PyScene& s) { return instances_dict(s.scene); },
          "Parallel arrays: 'mesh', 'material' (int32), 'transform' (N,4,4) float32 row-major, "
          "mesh to world; 'overlay_of', 'placeholder', 'source'")
      .def_property_readonly(
          "lights", [](const PyScene& s) { return lights_dict(s.scene); },
          "Parallel arrays: 'position' (L,3), 'color' (L,3) 0..1, 'radius' (L,), 'negative', 'name'")
      .def_property_readonly("particle_systems", [](const PyScene& s) { return s.scene.particles.size(); })
      .def_property_readonly(
          "bounds",
          [](const PyScene& s) {
            scene::Bounds b = s.scene.bounds();
            py::array_t<float> a({2, 3});
            if (b.empty()) {
              std::fill(a.mutable_data(), a.mutable_data() + 6, std::numeric_limits<float>::quiet_NaN());
            } else {
              std::memcpy(a.mutable_data(), &b.min, 12);
              std::memcpy(a.mutable_data() + 3, &b.max, 12);
            }
            return a;
          },
          "[[min x, y, z], [max x, y, z]] over every instance, world units")
      .def_property_readonly("triangle_count", [](const PyScene& s) { return s.scene.triangle_count(); })
      .def_property_readonly("environment",
                             [](const PyScene& s) {
                               const scene::Environment& e = s.scene.environment;
                               py::dict d;
                               d["interior"] = e.interior;
                               d["ambient"] = vec(e.ambient);
                               d["sun_color"] = vec(e.sun_color);
                               d["sun_direction"] = vec(e.sun_direction);
                               d["fog"] = e.fog;
                               d["fog_color"] = vec(e.fog_color);
                               d["water_height"] =
                                   e.water_height ? py::object(py::float_(*e.water_height)) : py::object(py::none());
                               return d;
                             })
      .def_property_readonly(
          "report", [](const PyScene& s) { return report_dict(s.report, s.state->lw.encoding); },
          "What the build could not place: missing models and textures, unresolved IDs")
      .def("__repr__", [](const PyScene& s) {
        return fmt::format("<lxengine.Scene '{}': {} meshes, {} instances, {} lights>",
                           to_utf8(s.scene.name, s.state->lw.encoding), s.scene.meshes.size(), s.scene.instances.size(),
                           s.scene.lights.size());
      });
}

}  // namespace lx::python
