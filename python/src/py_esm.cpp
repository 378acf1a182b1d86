// lxengine.Plugin and lxengine.Record: a TES3 plugin's index (esm::Plugin) and
// views of its records.
//
//   p = lxengine.Plugin.open("OAAB_Data.esm")
//   p.author, p.masters, len(p), p.types          # header and counts
//   for r in p: ...                               # every record after TES3
//   p.records("LIGH"), p.record("LIGH", "torch")  # by type, by type and ID
//   r.fields                                      # decoded (None without a decoder)
//   r.subrecords                                  # [(tag, bytes)], always
//
// A Record holds a reference to its plugin, so the mapped file stays alive
// while any record does; nothing is decoded until `fields` is asked for.
#include <fmt/format.h>

#include <memory>

#include "core/error.h"
#include "core/mapped_file.h"
#include "core/strings.h"
#include "formats/esm/decode.h"
#include "py_common.h"
#include "py_esm_fields.h"

namespace lx::python {

namespace {

using namespace lx::esm;

struct PyPlugin {
  Plugin plugin;
  CodePage cp;
  PyPlugin(Plugin p, CodePage c) : plugin(std::move(p)), cp(c) {}
};
using PluginPtr = std::shared_ptr<PyPlugin>;

struct PyRecord {
  PluginPtr owner;
  RecordView view;
};

FourCC parse_type(const std::string& s) {
  FourCC t;
  if (!FourCC::parse(s, t))
    throw py::value_error("a record type is four characters, such as CELL or NPC_: '" + s + "'");
  return t;
}

py::object record_id(const PyRecord& r) {
  if (!r.view.has_id()) return py::none();
  return text(r.view.id(), r.owner->cp);
}

py::object fields(const PyRecord& r) {
  std::optional<TypedRecord> typed = with_file(r.owner->plugin.name(), [&] { return decode(r.view); });
  if (!typed) return py::none();
  return typed_fields(*typed, r.owner->cp);
}

py::list subrecords(const PyRecord& r) {
  py::list out;
  // for_each_subrecord adds the record and subrecord to any error's context;
  // with_file then names the plugin.
  with_file(r.owner->plugin.name(), [&] {
    for_each_subrecord(
        r.view, [&](const Subrecord& s) { out.append(py::make_tuple(printable(s.tag.str()), as_bytes(s.data))); });
  });
  return out;
}

// The record as one dict, shaped like an element of `lx esm dump --json`:
// "fields" when the type has a decoder, else "subrecords" with their bytes.
py::dict to_dict(const PyRecord& r) {
  py::dict d;
  d["type"] = printable(r.view.type().str());
  d["id"] = record_id(r);
  d["offset"] = r.view.offset();
  d["size"] = r.view.size();
  d["flags"] = r.view.flags();
  d["subrecord_count"] = r.view.subrecord_count();
  py::object f = fields(r);
  if (!f.is_none()) {
    d["fields"] = f;
  } else {
    py::list subs;
    for (py::handle s : subrecords(r)) {
      py::dict e;
      e["tag"] = s[py::int_(0)];
      e["data"] = s[py::int_(1)];
      subs.append(e);
    }
    d["subrecords"] = subs;
  }
  return d;
}

std::string repr(const PyRecord& r) {
  std::string id = r.view.has_id() ? " '" + to_utf8(r.view.id(), r.owner->cp) + "'" : "";
  return fmt::format("<lxengine.Record {}{} at 0x{:X}, {} bytes>", printable(r.view.type().str()), id, r.view.offset(),
                     r.view.size());
}

// Iterates record indices lazily: a Morrowind-sized plugin has about a
// million records, and a list of them all up front would be most of the
// cost of a loop that looks at a few.
struct RecordIter {
  PluginPtr owner;
  size_t i = 0;
};

// Indexing checks every subrecord header of the file (tens of milliseconds for
// a Morrowind-sized one) and needs nothing of Python's: other threads may run.
PluginPtr open_plugin(const std::filesystem::path& path, const std::optional<std::string>& encoding) {
  CodePage cp = code_page(encoding);
  py::gil_scoped_release unlocked;
  return std::make_shared<PyPlugin>(Plugin::open(path, cp), cp);
}

PluginPtr plugin_from_bytes(const py::handle& data, const std::string& name,
                            const std::optional<std::string>& encoding) {
  CodePage cp = code_page(encoding);
  MappedFile file = MappedFile::from_bytes(buffer_bytes(data), name);
  py::gil_scoped_release unlocked;
  return std::make_shared<PyPlugin>(Plugin::load(std::move(file), cp), cp);
}

}  // namespace

void bind_esm(py::module_& m) {
  py::class_<PyRecord>(m, "Record", "One record of a plugin: header values, decoded fields, subrecords")
      .def_property_readonly(
          "type", [](const PyRecord& r) { return printable(r.view.type().str()); }, "Four characters: 'CELL', 'NPC_'")
      .def_property_readonly("id", &record_id,
                             "NAME (INAM for INFO, the SCHD name for SCPT); None for records without one (LAND)")
      .def_property_readonly(
          "index",
          [](const PyRecord& r) -> py::object {
            auto i = r.view.index_id();
            if (!i || (r.view.type() != FourCC("SKIL") && r.view.type() != FourCC("MGEF"))) return py::none();
            return py::int_(*i);
          },
          "INDX of SKIL and MGEF (keyed by number); None otherwise")
      .def_property_readonly(
          "offset", [](const PyRecord& r) { return r.view.offset(); }, "File offset of the 16-byte record header")
      .def_property_readonly(
          "size", [](const PyRecord& r) { return r.view.size(); }, "Data size after the header")
      .def_property_readonly("flags", [](const PyRecord& r) { return r.view.flags(); })
      .def_property_readonly("subrecord_count", [](const PyRecord& r) { return r.view.subrecord_count(); })
      .def_property_readonly("deleted", [](const PyRecord& r) { return r.view.deleted(); })
      .def_property_readonly("persistent", [](const PyRecord& r) { return r.view.persistent(); })
      .def_property_readonly("blocked", [](const PyRecord& r) { return r.view.blocked(); })
      .def_property_readonly("has_decoder", [](const PyRecord& r) { return has_decoder(r.view.type()); })
      .def_property_readonly("fields", &fields,
                             "The decoded fields as a dict (the keys of `lx esm dump --json`), or None when "
                             "lxengine has no decoder for the type (see subrecords)")
      .def_property_readonly("subrecords", &subrecords, "[(tag, bytes)] in file order")
      .def_property_readonly(
          "raw", [](const PyRecord& r) { return as_bytes(r.view.raw()); }, "The record as on disk, header included")
      .def("to_dict", &to_dict)
      .def("__repr__", &repr);

  py::class_<RecordIter>(m, "_RecordIterator")
      .def("__iter__", [](RecordIter& it) -> RecordIter& { return it; })
      .def("__next__", [](RecordIter& it) {
        if (it.i >= it.owner->plugin.size()) throw py::stop_iteration();
        return PyRecord{it.owner, it.owner->plugin.record(it.i++)};
      });

  py::class_<PyPlugin, PluginPtr>(m, "Plugin", "A TES3 plugin (.esm, .esp, .omwgame), memory-mapped and indexed")
      .def_static("open", &open_plugin, py::arg("path"), py::arg("encoding") = py::none(),
                  "Maps and indexes the file. `encoding`: win1250, win1251 or win1252 (default), the code page "
                  "of its strings. Raises FormatError (with path and offset) for bad bytes, IoError (an OSError) "
                  "when the file cannot be read.")
      .def_static("from_bytes", &plugin_from_bytes, py::arg("data"), py::arg("name") = "<bytes>",
                  py::arg("encoding") = py::none(), "Indexes a copy of `data`; `name` appears in errors.")
      .def_property_readonly("name", [](const PyPlugin& p) { return p.plugin.name(); })
      .def_property_readonly("encoding", [](const PyPlugin& p) { return std::string(code_page_name(p.cp)); })
      .def_property_readonly(
          "header", [](const PyPlugin& p) { return header_fields(p.plugin.header(), p.cp); },
          "The TES3 record's fields as a dict")
      .def_property_readonly("version", [](const PyPlugin& p) { return num(p.plugin.header().version); })
      .def_property_readonly(
          "file_type", [](const PyPlugin& p) { return p.plugin.header().file_type; },
          "HEDR's number: 0 esp, 1 esm, 32 ess")
      .def_property_readonly("type",
                             [](const PyPlugin& p) { return std::string(file_type_name(p.plugin.header().file_type)); })
      .def_property_readonly("author", [](const PyPlugin& p) { return text(p.plugin.header().author, p.cp); })
      .def_property_readonly("description", [](const PyPlugin& p) { return text(p.plugin.header().description, p.cp); })
      .def_property_readonly(
          "record_count", [](const PyPlugin& p) { return p.plugin.header().record_count; },
          "What HEDR claims (often wrong: len(plugin) is the real count)")
      .def_property_readonly(
          "masters", [](const PyPlugin& p) -> py::object { return header_fields(p.plugin.header(), p.cp)["masters"]; },
          "[{'name', 'size'}] in the file's order")
      .def_property_readonly(
          "types",
          [](const PyPlugin& p) {
            py::dict d;
            for (auto& [t, n] : p.plugin.type_counts()) d[py::str(printable(t.str()))] = n;
            return d;
          },
          "Records per type (the TES3 header not counted)")
      .def_property_readonly("header_record",
                             [](const PluginPtr& p) {
                               return PyRecord{p, p->plugin.header_record()};
                             })
      .def("__len__", [](const PyPlugin& p) { return p.plugin.size(); })
      .def("__getitem__",
           [](const PluginPtr& p, py::ssize_t i) {
             py::ssize_t n = static_cast<py::ssize_t>(p->plugin.size());
             if (i < 0) i += n;
             if (i < 0 || i >= n) throw py::index_error("record index out of range");
             return PyRecord{p, p->plugin.record(static_cast<size_t>(i))};
           })
      .def("__iter__",
           [](const PluginPtr& p) {
             return RecordIter{p, 0};
           })
      .def(
          "headers",
          [](const PyPlugin& p, bool ids) {
            // Straight from the index, one array per column: a Python object
            // per record costs more than the whole index did to build.
            size_t n = p.plugin.size();
            py::array_t<uint64_t> offset(n);
            py::array_t<uint32_t> size(n), flags(n), subs(n);
            py::array type(py::dtype("S4"), std::vector<py::ssize_t>{static_cast<py::ssize_t>(n)});
            auto* types = static_cast<char*>(type.mutable_data());
            for (size_t i = 0; i < n; ++i) {
              const RecordEntry& e = p.plugin.entry(i);
              std::memcpy(types + 4 * i, &e.type.value, 4);
              offset.mutable_at(i) = e.offset;
              size.mutable_at(i) = e.size;
              flags.mutable_at(i) = e.flags;
              subs.mutable_at(i) = e.subrecords;
            }
            py::dict d;
            d["type"] = type;
            d["offset"] = offset;
            d["size"] = size;
            d["flags"] = flags;
            d["subrecord_count"] = subs;
            if (ids) {
              py::list id;
              for (size_t i = 0; i < n; ++i) {
                RecordView r = p.plugin.record(i);
                id.append(r.has_id() ? py::object(text(r.id(), p.cp)) : py::object(py::none()));
              }
              d["id"] = id;
            }
            return d;
          },
          py::arg("ids") = false,
          "Every record's header as NumPy arrays: 'type' (S4), 'offset' (uint64), 'size', 'flags', "
          "'subrecord_count' (uint32); with ids=True also 'id', a list of str or None")
      .def(
          "records",
          [](const PluginPtr& p, const std::optional<std::string>& type) {
            py::list out;
            if (!type) {
              for (size_t i = 0; i < p->plugin.size(); ++i) out.append(PyRecord{p, p->plugin.record(i)});
            } else {
              p->plugin.for_each(parse_type(*type), [&](const RecordView& r) { out.append(PyRecord{p, r}); });
            }
            return out;
          },
          py::arg("type") = py::none(), "The records of one type (all without one), in file order")
      .def(
          "record",
          [](const PluginPtr& p, const std::string& type, const std::string& id) -> py::object {
            auto r = p->plugin.find(parse_type(type), from_utf8(id, p->cp));
            if (!r) return py::none();
            return py::cast(PyRecord{p, *r});
          },
          py::arg("type"), py::arg("id"),
          "The record of this type and ID (any case; the later of two wins, as in the game), or None")
      .def("__repr__", [](const PyPlugin& p) {
        return fmt::format("<lxengine.Plugin '{}': {} records>", p.plugin.name(), p.plugin.size());
      });
}

}  // namespace lx::python
