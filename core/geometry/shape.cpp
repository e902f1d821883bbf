#include "geometry/shape.h"

#include <algorithm>
#include <cmath>

namespace ks::geometry {

double signedArea(const Ring& ring)
{
    const auto& p = ring.points;
    double twice = 0.0;
    for (std::size_t i = 0, n = p.size(); i < n; ++i) {
        const Point& a = p[i];
        const Point& b = p[(i + 1) % n];
        twice += a.x() * b.y() - b.x() * a.y();
    }
    return 0.5 * twice;
}

double area(const Shape& shape)
{
    double total = 0.0;
    for (const auto& part : shape.parts) {
        total += std::abs(signedArea(part.outer));
        for (const auto& hole : part.holes)
            total -= std::abs(signedArea(hole));
    }
    return total;
}

Bounds bounds(const Shape& shape)
{
    Bounds b;
    for (const auto& part : shape.parts) {
        for (const Point& p : part.outer.points) {
            if (b.empty) {
                b.min = b.max = p;
                b.empty = false;
            } else {
                b.min = b.min.cwiseMin(p);
                b.max = b.max.cwiseMax(p);
            }
        }
    }
    return b;
}

} // namespace ks::geometry
