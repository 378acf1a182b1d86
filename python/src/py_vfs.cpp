// lxengine.Vfs: data folders and BSA archives as one namespace of paths, with
// OpenMW's precedence (engine::open_vfs over vfs::Vfs).
//
//   v = lxengine.Vfs(data=["Data Files"])            # or openmw_cfg="openmw.cfg"
//   v.lookup("Meshes/x.nif")   # {'path', 'provider', 'kind', 'size'} or None
//   v.read("meshes\\x.nif")    # bytes
//   v.list("textures\\*.dds")  # the lookups of every match, sorted
#include <fmt/format.h>

#include "py_world.h"

namespace lx::python {

namespace {

std::string_view kind_name(vfs::ProviderKind k) { return k == vfs::ProviderKind::Folder ? "folder" : "archive"; }

// Keys as `lx vfs ls --json` has them.
py::dict file_dict(const PyVfs& v, const vfs::FileInfo& f) {
  const vfs::Provider& p = v.vfs().provider(f);
  py::dict d;
  d["path"] = text(f.path, v.cp());
  d["provider"] = p.name;
  d["kind"] = kind_name(p.kind);
  d["size"] = f.size;
  return d;
}

}  // namespace

engine::DataSources data_sources(const std::vector<std::filesystem::path>& data,
                                 const std::vector<std::string>& archives, const std::vector<std::string>& content,
                                 const std::optional<std::filesystem::path>& openmw_cfg,
                                 const std::optional<std::filesystem::path>& morrowind_ini,
                                 const std::optional<std::string>& encoding) {
  if (encoding) code_page(encoding);  // a ValueError now rather than an lx::Error later
  engine::DataSources s;
  for (const auto& d : data) s.data.push_back(d.string());
  s.archives = archives;
  s.content = content;
  if (openmw_cfg) s.openmw_cfg = openmw_cfg->string();
  if (morrowind_ini) s.morrowind_ini = morrowind_ini->string();
  if (encoding) s.encoding = *encoding;
  return s;
}

void warn_errors(const engine::Diagnostics& diag) {
  for (const std::string& e : diag.errors)
    if (PyErr_WarnEx(PyExc_RuntimeWarning, e.c_str(), 1) != 0) throw py::error_already_set();
}

void bind_vfs(py::module_& m) {
  py::class_<PyVfs, std::shared_ptr<PyVfs>>(m, "Vfs", "Data folders and BSA archives as one file namespace")
      .def(py::init([](const std::vector<std::filesystem::path>& data, const std::vector<std::string>& archives,
                       const std::vector<std::string>& content, const std::optional<std::filesystem::path>& openmw_cfg,
                       const std::optional<std::filesystem::path>& morrowind_ini,
                       const std::optional<std::string>& encoding) {
             engine::DataSources s = data_sources(data, archives, content, openmw_cfg, morrowind_ini, encoding);
             auto state = std::make_shared<WorldState>();
             {
               py::gil_scoped_release unlocked;  // indexing folders and archives: file system work only
               state->lw.vfs = std::make_unique<vfs::Vfs>(engine::open_vfs(s, state->diag));
               state->lw.encoding = engine::code_page_of(*state->lw.vfs);
             }
             warn_errors(state->diag);
             return std::make_shared<PyVfs>(PyVfs{state});
           }),
           py::kw_only(), py::arg("data") = std::vector<std::filesystem::path>{},
           py::arg("archives") = std::vector<std::string>{}, py::arg("content") = std::vector<std::string>{},
           py::arg("openmw_cfg") = py::none(), py::arg("morrowind_ini") = py::none(), py::arg("encoding") = py::none(),
           "`data`: folders, later wins; `archives`: BSA names in them (default every *.bsa at their top), later "
           "wins; loose files win over archives. openmw_cfg / morrowind_ini come first, the lists after them. "
           "Folders or archives that cannot be read give a RuntimeWarning and are left out.")
      .def(
          "lookup",
          [](const PyVfs& v, const std::string& path) -> py::object {
            auto f = v.vfs().find(from_utf8(path, v.cp()));
            if (!f) return py::none();
            return file_dict(v, *f);
          },
          py::arg("path"),
          "Where a path (any case, '/' or '\\') comes from: {'path', 'provider', 'kind', 'size'}, or None")
      .def("exists", [](const PyVfs& v, const std::string& path) { return v.vfs().exists(from_utf8(path, v.cp())); })
      .def("__contains__",
           [](const PyVfs& v, const std::string& path) { return v.vfs().exists(from_utf8(path, v.cp())); })
      .def(
          "read",
          [](const PyVfs& v, const std::string& path) {
            std::string key = from_utf8(path, v.cp());
            if (!v.vfs().exists(key)) throw py::key_error(fmt::format("'{}' is not in the VFS", path));
            vfs::FileData data = v.vfs().read(key);
            return as_bytes(data.bytes);
          },
          py::arg("path"), "A file's bytes; KeyError when no folder or archive has it")
      .def(
          "list",
          [](const PyVfs& v, const std::string& glob) {
            py::list out;
            for (const vfs::FileInfo& f : v.vfs().list(from_utf8(glob, v.cp()))) out.append(file_dict(v, f));
            return out;
          },
          py::arg("glob") = "*", "Every path matching the glob ('*' crosses '\\'; any case), sorted")
      .def(
          "resolve_texture",
          [](const PyVfs& v, const std::string& name) -> py::object {
            auto r = v.vfs().resolve_texture(from_utf8(name, v.cp()));
            if (!r) return py::none();
            return text(*r, v.cp());
          },
          py::arg("name"), "A texture name from a NIF or plugin, resolved as the game does (.tga -> .dds...), or None")
      .def_property_readonly(
          "providers",
          [](const PyVfs& v) {
            py::list out;
            for (const vfs::Provider& p : v.vfs().providers()) {
              py::dict d;
              d["kind"] = kind_name(p.kind);
              d["name"] = p.name;
              d["path"] = p.path;
              out.append(d);
            }
            return out;
          },
          "The folders and archives, lowest precedence first")
      .def_property_readonly(
          "content",
          [](const PyVfs& v) {
            py::list out;
            for (const vfs::ContentFile& c : v.vfs().content())
              out.append(py::make_tuple(c.name, c.path.empty() ? py::object(py::none()) : py::cast(c.path)));
            return out;
          },
          "[(name, path or None)]: the load order, and where each plugin was found")
      .def_property_readonly("encoding", [](const PyVfs& v) { return std::string(code_page_name(v.cp())); })
      .def_property_readonly("warnings", [](const PyVfs& v) { return v.state->diag.warnings; })
      .def_property_readonly("errors", [](const PyVfs& v) { return v.state->diag.errors; })
      .def("__len__", [](const PyVfs& v) { return v.vfs().size(); })
      .def("__repr__", [](const PyVfs& v) {
        return fmt::format("<lxengine.Vfs: {} files from {} providers>", v.vfs().size(), v.vfs().providers().size());
      });
}

}  // namespace lx::python
