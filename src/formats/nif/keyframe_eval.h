// Evaluating key groups at a time t.
//
// Between keys i and i+1, with s = (t - t_i) / (t_{i+1} - t_i):
//   linear      v_i + s·(v_{i+1} - v_i); quaternions by slerp
//   constant    v_i (v_{i+1} from t_{i+1} on)
//   quadratic   cubic Hermite of v_i, v_{i+1} with the stored tangents:
//               key i's outgoing one and key i+1's incoming one, in units of
//               the segment (s from 0 to 1), not of time
//   TCB         the same Hermite with Kochanek-Bartels tangents from the
//               neighbouring keys, scaled for unequal key spacing
// Quaternion quadratic keys store no tangents: they are squad-interpolated
// through the usual intermediate quaternions; TCB quaternion keys build
// their squad control points from logarithms of the neighbour rotations.
// Quaternion blending uses Gamebryo's fast slerp approximation (see
// slerp()): it is what the reference data (the eval_rot_* files) and the
// original engine compute, within 1e-4 of an exact slerp.
//
// Before the first key a group gives its first value, after the last key
// its last. An empty group has no value (the evaluators return nullopt).
#pragma once

#include <optional>

#include "formats/nif/keyframes.h"
#include "formats/nif/math.h"

namespace lx::nif {

std::optional<float> evaluate(const KeyGroup<float>& g, float t);
std::optional<Vec3> evaluate(const KeyGroup<Vec3>& g, float t);
std::optional<Color4> evaluate(const KeyGroup<Color4>& g, float t);

// The rotation of a NiKeyframeData at t: quaternion keys, or for XYZ keys
// the rotation Rz·Ry·Rx (X applied first) of the three angle groups.
std::optional<Quat> evaluate_rotation(const NiKeyframeData& d, float t);

struct Pose {
  std::optional<Quat> rotation;
  std::optional<Vec3> translation;
  std::optional<float> scale;
};
Pose evaluate(const NiKeyframeData& d, float t);

// Gamebryo-style slerp: linear blending with a cubic correction of t and an
// approximate renormalisation (Jonathan Blow, "Hacking Quaternions", 2002).
// No shortest-arc flip: keys are expected to be sign-consistent already.
Quat slerp(Quat a, Quat b, float t);
// The exact spherical interpolation, for comparison.
Quat slerp_exact(Quat a, Quat b, float t);
Quat squad(Quat q0, Quat a, Quat b, Quat q1, float t);
Quat log(Quat q);  // of a unit quaternion: (0, θ·axis)
Quat exp(Quat v);  // of a pure quaternion

}  // namespace lx::nif
