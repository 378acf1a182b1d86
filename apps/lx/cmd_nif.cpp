// lx nif dump | tree: NetImmerse 4.0.0.2 models.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <unordered_set>

#include "core/encoding.h"
#include "core/error.h"
#include "core/mapped_file.h"
#include "formats/nif/blocks.h"
#include "formats/nif/file.h"
#include "lx/cli.h"

namespace lx::cli {

namespace {

using namespace lx::nif;

struct NifArgs {
  std::string file, encoding = "win1252";
  bool json = false;
};

// The scene graph is a tree in practice, but nothing in the format stops
// two nodes sharing a child; past this many printed objects the output
// would only be repeating itself.
constexpr size_t kMaxTreeObjects = 1 << 20;

File load(const NifArgs& a) {
  MappedFile mf = MappedFile::open(a.file);
  return with_file(a.file, [&] { return File::read(mf.bytes()); });
}

std::string block_name(const Block& b) {
  auto* net = dynamic_cast<const NiObjectNET*>(&b);
  return net ? net->name : std::string();
}

void dump(const NifArgs& a, Context& ctx) {
  File f = load(a);
  CodePage cp = *parse_code_page(a.encoding);
  if (a.json) {
    nlohmann::json blocks = nlohmann::json::array();
    for (size_t i = 0; i < f.size(); ++i)
      blocks.push_back({{"index", i},
                        {"type", std::string(f.blocks[i]->type())},
                        {"name", to_utf8(block_name(*f.blocks[i]), cp)},
                        {"offset", f.spans[i].offset},
                        {"end", f.spans[i].end}});
    nlohmann::json out = {{"version", version_string(File::kVersion)}, {"blocks", blocks}, {"roots", f.roots}};
    if (!f.trailing.empty()) out["trailing_bytes"] = f.trailing.size();
    ctx.print_json(out);
    return;
  }
  ctx.out << fmt::format("NetImmerse {}, {} blocks\n", version_string(File::kVersion), f.size());
  ctx.out << fmt::format("{:>6}  {:>10}  {:>8}  {:<28}  {}\n", "index", "offset", "size", "type", "name");
  for (size_t i = 0; i < f.size(); ++i)
    ctx.out << fmt::format("{:>6}  {:>#10x}  {:>8}  {:<28}  {}\n", i, f.spans[i].offset,
                           f.spans[i].end - f.spans[i].offset, f.blocks[i]->type(),
                           to_utf8(block_name(*f.blocks[i]), cp));
  ctx.out << "roots:";
  for (int32_t r : f.roots) ctx.out << ' ' << r;
  ctx.out << "\n";
  if (!f.trailing.empty()) ctx.out << fmt::format("{} bytes after the footer\n", f.trailing.size());
}

// Walks the graph from the roots, with the texturing property in force, so
// that each shape can list the textures it is drawn with.
class Tree {
 public:
  Tree(const File& f, CodePage cp) : f_(f), cp_(cp) {}

  nlohmann::json json_root(int32_t index) { return json(index, nullptr, 0); }
  void text_root(int32_t index, std::ostream& out) { text(index, nullptr, 0, out); }

 private:
  struct Info {
    const NiAVObject* av = nullptr;
    const NiNode* node = nullptr;
    const NiTriBasedGeomData* data = nullptr;
    std::vector<std::string> textures;
    size_t triangles = 0;
    bool repeat = false;
  };

  Info info(int32_t index, const NiTexturingProperty*& tex) {
    if (++visited_ > kMaxTreeObjects)
      throw FormatError(fmt::format("scene graph has more than {} objects to print (shared subtrees)", kMaxTreeObjects));
    Info i;
    i.repeat = !seen_.insert(index).second;
    i.av = dynamic_cast<const NiAVObject*>(f_.block(index));
    if (!i.av) return i;
    for (const auto& p : i.av->properties)
      if (auto* t = dynamic_cast<const NiTexturingProperty*>(f_.get(p))) tex = t;
    i.node = dynamic_cast<const NiNode*>(i.av);
    if (auto* g = dynamic_cast<const NiTriBasedGeom*>(i.av)) {
      i.data = dynamic_cast<const NiTriBasedGeomData*>(f_.block(g->data.index));
      if (auto* ts = dynamic_cast<const NiTriShapeData*>(i.data)) i.triangles = ts->triangles.size();
      if (auto* st = dynamic_cast<const NiTriStripsData*>(i.data)) i.triangles = st->triangulate().size();
      if (tex)
        for (const auto& m : tex->maps)
          if (m.has)
            if (auto* src = f_.get(m.desc.source); src && src->use_external)
              i.textures.push_back(to_utf8(src->file_name, cp_));
    }
    return i;
  }

