// lxengine.Nif: a NetImmerse 4.0.0.2 file (nif::File) and its renderer's view
// (nif::build_model).
//
//   n = lxengine.Nif.open("meshes/x.nif")    # or Nif.open(bytes)
//   n.blocks      # [{'index', 'type', 'name', 'offset', 'end'}], as `lx nif dump --json`
//   n.tree()      # the node graph from the roots, as `lx nif tree --json`
//   n.shapes()    # drawable shapes with NumPy vertex arrays
#include <fmt/format.h>

#include <unordered_set>

#include "core/error.h"
#include "core/mapped_file.h"
#include "formats/nif/blocks.h"
#include "formats/nif/file.h"
#include "formats/nif/model.h"
#include "py_common.h"

namespace lx::python {

namespace {

using namespace lx::nif;

struct PyNif {
  File file;
  std::string name;
  CodePage cp;
};

std::string block_name(const Block& b) {
  auto* net = dynamic_cast<const NiObjectNET*>(&b);
  return net ? net->name : std::string();
}

// Row-major 4x4, so that `transform @ [x, y, z, 1]` maps shape space to
// model space (nif::Transform::to_mat4 gives OpenGL's column-major order).
py::array_t<float> mat4(const nif::Transform& t) {
  float cm[16];
  t.to_mat4(cm);
  py::array_t<float> a({4, 4});
  auto m = a.mutable_unchecked<2>();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = cm[c * 4 + r];
  return a;
}

py::array_t<float> mat3(const Mat33& r) { return array2d<float>(&r.m[0][0], 3, 3); }

// The scene graph from the roots. A node seen before (nothing in the format
// stops two parents sharing a child) is listed again with "repeat" set and
// without its children, so the walk ends however the links are shared.
class TreeWalk {
 public:
  explicit TreeWalk(const PyNif& n) : n_(n) {}

  py::dict node(int32_t index, size_t depth) {
    py::dict d;
    d["index"] = index;
    const Block* b = n_.file.block(index);
    if (!b) return d;
    d["type"] = std::string(b->type());
    d["name"] = text(block_name(*b), n_.cp);
    bool repeat = !seen_.insert(index).second;
    if (repeat) d["repeat"] = true;
    auto* av = dynamic_cast<const NiAVObject*>(b);
    if (!av) return d;
    d["flags"] = av->flags;
    d["hidden"] = av->hidden();
    d["translation"] = array2d<float>(&av->translation, 1, 3).reshape({3});
    d["rotation"] = mat3(av->rotation);
    d["scale"] = num(av->scale);
    d["transform"] = mat4(av->local_transform());
    py::list props;
    for (const auto& p : av->properties)
      if (const Block* pb = n_.file.block(p.index)) props.append(py::make_tuple(p.index, std::string(pb->type())));
    d["properties"] = props;
    if (auto* g = dynamic_cast<const NiTriBasedGeom*>(av)) {
      d["data"] = g->data.index;
      if (auto* data = dynamic_cast<const NiTriBasedGeomData*>(n_.file.block(g->data.index))) {
        d["vertices"] = data->num_vertices;
        size_t tris = data->num_triangles;
        if (auto* ts = dynamic_cast<const NiTriShapeData*>(data)) tris = ts->triangles.size();
        if (auto* st = dynamic_cast<const NiTriStripsData*>(data)) tris = st->triangulate().size();
        d["triangles"] = tris;
      }
    }
    auto* node = dynamic_cast<const NiNode*>(av);
    if (node && !repeat && depth < File::kMaxNodeDepth) {
      py::list kids;
      for (const auto& c : node->children)
        if (!c.null()) kids.append(this->node(c.index, depth + 1));
      d["children"] = kids;
    }
    return d;
  }

