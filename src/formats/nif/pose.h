// What OpenMW shows of a shape at a given time beyond its stored vertices:
// a morphing shape at its base shape, and the UV transform of an
// NiUVController. The model view (model.cpp) applies these to each Shape.
// Skinned shapes keep their stored vertices under their own transform (see
// Shape::skinned).
#pragma once


namespace lx::nif {

class File;
class NiGeometry;
struct Shape;

// NiGeomMorpherController: the base shape (the first morph's vectors, as
// OpenMW's MorphGeometry takes them for the base) replaces the stored
// positions when it has one vector per vertex.
bool pose_morph_base(const File& f, const NiGeometry& g, Shape& s);

// NiUVController at controller input `time` (seconds): every UV set becomes
// (u·u_scale + u_offset, v·v_scale + v_offset) with the four key groups'
// values (0, 0, 1, 1 when empty), as OpenMW's UVController builds its
// texture matrix (components/nifosg/controller.cpp) and applies it to all
// the shape's textures. The time goes through the controller's frequency,
// phase and cycle mode first.
bool pose_uv(const File& f, const NiGeometry& g, float time, Shape& s);

}  // namespace lx::nif
