#include "graph_editor/easing.h"

#include <QObject>
#include <algorithm>

namespace ks::ui {

QString easingName(Easing easing)
{
    switch (easing) {
    case Easing::Linear: return QObject::tr("Linear");
    case Easing::EaseIn: return QObject::tr("Ease In");
    case Easing::EaseOut: return QObject::tr("Ease Out");
    case Easing::EaseInOut: return QObject::tr("Ease In-Out");
    case Easing::Hold: return QObject::tr("Hold");
    }
    return {};
}

sim::Animation applyEasing(sim::Animation animation, const std::vector<int>& keys, Easing easing)
{
    auto& k = animation.keys;
    const int n = static_cast<int>(k.size());
    std::vector<int> segments;
    for (const int key : keys) {
        if (key < 0 || key >= n || n < 2)
            continue;
        segments.push_back(key + 1 < n ? key : key - 1);
    }
    std::sort(segments.begin(), segments.end());
    segments.erase(std::unique(segments.begin(), segments.end()), segments.end());
    // The shares of the segment's length the CSS curves give their handles (x of P1, 1 - x of P2).
    const double outShare = easing == Easing::EaseIn || easing == Easing::EaseInOut ? 0.42 : 0.0;
    const double inShare = easing == Easing::EaseOut || easing == Easing::EaseInOut ? 0.42 : 0.0;
    for (const int i : segments) {
        sim::AnimationKey& a = k[static_cast<std::size_t>(i)];
        sim::AnimationKey& b = k[static_cast<std::size_t>(i) + 1];
        switch (easing) {
        case Easing::Linear: a.interpolation = sim::Interpolation::Linear; break;
        case Easing::Hold: a.interpolation = sim::Interpolation::Constant; break;
        case Easing::EaseIn:
        case Easing::EaseOut:
        case Easing::EaseInOut: {
            const double length = b.time - a.time;
            a.interpolation = sim::Interpolation::Bezier;
            // A zero-length handle puts the control point on its key: the end that is not eased
            // heads straight for the other control point, as CSS's (1, 1) and (0, 0) do.
            a.out = {outShare * length, {}};
            b.in = {-inShare * length, {}};
            break;
        }
        }
    }
    return animation;
}

} // namespace ks::ui