 private:
  const PyNif& n_;
  std::unordered_set<int32_t> seen_;
};

const char* const kSlotNames[Texturing::kSlots] = {"base", "dark",   "detail", "gloss",  "glow",
                                                   "bump", "decal0", "decal1", "decal2", "decal3"};

py::dict shape_dict(const Shape& s, const PyNif& n, bool model_space) {
  py::dict d;
  d["name"] = text(s.name, n.cp);
  d["type"] = s.type;
  d["block"] = s.block;
  d["data_block"] = s.data_block;
  if (model_space) {
    // Baked here rather than in NumPy so that normals get the rotation only
    // (the scale is uniform, as nif::Transform says).
    std::vector<Vec3> p(s.positions.size()), nr(s.normals.size());
    for (size_t i = 0; i < p.size(); ++i) p[i] = s.world.apply(s.positions[i]);
    for (size_t i = 0; i < nr.size(); ++i) nr[i] = s.world.apply_direction(s.normals[i]);
    d["positions"] = array2d<float>(p, 3);
    d["normals"] = array2d<float>(nr, 3);
    d["transform"] = mat4(nif::Transform{});
  } else {
    d["positions"] = array2d<float>(s.positions, 3);
    d["normals"] = array2d<float>(s.normals, 3);
    d["transform"] = mat4(s.world);
  }
  d["colors"] = array2d<float>(s.colors, 4);
  py::list uvs;
  for (const auto& set : s.uv_sets) uvs.append(array2d<float>(set, 2));
  d["uvs"] = uvs;
  d["triangles"] = array2d<uint32_t>(s.indices, 3);
  py::dict textures;
  const Texturing& tx = s.state.texturing;
  for (size_t i = 0; i < Texturing::kSlots; ++i)
    if (tx.maps[i].present)
      textures[kSlotNames[i]] =
          tx.maps[i].file.empty() ? py::object(py::none()) : py::object(text(tx.maps[i].file, n.cp));
  d["textures"] = textures;  // slot -> file name; None for an embedded image
  const AlphaState& a = s.state.alpha;
  d["alpha_blend"] = a.present && a.blend;
  d["alpha_test"] = a.present && a.test;
  d["two_sided"] = s.state.two_sided();
  d["skinned"] = s.skinned;
  d["billboard"] = s.billboard;
  return d;
}

PyNif open_nif(const py::object& source, const std::optional<std::string>& encoding,
               const std::optional<std::string>& name) {
  CodePage cp = code_page(encoding);
  // Parsing needs nothing of Python's; the arguments are read before the
  // GIL is let go.
  if (is_buffer(source)) {
    std::vector<uint8_t> bytes = buffer_bytes(source);
    std::string n = name.value_or("<bytes>");
    py::gil_scoped_release unlocked;
    File f = with_file(n, [&] { return File::read(bytes); });
    return PyNif{std::move(f), n, cp};
  }
  auto path = source.cast<std::filesystem::path>();
  std::string n = name.value_or(path.string());
  py::gil_scoped_release unlocked;
  MappedFile mf = MappedFile::open(path);
  File f = with_file(n, [&] { return File::read(mf.bytes()); });
  return PyNif{std::move(f), n, cp};
}

}  // namespace

void bind_nif(py::module_& m) {
  py::class_<PyNif, std::shared_ptr<PyNif>>(m, "Nif", "A NetImmerse 4.0.0.2 model or animation (.nif, .kf)")
      .def_static(
          "open",
          [](const py::object& source, const std::optional<std::string>& encoding,
             const std::optional<std::string>& name) {
            return std::make_shared<PyNif>(open_nif(source, encoding, name));
          },
          py::arg("source"), py::arg("encoding") = py::none(), py::arg("name") = py::none(),
          "Reads a NIF from a path (str or os.PathLike) or from bytes. `name` replaces the path in errors. "
          "Raises FormatError with path and offset for bad bytes, IoError (an OSError) for an unreadable file.")
      .def_property_readonly("name", [](const PyNif& n) { return n.name; })
      .def_property_readonly("version", [](const PyNif&) { return version_string(File::kVersion); })
      .def_property_readonly("roots", [](const PyNif& n) { return n.file.roots; })
      .def("__len__", [](const PyNif& n) { return n.file.size(); })
      .def_property_readonly(
          "blocks",
          [](const PyNif& n) {
            py::list out;
            for (size_t i = 0; i < n.file.size(); ++i) {
              py::dict d;
              d["index"] = i;
              d["type"] = std::string(n.file.blocks[i]->type());
              d["name"] = text(block_name(*n.file.blocks[i]), n.cp);
              if (i < n.file.spans.size()) {
                d["offset"] = n.file.spans[i].offset;
                d["end"] = n.file.spans[i].end;
              }
              out.append(d);
            }
            return out;
          },
          "[{'index', 'type', 'name', 'offset', 'end'}]: every block in file order, with its byte span")
      .def_property_readonly(
          "trailing_bytes", [](const PyNif& n) { return n.file.trailing.size(); }, "Bytes after the footer")
      .def(
          "tree",
          [](const PyNif& n) {
            TreeWalk w(n);
            py::list roots;
            for (int32_t r : n.file.roots) roots.append(w.node(r, 0));
            return roots;
          },
          "The scene graph from each root: nested dicts with index, type, name, flags, translation, rotation "
          "(3x3), scale, transform (4x4, row-major, parent from child), properties and children")
      .def(
          "shapes",
          [](const PyNif& n, float time, bool model_space) {
            Model model;
            {
              py::gil_scoped_release unlocked;  // particle simulation and array copies
              model = with_file(n.name, [&] { return build_model(n.file, time); });
            }
            py::list out;
            for (const Shape& s : model.shapes) out.append(shape_dict(s, n, model_space));
            return out;
          },
          py::arg("time") = 0.0f, py::arg("model_space") = false,
          "The drawable triangle shapes as a renderer sees them (hidden objects, collision and shadow shapes "
          "left out; switch and LOD nodes resolved). positions/normals (N,3) float32, colors (N,4), uvs "
          "[(N,2)], triangles (M,3) uint32, transform (4x4) to model space; model_space=True bakes it in.")
      .def("__repr__",
           [](const PyNif& n) { return fmt::format("<lxengine.Nif '{}': {} blocks>", n.name, n.file.size()); });
}

}  // namespace lx::python
