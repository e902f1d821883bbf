#pragma once

#include "sim/animation.h"

#include <QString>
#include <vector>

namespace ks::ui {

/// The graph editor's easing presets, applied to the segment that leaves each selected key (the
/// one arriving at it when the key is the last): the names mean what they mean in Blender and CSS.
enum class Easing {
    Linear,    ///< a straight line to the next key
    EaseIn,    ///< starts slowly, arrives at full speed (CSS ease-in: 0.42, 0, 1, 1)
    EaseOut,   ///< leaves at full speed, arrives slowly (CSS ease-out: 0, 0, 0.58, 1)
    EaseInOut, ///< slow at both ends (CSS ease-in-out: 0.42, 0, 0.58, 1)
    Hold,      ///< the key's value until the next key (a step)
};

QString easingName(Easing easing);

/// `animation` with `easing` on the segments of `keys` (indices into animation.keys, any order).
/// A Bézier preset sets the leaving key's `out` and the next key's `in` handles (flat, a share of
/// the segment's length, every component), so the curve stays a function of time.
sim::Animation applyEasing(sim::Animation animation, const std::vector<int>& keys, Easing easing);

} // namespace ks::ui
