#include "sim/easing.h"

#include "sim/animation.h"

#include <algorithm>

namespace ks::sim {

double easeAt(const EasingDef& easing, double w)
{
    if (easing.curve == EasingCurve::Linear)
        return w; // bit for bit the blend of files without an easing
    if (w >= 1.0)
        return 1.0;
    if (w <= 0.0)
        return 0.0;
    switch (easing.curve) {
    case EasingCurve::Linear: break;
    case EasingCurve::EaseIn: return cubicBezierEase(0.42, 0.0, 1.0, 1.0, w);
    case EasingCurve::EaseOut: return cubicBezierEase(0.0, 0.0, 0.58, 1.0, w);
    case EasingCurve::EaseInOut: return cubicBezierEase(0.42, 0.0, 0.58, 1.0, w);
    case EasingCurve::Hold: return 0.0;
    case EasingCurve::Bezier:
        return std::clamp(cubicBezierEase(easing.out.x(), easing.out.y(), easing.in.x(), easing.in.y(), w), 0.0, 1.0);
    }
    return w;
}

} // namespace ks::sim
