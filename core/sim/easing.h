#pragma once

// The easing of an attribute keyframe's transition (issue 25): how its colour, opacity, size and
// velocity travel from each particle's value at activation to the target at arrival.
//
// The blend follows w = 1 - s_i(u), the keyframe's weight (sim/weight.h), from 0 at activation to
// 1 at arrival; the easing maps it to the transition parameter e(w) in [0, 1] with e(0) = 0 and
// e(1) = 1 exactly, evaluated at each step. Linear is e(w) = w, the blend of files without an
// easing; the presets are CSS's cubic-bezier curves; Hold keeps the start value and jumps to the
// target at arrival.

#include <Eigen/Core>

namespace ks::sim {

enum class EasingCurve {
    Linear,    ///< e(w) = w
    EaseIn,    ///< starts slowly, arrives at full speed: cubic-bezier(0.42, 0, 1, 1)
    EaseOut,   ///< leaves at full speed, arrives slowly: cubic-bezier(0, 0, 0.58, 1)
    EaseInOut, ///< slow at both ends: cubic-bezier(0.42, 0, 0.58, 1)
    Hold,      ///< the value at activation until arrival, then the target
    Bezier,    ///< cubic-bezier(out.x, out.y, in.x, in.y): the artist's two handles
};

struct EasingDef
{
    EasingCurve curve = EasingCurve::Linear;
    /// Bezier: the handle leaving (0, 0) and the one arriving at (1, 1), every coordinate in
    /// [0, 1] (so e stays a function of w and inside [0, 1]). The defaults are ease in-out's.
    Eigen::Vector2d out{0.42, 0.0};
    Eigen::Vector2d in{0.58, 1.0};

    bool operator==(const EasingDef&) const = default;
};

/// e(w): exactly w for Linear; for the others w is clamped to [0, 1], 0 below 1 for Hold, 0 at 0 and 1 at 1 for
/// every curve.
double easeAt(const EasingDef& easing, double w);

} // namespace ks::sim
