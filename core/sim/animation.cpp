#include "sim/animation.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ks::sim {

namespace {

double cubic(double p0, double p1, double p2, double p3, double u)
{
    const double w = 1.0 - u;
    return w * w * w * p0 + 3.0 * w * w * u * p1 + 3.0 * w * u * u * p2 + u * u * u * p3;
}

double cubicDerivative(double p0, double p1, double p2, double p3, double u)
{
    const double w = 1.0 - u;
    return 3.0 * (w * w * (p1 - p0) + 2.0 * w * u * (p2 - p1) + u * u * (p3 - p2));
}

std::string num(double v)
{
    std::ostringstream s;
    s << v;
    return s.str();
}

bool finiteValue(const AnimationValue& v, int n)
{
    for (int c = 0; c < n; ++c)
        if (!std::isfinite(v[static_cast<std::size_t>(c)]))
            return false;
    return true;
}

} // namespace

double solveBezierParameter(double x0, double x1, double x2, double x3, double x)
{
    if (x <= x0)
        return 0.0;
    if (x >= x3)
        return 1.0;
    // x(u) is non-decreasing on [0, 1]; keep a bracket [lo, hi] around the root and take Newton
    // steps from inside it, bisecting when a step would leave it or the slope vanishes. A fixed
    // iteration bound and a pure function of the inputs: the same bits everywhere.
    double lo = 0.0, hi = 1.0;
    double u = (x - x0) / (x3 - x0);
    for (int it = 0; it < 64; ++it) {
        const double fx = cubic(x0, x1, x2, x3, u) - x;
        if (fx == 0.0)
            return u;
        if (fx < 0.0)
            lo = u;
        else
            hi = u;
        if (hi - lo <= 1e-15)
            break;
        const double d = cubicDerivative(x0, x1, x2, x3, u);
        double next = d > 0.0 ? u - fx / d : lo - 1.0;
        if (!(next > lo && next < hi))
            next = 0.5 * (lo + hi);
        if (std::abs(next - u) <= 1e-16)
            return next;
        u = next;
    }
    return u;
}

double cubicBezierEase(double x1, double y1, double x2, double y2, double x)
{
    return cubic(0.0, y1, y2, 1.0, solveBezierParameter(0.0, x1, x2, 1.0, x));
}

namespace {

// Bézier segment a -> b with its handles clamped to the segment: control abscissae and ordinates
// of component c.
struct BezierSegment
{
    double x0, x1, x2, x3, y0, y1, y2, y3;
};

BezierSegment bezierSegment(const AnimationKey& a, const AnimationKey& b, std::size_t c)
{
    const double span = b.time - a.time;
    const double outLen = std::max(a.out.time, 0.0), inLen = std::max(-b.in.time, 0.0);
    const double outScale = outLen > span ? span / outLen : 1.0;
    const double inScale = inLen > span ? span / inLen : 1.0;
    return {a.time, a.time + outLen * outScale, b.time - inLen * inScale, b.time,
            a.value[c], a.value[c] + a.out.value[c] * outScale, b.value[c] + b.in.value[c] * inScale, b.value[c]};
}

// The integral of component 0 over [a.time, x], x inside the segment a -> b.
double segmentIntegral(const AnimationKey& a, const AnimationKey& b, double x)
{
    const double dx = x - a.time;
    if (dx <= 0.0)
        return 0.0;
    switch (a.interpolation) {
    case Interpolation::Constant:
        return a.value[0] * dx;
    case Interpolation::Linear: {
        const double s = dx / (b.time - a.time);
        return dx * (a.value[0] + 0.5 * (b.value[0] - a.value[0]) * s);
    }
    case Interpolation::Bezier: {
        const BezierSegment g = bezierSegment(a, b, 0);
        const double u1 = solveBezierParameter(g.x0, g.x1, g.x2, g.x3, x);
        // Gauss-Legendre, 3 points on [0, u1]: exact for y(u) x'(u), a polynomial of degree 5.
        const double half = 0.5 * u1;
        const double r = std::sqrt(0.6);
        const double nodes[3] = {half * (1.0 - r), half, half * (1.0 + r)};
        const double weights[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
        double sum = 0.0;
        for (int i = 0; i < 3; ++i)
            sum += weights[i] * cubic(g.y0, g.y1, g.y2, g.y3, nodes[i]) * cubicDerivative(g.x0, g.x1, g.x2, g.x3, nodes[i]);
        return half * sum;
    }
    }
    return 0.0;
}

} // namespace

double Animation::integral(double a, double b) const
{
    // F(t) = the integral from the first key's time to t (negative before it).
    auto F = [&](double t) {
        const AnimationKey& first = keys.front();
        if (t <= first.time)
            return (t - first.time) * first.value[0];
        double sum = 0.0;
        for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
            if (t <= keys[i + 1].time)
                return sum + segmentIntegral(keys[i], keys[i + 1], t);
            sum += segmentIntegral(keys[i], keys[i + 1], keys[i + 1].time);
        }
        return sum + (t - keys.back().time) * keys.back().value[0];
    };
    return F(b) - F(a);
}

