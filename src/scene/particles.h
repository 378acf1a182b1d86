// Particle sets to geometry: every particle of Scene::particles becomes a
// square facing the camera, so that renderers draw particles as ordinary
// blended (or tested, or opaque) triangles and need nothing of their own.
#pragma once

#include <cstddef>

#include "scene/scene.h"

namespace lx::scene {

// Appends one mesh and one instance per particle set, in the set's
// material, and empties Scene::particles; returns the squares made. Each
// square lies in the view plane, centred on its particle, with a half side
// of the particle's size times the set's scale; corners run counter-clockwise
// seen from the camera, UVs 0..1 (v = 0 at the top), the particle's colour
// on every corner. Squares are ordered far to near within a set, as OpenMW
// sorts a particle system back to front. Particles with a non-finite
// position, size or colour, or size 0, are left out. The result holds for
// this camera only: a moved camera needs the sets baked again.
size_t bake_particles(Scene& scene, const Camera& camera);

}  // namespace lx::scene
