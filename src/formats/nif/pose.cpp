#include "formats/nif/pose.h"

#include <cmath>

#include "core/strings.h"
#include "formats/nif/blocks.h"
#include "formats/nif/file.h"
#include "formats/nif/keyframe_eval.h"
#include "formats/nif/model.h"
#include "formats/nif/particle_sim.h"  // controller_time

namespace lx::nif {

namespace {

bool finite(Vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

template <class C>
const C* find_controller(const File& f, const NiObjectNET& o) {
  Ref<NiTimeController> c = o.controller;
  for (size_t steps = 0; steps <= f.size() && !c.null(); ++steps) {
    const NiTimeController* tc = f.get(c);
    if (!tc) break;
    if (const auto* want = dynamic_cast<const C*>(tc)) return want;
    c = tc->next;
  }
  return nullptr;
}

}  // namespace

bool pose_morph_base(const File& f, const NiGeometry& g, Shape& s) {
  const auto* c = find_controller<NiGeomMorpherController>(f, g);
  if (!c) return false;
  const NiMorphData* d = f.get(c->data);
  if (!d || d->morphs.empty() || d->morphs[0].vectors.size() != s.positions.size()) return false;
  for (const Vec3& v : d->morphs[0].vectors)
    if (!finite(v)) return false;
  s.positions = d->morphs[0].vectors;
  return true;
}

bool pose_uv(const File& f, const NiGeometry& g, float time, Shape& s) {
  const auto* c = find_controller<NiUVController>(f, g);
  if (!c) return false;
  const NiUVData* d = f.get(c->data);
  if (!d) return false;
  float t = controller_time(c->flags, c->frequency, c->phase, c->start_time, c->stop_time, time);
  float v[4] = {0, 0, 1, 1};  // u offset, v offset, u tiling, v tiling
  for (int k = 0; k < 4; ++k)
    if (auto x = evaluate(d->groups[k], t); x && std::isfinite(*x)) v[k] = *x;
  for (auto& set : s.uv_sets)
    for (TexCoord& uv : set) uv = {uv.u * v[2] + v[0], uv.v * v[3] + v[1]};
  return true;
}

}  // namespace lx::nif