double Animation::lowerBound() const
{
    double low = keys.front().value[0];
    for (std::size_t i = 0; i < keys.size(); ++i) {
        low = std::min(low, keys[i].value[0]);
        if (i + 1 < keys.size() && keys[i].interpolation == Interpolation::Bezier) {
            const BezierSegment g = bezierSegment(keys[i], keys[i + 1], 0);
            low = std::min({low, g.y1, g.y2});
        }
    }
    return low;
}

std::array<double, 2> Animation::segmentRange(std::size_t i, int c) const
{
    const auto ci = static_cast<std::size_t>(c);
    const AnimationKey& a = keys[i];
    const AnimationKey& b = keys[i + 1];
    double lo = std::min(a.value[ci], b.value[ci]), hi = std::max(a.value[ci], b.value[ci]);
    if (a.interpolation == Interpolation::Constant)
        return {a.value[ci], a.value[ci]}; // b's value starts the next segment
    if (a.interpolation != Interpolation::Bezier)
        return {lo, hi};
    // y'(u) / 3 = A u^2 + 2 B u + C with the control differences; its roots in (0, 1) are the
    // extrema between the keys.
    const BezierSegment g = bezierSegment(a, b, ci);
    const double d0 = g.y1 - g.y0, d1 = g.y2 - g.y1, d2 = g.y3 - g.y2;
    const double A = d0 - 2.0 * d1 + d2, B = d1 - d0, C = d0;
    auto consider = [&](double u) {
        if (u > 0.0 && u < 1.0) {
            const double y = cubic(g.y0, g.y1, g.y2, g.y3, u);
            lo = std::min(lo, y);
            hi = std::max(hi, y);
        }
    };
    if (std::abs(A) < 1e-12 * (std::abs(B) + std::abs(C) + 1e-300)) {
        if (B != 0.0)
            consider(-C / (2.0 * B));
    } else {
        const double disc = B * B - A * C;
        if (disc >= 0.0) {
            const double r = std::sqrt(disc);
            consider((-B + r) / A);
            consider((-B - r) / A);
        }
    }
    return {lo, hi};
}

