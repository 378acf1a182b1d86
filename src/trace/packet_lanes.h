// A camera packet's plain lanes shaded eight at a time, from Embree's hits
// to the pixels' colours, each value kept one component per register
// (packet_lanes.cpp).
#pragma once

#include <glm/glm.hpp>

#include "trace/render_context.h"

namespace lx::trace {

// For Shadows::None without bounces. Of the lanes `plain` marks (a hit, no
// overlays, a material that is not blended), those in a run of at least
// three that met one instance whose material is untextured or has a base
// texture alone, on a CPU with AVX2: out[k] += the colour
// resolve_camera_sample gives, bit for bit, and done[k] = true. Of those, a
// lane that met a culled back face gets plain[k] = false instead (the
// general path lets its ray go on). Other lanes are left as they are.
void shade_unshadowed_lanes(const RenderContext& ctx, const Tracer::Ray* rays, const Hit* hits, int count,
                            bool* plain, bool* done, glm::vec3* out);

}  // namespace lx::trace
