// lxengine.Archive: a Morrowind BSA (bsa::Archive), mapped and indexed.
//
//   a = lxengine.Archive.open("Morrowind.bsa")
//   a.entries                 # [{'name', 'size', 'offset', 'hash'}] in table order
//   a.read("Meshes/x/Y.nif")  # bytes; any case, '/' or '\'
//
// Offsets are from the start of the file, as `lx bsa list` prints them.
#include <fmt/format.h>

#include "core/mapped_file.h"
#include "formats/bsa/archive.h"
#include "py_common.h"

namespace lx::python {

namespace {

struct PyArchive {
  bsa::Archive archive;
  CodePage cp;
  PyArchive(bsa::Archive a, CodePage c) : archive(std::move(a)), cp(c) {}
};

py::dict entry_dict(const PyArchive& a, const bsa::Entry& e) {
  py::dict d;
  d["name"] = text(e.name, a.cp);
  d["size"] = e.size;
  d["offset"] = a.archive.file_offset(e);
  d["hash"] = e.hash.value();
  return d;
}

const bsa::Entry& entry(const PyArchive& a, const std::string& name) {
  const bsa::Entry* e = a.archive.find(from_utf8(name, a.cp));
  if (!e) throw py::key_error(fmt::format("'{}' is not in {}", name, a.archive.name()));
  return *e;
}

}  // namespace

void bind_bsa(py::module_& m) {
  py::class_<PyArchive, std::shared_ptr<PyArchive>>(m, "Archive", "A Morrowind BSA archive (version 0x100)")
      .def_static(
          "open",
          [](const std::filesystem::path& path, const std::optional<std::string>& encoding) {
            CodePage cp = code_page(encoding);
            py::gil_scoped_release unlocked;  // mapping and checking the tables
            return std::make_shared<PyArchive>(bsa::Archive::load(path), cp);
          },
          py::arg("path"), py::arg("encoding") = py::none(),
          "Maps the archive and checks its tables. `encoding` is the code page of the entry names. Raises "
          "FormatError (with path and offset) for a bad archive, IoError (an OSError) when it cannot be read.")
      .def_static(
          "from_bytes",
          [](const py::handle& data, const std::string& name, const std::optional<std::string>& encoding) {
            CodePage cp = code_page(encoding);
            std::vector<uint8_t> bytes = buffer_bytes(data);
            py::gil_scoped_release unlocked;
            return std::make_shared<PyArchive>(bsa::Archive::from_bytes(std::move(bytes), name), cp);
          },
          py::arg("data"), py::arg("name") = "<bytes>", py::arg("encoding") = py::none())
      .def_property_readonly("name", [](const PyArchive& a) { return a.archive.name(); })
      .def_property_readonly(
          "entries",
          [](const PyArchive& a) {
            py::list out;
            for (const bsa::Entry& e : a.archive.entries()) out.append(entry_dict(a, e));
            return out;
          },
          "[{'name', 'size', 'offset', 'hash'}] in table order; offset from the file's start")
      .def("names",
           [](const PyArchive& a) {
             py::list out;
             for (const bsa::Entry& e : a.archive.entries()) out.append(text(e.name, a.cp));
             return out;
           })
      .def(
          "entry", [](const PyArchive& a, const std::string& name) { return entry_dict(a, entry(a, name)); },
          py::arg("name"), "The entry for a name (any case, '/' or '\\'); KeyError when absent")
      .def(
          "read", [](const PyArchive& a, const std::string& name) { return as_bytes(a.archive.bytes(entry(a, name))); },
          py::arg("name"), "An entry's bytes (any case, '/' or '\\'); KeyError when absent")
      .def_property_readonly(
          "warnings", [](const PyArchive& a) { return a.archive.warnings(); },
          "What the reader could live with: odd hashes, table order, repeated names")
      .def("__contains__",
           [](const PyArchive& a, const std::string& name) { return a.archive.contains(from_utf8(name, a.cp)); })
      .def("__len__", [](const PyArchive& a) { return a.archive.size(); })
      .def("__repr__", [](const PyArchive& a) {
        return fmt::format("<lxengine.Archive '{}': {} entries>", a.archive.name(), a.archive.size());
      });
}

}  // namespace lx::python