AnimationValue Animation::evaluate(double t) const
{
    const AnimationKey& first = keys.front();
    if (keys.size() == 1 || t <= first.time)
        return first.value;
    const AnimationKey& last = keys.back();
    if (t >= last.time)
        return last.value;
    // The segment [keys[i], keys[i+1]) holding t.
    const auto after = std::upper_bound(keys.begin(), keys.end(), t,
                                        [](double time, const AnimationKey& k) { return time < k.time; });
    const AnimationKey& a = *(after - 1);
    const AnimationKey& b = *after;
    const double span = b.time - a.time;
    switch (a.interpolation) {
    case Interpolation::Constant:
        return a.value;
    case Interpolation::Linear: {
        const double s = (t - a.time) / span;
        AnimationValue v{};
        for (int c = 0; c < components; ++c) {
            const auto i = static_cast<std::size_t>(c);
            v[i] = a.value[i] + (b.value[i] - a.value[i]) * s;
        }
        return v;
    }
    case Interpolation::Bezier: {
        // Clamp each handle's time length to the segment, scaling its value offset with it.
        const double outLen = std::max(a.out.time, 0.0), inLen = std::max(-b.in.time, 0.0);
        const double outScale = outLen > span ? span / outLen : 1.0;
        const double inScale = inLen > span ? span / inLen : 1.0;
        const double x1 = a.time + outLen * outScale;
        const double x2 = b.time - inLen * inScale;
        const double u = solveBezierParameter(a.time, x1, x2, b.time, t);
        AnimationValue v{};
        for (int c = 0; c < components; ++c) {
            const auto i = static_cast<std::size_t>(c);
            const double y1 = a.value[i] + a.out.value[i] * (outLen > 0.0 ? outScale : 1.0);
            const double y2 = b.value[i] + b.in.value[i] * (inLen > 0.0 ? inScale : 1.0);
            v[i] = cubic(a.value[i], y1, y2, b.value[i], u);
        }
        return v;
    }
    }
    return a.value;
}

std::optional<AnimationProblem> Animation::validate(double lo, double hi, bool loOpen, bool hiOpen) const
{
    if (keys.empty())
        return AnimationProblem{-1, "", "needs at least one key"};
    const int n = components;
    for (std::size_t i = 0; i < keys.size(); ++i) {
        const AnimationKey& k = keys[i];
        const int ki = static_cast<int>(i);
        if (!std::isfinite(k.time))
            return AnimationProblem{ki, "frame", "must be a finite number"};
        if (i > 0 && !(k.time > keys[i - 1].time))
            return AnimationProblem{ki, "frame", "must be after the previous key's frame (" + num(keys[i - 1].time) + ")"};
        if (!finiteValue(k.value, n))
            return AnimationProblem{ki, "value", "must be finite"};
        for (int c = 0; c < n; ++c) {
            const double v = k.value[static_cast<std::size_t>(c)];
            const bool below = loOpen ? !(v > lo) : !(v >= lo);
            const bool above = hiOpen ? !(v < hi) : !(v <= hi);
            if (below || above)
                return AnimationProblem{ki, "value",
                                        "must be in " + std::string(loOpen ? "(" : "[") + num(lo) + ", " + num(hi)
                                            + (hiOpen ? ")" : "]") + " (is " + num(v) + ")"};
        }
        if (!std::isfinite(k.in.time) || !finiteValue(k.in.value, n))
            return AnimationProblem{ki, "in", "must be finite"};
        if (!std::isfinite(k.out.time) || !finiteValue(k.out.value, n))
            return AnimationProblem{ki, "out", "must be finite"};
        if (k.in.time > 0.0)
            return AnimationProblem{ki, "in", "must point back in time (its frame offset must be <= 0)"};
        if (k.out.time < 0.0)
            return AnimationProblem{ki, "out", "must point forward in time (its frame offset must be >= 0)"};
    }
    return std::nullopt;
}

std::optional<std::size_t> Animation::keyAt(double t) const
{
    for (std::size_t i = 0; i < keys.size(); ++i)
        if (keys[i].time == t)
            return i;
    return std::nullopt;
}

std::size_t Animation::insertKey(const AnimationKey& key)
{
    const auto at = std::lower_bound(keys.begin(), keys.end(), key.time,
                                     [](const AnimationKey& k, double time) { return k.time < time; });
    if (at != keys.end() && at->time == key.time) {
        *at = key;
        return static_cast<std::size_t>(at - keys.begin());
    }
    const auto index = static_cast<std::size_t>(at - keys.begin());
    keys.insert(at, key);
    return index;
}

Animation Animation::scaledTime(double factor) const
{
    Animation out = *this;
    for (AnimationKey& k : out.keys) {
        k.time *= factor;
        k.in.time *= factor;
        k.out.time *= factor;
    }
    return out;
}

} // namespace ks::sim
