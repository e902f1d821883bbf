#include "geometry/ring_simplification.h"

#include "geometry/shape_error.h"
#include "geometry/shape_validation.h"

#include <algorithm>
#include <utility>
#include <vector>

namespace ks::geometry {

namespace {

double squaredDistanceToSegment(const Point& p, const Point& a, const Point& b)
{
    const Point ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (a + t * ab - p).squaredNorm();
}

/// Douglas-Peucker on points[first..last] (inclusive), marking the vertices to keep. An explicit
/// stack: a million-vertex ring would be a million-deep recursion in the worst case.
void douglasPeucker(const std::vector<Point>& points, std::size_t first, std::size_t last, double tolerance2,
                    std::vector<char>& keep)
{
    std::vector<std::pair<std::size_t, std::size_t>> stack{{first, last}};
    while (!stack.empty()) {
        const auto [a, b] = stack.back();
        stack.pop_back();
        double worst = -1.0;
        std::size_t worstAt = a;
        for (std::size_t i = a + 1; i < b; ++i) {
            const double d = squaredDistanceToSegment(points[i], points[a], points[b % points.size()]);
            if (d > worst) {
                worst = d;
                worstAt = i;
            }
        }
        if (worst > tolerance2) {
            keep[worstAt] = 1;
            stack.emplace_back(a, worstAt);
            stack.emplace_back(worstAt, b);
        }
    }
}

Ring simplifiedRing(const Ring& ring, double tolerance)
{
    const std::vector<Point>& p = ring.points;
    const std::size_t n = p.size();
    if (n <= 4)
        return ring;
    // A closed ring is two chains between vertex 0 and the vertex farthest from it.
    std::size_t far = 1;
    for (std::size_t i = 2; i < n; ++i)
        if ((p[i] - p[0]).squaredNorm() > (p[far] - p[0]).squaredNorm())
            far = i;
    std::vector<char> keep(n, 0);
    keep[0] = keep[far] = 1;
    douglasPeucker(p, 0, far, tolerance * tolerance, keep);
    douglasPeucker(p, far, n, tolerance * tolerance, keep); // index n is vertex 0 again
    Ring out;
    for (std::size_t i = 0; i < n; ++i)
        if (keep[i])
            out.points.push_back(p[i]);
    return out.points.size() >= 3 ? out : ring;
}

} // namespace

std::size_t vertexCount(const Shape& shape)
{
    std::size_t n = 0;
    for (const PolygonWithHoles& part : shape.parts) {
        n += part.outer.points.size();
        for (const Ring& hole : part.holes)
            n += hole.points.size();
    }
    return n;
}

Shape simplifiedForSampling(const Shape& shape)
{
    if (vertexCount(shape) <= kSimplifyAboveVertices)
        return shape;
    const Bounds box = bounds(shape);
    const double tolerance = kSimplifyTolerance * (box.max - box.min).norm();
    Shape out;
    for (const PolygonWithHoles& part : shape.parts) {
        PolygonWithHoles simple;
        simple.outer = simplifiedRing(part.outer, tolerance);
        for (const Ring& hole : part.holes)
            simple.holes.push_back(simplifiedRing(hole, tolerance));
        out.parts.push_back(std::move(simple));
    }
    // Rings simplified one by one may come to touch where they ran closer than the tolerance: then
    // the shape is kept as it was.
    try {
        return normalized(out);
    } catch (const ShapeError&) {
        return shape;
    }
}

} // namespace ks::geometry
