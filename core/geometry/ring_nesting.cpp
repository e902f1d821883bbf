#include "geometry/ring_nesting.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace ks::geometry {
namespace {

bool insideRing(const Ring& r, const Point& p)
{
    bool inside = false;
    for (std::size_t i = 0, n = r.points.size(), j = n - 1; i < n; j = i++) {
        const Point& a = r.points[i];
        const Point& b = r.points[j];
        if ((a.y() > p.y()) != (b.y() > p.y()) &&
            p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
            inside = !inside;
    }
    return inside;
}

struct Info
{
    double absArea;
    Bounds box;
};

} // namespace

Shape shapeFromNestedRings(std::vector<Ring> rings)
{
    std::vector<Info> info;
    std::vector<Ring> kept;
    for (Ring& r : rings) {
        if (r.points.size() >= 3 && r.points.front() == r.points.back())
            r.points.pop_back();
        const double a = std::abs(signedArea(r));
        if (r.points.size() < 3 || !(a > 0.0))
            continue;
        Bounds b{r.points.front(), r.points.front(), false};
        for (const Point& p : r.points) {
            b.min = b.min.cwiseMin(p);
            b.max = b.max.cwiseMax(p);
        }
        info.push_back({a, b});
        kept.push_back(std::move(r));
    }
    const std::size_t n = kept.size();
    // Larger rings first: only a larger ring can contain a smaller one.
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return info[a].absArea > info[b].absArea; });

    std::vector<int> depth(n, 0);
    std::vector<long> parent(n, -1); // smallest containing ring
    for (std::size_t oi = 0; oi < n; ++oi) {
        const std::size_t i = order[oi];
        const Ring& ri = kept[i];
        for (std::size_t oj = 0; oj < oi; ++oj) {
            const std::size_t j = order[oj];
            const Bounds& bj = info[j].box;
            const Bounds& bi = info[i].box;
            if (bi.min.x() < bj.min.x() || bi.min.y() < bj.min.y() || bi.max.x() > bj.max.x() ||
                bi.max.y() > bj.max.y())
                continue;
            // Rings may touch, so a single vertex can sit on the other ring: vote over a few.
            const std::size_t votes = std::min<std::size_t>(5, ri.points.size());
            std::size_t in = 0;
            for (std::size_t v = 0; v < votes; ++v)
                in += insideRing(kept[j], ri.points[v * ri.points.size() / votes]) ? 1 : 0;
            if (2 * in > votes) {
                ++depth[i];
                parent[i] = static_cast<long>(j); // later j in `order` are smaller
            }
        }
    }
    Shape shape;
    std::vector<long> partOf(n, -1);
    for (std::size_t i : order) {
        if (depth[i] % 2 == 0) {
            partOf[i] = static_cast<long>(shape.parts.size());
            shape.parts.push_back(PolygonWithHoles{kept[i], {}});
        }
    }
    for (std::size_t i : order) {
        if (depth[i] % 2 == 1 && parent[i] >= 0 && partOf[static_cast<std::size_t>(parent[i])] >= 0)
            shape.parts[static_cast<std::size_t>(partOf[static_cast<std::size_t>(parent[i])])]
                .holes.push_back(kept[i]);
    }
    return shape;
}

} // namespace ks::geometry
