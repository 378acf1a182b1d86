#include "sample/patch.h"

#include <algorithm>
#include <utility>

#include "sample/layout.h"
#include "sample/plugin_build.h"
#include "sample/records.h"

namespace lx::sample {

namespace {

const esm::CellRef& ref_of(const esm::Cell& c, uint32_t index) {
  for (const esm::CellRef& r : c.refs)
    if (r.ref_num.index == index) return r;
  return c.refs.front();  // the layouts always pass an index they made
}

// The master's reference as the patch refers to it: the same index, with
// master 1 (the first MAST of the patch).
esm::CellRef from_master(const esm::CellRef& r) {
  esm::CellRef out = r;
  out.ref_num.master = 1;
  return out;
}

}  // namespace

Patch make_patch(const Hall& hall, uint64_t master_size) {
  Patch p;
  esm::Cell& c = p.hall;
  // CELL records merge: the header comes from the last file, so the patch
  // repeats the master's unchanged.
  c.name = hall.cell.name;
  c.flags = hall.cell.flags;
  c.ambient = hall.cell.ambient;

  for (uint32_t index : {hall.crate_to_delete, hall.torch_to_delete}) {
    esm::CellRef gone = from_master(ref_of(hall.cell, index));
    gone.deleted = true;
    c.refs.push_back(gone);
    p.effects.deleted_refs.push_back({c.name, index, 1, gone.id});
  }
  esm::CellRef rug = from_master(ref_of(hall.cell, hall.rug));
  rug.pos.pos[0] -= 32;
  rug.pos.pos[1] += 16;
  rug.pos.rot[2] = 0.3f;
  c.refs.push_back(rug);
  p.effects.replaced_refs.push_back({c.name, hall.rug, 1, rug.id});

  uint32_t next = 1;
  Placer own(c, next);
  own.add(ids::kBarrel, -600, -560, 0, 0.8f);
  own.add(ids::kCrate, -780, 560, 0, 0.4f);
  own.add(kPatchNewLight, 512, 0, 200);
  for (const esm::CellRef& r : c.refs)
    if (r.ref_num.master == 0) p.effects.added_refs.push_back({c.name, r.ref_num.index, 0, r.id});
  c.sort_refs();

  esm::Header h;
  h.file_type = esm::file_type::kEsp;
  h.author = std::string(kAuthor);
  h.description = "lxengine sample patch: recolours a light, regilds the statue, edits the hall";
  h.masters.push_back({std::string(kEsmName), master_size});
  CountingWriter w(h);
  w.add(patched_statue_record());
  w.add(patched_light_record());
  w.add(new_patch_light_record());
  w.add(c);
  p.records = w.counts();
  p.bytes = w.finish();
  p.effects.overridden = {{"STAT", std::string(kPatchRemodelledStatic)}, {"LIGH", std::string(kPatchRecolouredLight)}};
  p.effects.added = {{"LIGH", std::string(kPatchNewLight)}};
  return p;
}

std::vector<esm::CellRef> merge_refs(const esm::Cell& master, const esm::Cell& patch) {
  // Key: (file, index), file 0 being the master. The master's own
  // references are (0, n); the patch's master-1 references name those, its
  // master-0 ones are new, (1, n).
  using Key = std::pair<int, uint32_t>;
  std::vector<std::pair<Key, esm::CellRef>> out;
  for (const esm::CellRef& r : master.refs) out.push_back({{0, r.ref_num.index}, r});
  for (const esm::CellRef& r : patch.refs) {
    Key key{r.ref_num.is_local(1) ? 1 : 0, r.ref_num.index};
    auto it = std::find_if(out.begin(), out.end(), [&](const auto& e) { return e.first == key; });
    if (r.deleted) {
      if (it != out.end()) out.erase(it);
    } else if (it != out.end()) {
      it->second = r;
    } else {
      out.push_back({key, r});
    }
  }
  std::vector<esm::CellRef> refs;
  for (auto& [key, r] : out) refs.push_back(std::move(r));
  return refs;
}

}  // namespace lx::sample
