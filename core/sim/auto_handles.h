#pragma once

// Automatic Bézier handles for animation keys (the camera's keys, View > Key Camera at Current
// Frame): smooth through the keys and never overshooting them, like Blender's "auto clamped"
// handles. Pure functions of the keys, no state: a key's handles count as automatic while they
// equal the ones computed from its neighbours, so a key whose handles the user has dragged (graph
// editor) or whose interpolation the user has changed keeps them.
//
// For component c of key i between keys p = i-1 and n = i+1 (times t, values v):
//   dl = (v_i - v_p) / (t_i - t_p), dr = (v_n - v_i) / (t_n - t_i)   the neighbouring secants
//   slope m = 0                                  at the first and last key (ease in and out), and
//                                                where dl, dr differ in sign or one is zero (a
//                                                peak, a valley, a key next to an equal value);
//   m = (v_n - v_p) / (t_n - t_p)                otherwise (Catmull-Rom, the tangent the camera's
//                                                old key list used), limited to |m| <= 3 min(|dl|,
//                                                |dr|) (Fritsch and Carlson's condition);
//   in  = (-(t_i - t_p) / 3, -m (t_i - t_p) / 3),  out = ((t_n - t_i) / 3, m (t_n - t_i) / 3).
// A segment between two such keys is the cubic Hermite curve with those tangents (its frame linear
// in the curve parameter), which the limit keeps monotone between the keys: monotone keys give a
// monotone curve, and the curve stays between its two keys' values (inside a field's range when
// the keys are).

#include "sim/animation.h"

#include <span>
#include <utility>
#include <vector>

namespace ks::sim {

/// The automatic (in, out) handles of key i of `animation` (times in the animation's units).
std::pair<AnimationHandle, AnimationHandle> autoHandles(const Animation& animation, std::size_t i);

/// True when key i is Bézier and its handles equal autoHandles(animation, i) (within rounding:
/// a relative 1e-9, which a save and load keeps).
bool hasAutoHandles(const Animation& animation, std::size_t i);

/// The times of the keys that hasAutoHandles(): call before an edit, then refreshAutoHandles()
/// with them after it.
std::vector<double> autoHandleTimes(const Animation& animation);

/// Gives every key at one of `times` (and still Bézier) its automatic handles, computed from the
/// keys as they are now: a key added, moved or removed next to them updates their handles.
void refreshAutoHandles(Animation& animation, std::span<const double> times);

} // namespace ks::sim