  nlohmann::json json(int32_t index, const NiTexturingProperty* tex, size_t depth) {
    const Block* b = f_.block(index);
    nlohmann::json j = {{"index", index}};
    if (!b) return j;
    j["type"] = std::string(b->type());
    j["name"] = to_utf8(block_name(*b), cp_);
    Info i = info(index, tex);
    if (i.repeat) j["repeat"] = true;
    if (!i.av) return j;
    const Mat33& r = i.av->rotation;
    j["flags"] = i.av->flags;
    j["translation"] = {i.av->translation.x, i.av->translation.y, i.av->translation.z};
    j["rotation"] = {{r.m[0][0], r.m[0][1], r.m[0][2]}, {r.m[1][0], r.m[1][1], r.m[1][2]}, {r.m[2][0], r.m[2][1], r.m[2][2]}};
    j["scale"] = i.av->scale;
    nlohmann::json props = nlohmann::json::array();
    for (const auto& p : i.av->properties)
      if (const Block* pb = f_.block(p.index)) props.push_back({{"index", p.index}, {"type", std::string(pb->type())}});
    j["properties"] = props;
    if (i.data) {
      j["shape"] = {{"vertices", i.data->num_vertices}, {"triangles", i.triangles}, {"textures", i.textures}};
    }
    if (i.node && !i.repeat && depth < File::kMaxNodeDepth) {
      nlohmann::json kids = nlohmann::json::array();
      for (const auto& c : i.node->children)
        if (!c.null()) kids.push_back(json(c.index, tex, depth + 1));
      j["children"] = kids;
    }
    return j;
  }

  void text(int32_t index, const NiTexturingProperty* tex, size_t depth, std::ostream& out) {
    const Block* b = f_.block(index);
    std::string indent(2 * depth, ' ');
    if (!b) return;
    Info i = info(index, tex);
    std::string line = fmt::format("{}[{}] {} '{}'", indent, index, b->type(), to_utf8(block_name(*b), cp_));
    if (i.av) {
      const Vec3& t = i.av->translation;
      line += fmt::format("  t=({:g}, {:g}, {:g})", t.x, t.y, t.z);
      if (i.av->scale != 1) line += fmt::format(" s={:g}", i.av->scale);
      if (i.av->hidden()) line += " hidden";
    }
    if (i.data) {
      line += fmt::format("  {} vertices, {} triangles", i.data->num_vertices, i.triangles);
      if (!i.textures.empty()) line += "  textures: " + fmt::format("{}", fmt::join(i.textures, ", "));
    }
    if (i.repeat) line += "  (again)";
    out << line << "\n";
    if (i.node && !i.repeat && depth < File::kMaxNodeDepth)
      for (const auto& c : i.node->children)
        if (!c.null()) text(c.index, tex, depth + 1, out);
  }

  const File& f_;
  CodePage cp_;
  std::unordered_set<int32_t> seen_;
  size_t visited_ = 0;
};

void tree(const NifArgs& a, Context& ctx) {
  File f = load(a);
  Tree t(f, *parse_code_page(a.encoding));
  if (a.json) {
    nlohmann::json roots = nlohmann::json::array();
    for (int32_t r : f.roots) roots.push_back(t.json_root(r));
    ctx.print_json({{"version", version_string(File::kVersion)}, {"roots", roots}});
    return;
  }
  for (int32_t r : f.roots) t.text_root(r, ctx.out);
}

void add_common(CLI::App* cmd, NifArgs& a) {
  cmd->add_option("FILE", a.file, "A NIF (or KF) file, NetImmerse 4.0.0.2")->required();
  cmd->add_flag("--json", a.json, "Machine-readable output");
  cmd->add_option("--encoding", a.encoding, "Code page of names (win1250, win1251, win1252)")
      ->check(CLI::Validator(
          [](std::string& v) { return parse_code_page(v) ? std::string() : "unknown encoding '" + v + "'"; },
          "ENCODING"));
}

}  // namespace

void add_nif(CLI::App& app, Context& ctx) {
  auto* nif = app.add_subcommand("nif", "NetImmerse 4.0.0.2 models (.nif, .kf)");
  nif->require_subcommand(1);
  auto args = std::make_shared<NifArgs>();

  auto* d = nif->add_subcommand("dump", "List every block: index, type, name, start and end offsets");
  add_common(d, *args);
  d->callback([&ctx, args] { dump(*args, ctx); });

  auto* t = nif->add_subcommand("tree", "The scene graph: names, types, transforms, shapes and textures");
  add_common(t, *args);
  t->callback([&ctx, args] { tree(*args, ctx); });
}

}  // namespace lx::cli
