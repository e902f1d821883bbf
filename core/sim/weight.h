#pragma once

#include "sim/keyframe_def.h"

#include <algorithm>
#include <cstddef>

namespace ks::sim {

/// The paper's s_i (§3) for u = (t - t0) / (tn - t0), t the END of the step: 1 -> 0 as the keyframe
/// runs, and exactly 0 at u >= 1 for every function, so the last step is pure a_key and the
/// arrival exact.
inline double weightAt(const WeightDef& w, double u)
{
    if (u >= 1.0)
        return 0.0;
    u = std::max(0.0, u);
    switch (w.function) {
    case WeightFunction::Linear:
        return 1.0 - u;
    case WeightFunction::EaseInOut:
        return 1.0 - u * u * (3.0 - 2.0 * u);
    case WeightFunction::Constant:
        return w.value;
    case WeightFunction::Curve: {
        if (w.curve.size() < 2)
            return 1.0 - u;
        const double f = u * static_cast<double>(w.curve.size() - 1);
        const auto i = std::min(static_cast<std::size_t>(f), w.curve.size() - 2);
        const double t = f - static_cast<double>(i);
        return w.curve[i] + (w.curve[i + 1] - w.curve[i]) * t;
    }
    }
    return 1.0 - u;
}

} // namespace ks::sim
