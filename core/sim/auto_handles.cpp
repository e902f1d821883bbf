#include "sim/auto_handles.h"

#include <algorithm>
#include <cmath>

namespace ks::sim {

namespace {

bool near(double a, double b)
{
    return std::abs(a - b) <= 1e-9 * (1.0 + std::abs(a) + std::abs(b));
}

bool near(const AnimationHandle& a, const AnimationHandle& b, int components)
{
    if (!near(a.time, b.time))
        return false;
    for (int c = 0; c < components; ++c)
        if (!near(a.value[static_cast<std::size_t>(c)], b.value[static_cast<std::size_t>(c)]))
            return false;
    return true;
}

/// The automatic slope (value per time unit) of component c at interior key i.
double slope(const std::vector<AnimationKey>& keys, std::size_t i, std::size_t c)
{
    const AnimationKey& p = keys[i - 1];
    const AnimationKey& k = keys[i];
    const AnimationKey& n = keys[i + 1];
    const double dl = (k.value[c] - p.value[c]) / (k.time - p.time);
    const double dr = (n.value[c] - k.value[c]) / (n.time - k.time);
    if (!(dl * dr > 0.0))
        return 0.0; // a peak, a valley or a flat side: no overshoot past the key
    const double m = (n.value[c] - p.value[c]) / (n.time - p.time);
    const double limit = 3.0 * std::min(std::abs(dl), std::abs(dr));
    return std::clamp(m, -limit, limit);
}

} // namespace

std::pair<AnimationHandle, AnimationHandle> autoHandles(const Animation& animation, std::size_t i)
{
    const std::vector<AnimationKey>& keys = animation.keys;
    AnimationHandle in, out;
    const bool first = i == 0, last = i + 1 == keys.size();
    if (!first)
        in.time = -(keys[i].time - keys[i - 1].time) / 3.0;
    if (!last)
        out.time = (keys[i + 1].time - keys[i].time) / 3.0;
    if (first || last)
        return {in, out}; // flat: the move eases in and out at its ends
    for (int c = 0; c < animation.components; ++c) {
        const auto ci = static_cast<std::size_t>(c);
        const double m = slope(keys, i, ci);
        in.value[ci] = m * in.time;
        out.value[ci] = m * out.time;
    }
    return {in, out};
}

bool hasAutoHandles(const Animation& animation, std::size_t i)
{
    const AnimationKey& k = animation.keys[i];
    if (k.interpolation != Interpolation::Bezier)
        return false;
    const auto [in, out] = autoHandles(animation, i);
    return near(k.in, in, animation.components) && near(k.out, out, animation.components);
}

std::vector<double> autoHandleTimes(const Animation& animation)
{
    std::vector<double> times;
    for (std::size_t i = 0; i < animation.keys.size(); ++i)
        if (hasAutoHandles(animation, i))
            times.push_back(animation.keys[i].time);
    return times;
}

void refreshAutoHandles(Animation& animation, std::span<const double> times)
{
    // Computed from the keys' times and values only, so the order of the updates does not matter.
    for (const double t : times)
        if (const auto i = animation.keyAt(t); i && animation.keys[*i].interpolation == Interpolation::Bezier) {
            const auto [in, out] = autoHandles(animation, *i);
            animation.keys[*i].in = in;
            animation.keys[*i].out = out;
        }
}

} // namespace ks::sim
