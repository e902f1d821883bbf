#pragma once

#include "geometry/shape.h"

#include <cmath>
#include <numbers>

// Hand-built shapes shared by the geometry tests: polygons with holes whose exact areas are known.
namespace ks::geometry::test {

inline Ring rect(double x0, double y0, double x1, double y1)
{
    return Ring{{Point(x0, y0), Point(x1, y0), Point(x1, y1), Point(x0, y1)}};
}

inline Ring circle(Point c, double r, int n, bool clockwise = false)
{
    Ring ring;
    for (int i = 0; i < n; ++i) {
        const double a = 2.0 * std::numbers::pi * (clockwise ? -i : i) / n;
        ring.points.push_back(c + r * Point(std::cos(a), std::sin(a)));
    }
    return ring;
}

/// Block letter "B": a 6x10 slab with two 2x2.5 rectangular holes.
inline Shape letterB()
{
    return Shape{{PolygonWithHoles{rect(0, 0, 6, 10), {rect(2, 1.5, 4, 4), rect(2, 6, 4, 8.5)}}}};
}

/// "O": a disk of radius 5 with a hole of radius 3.
inline Shape letterO()
{
    return Shape{{PolygonWithHoles{circle({0, 0}, 5, 96), {circle({0, 0}, 3, 96)}}}};
}

/// "8": two stacked rings touching nothing: outer figure made of a rectangle with two round holes.
inline Shape letter8()
{
    return Shape{{PolygonWithHoles{rect(-3, -6, 3, 6), {circle({0, -3}, 1.5, 48), circle({0, 3}, 1.5, 48)}}}};
}

/// Annulus with an island inside its hole (two parts, the second inside the first one's hole).
inline Shape ringWithIsland()
{
    return Shape{{PolygonWithHoles{circle({0, 0}, 10, 128), {circle({0, 0}, 6, 128)}},
                  PolygonWithHoles{circle({0, 0}, 2, 64), {}}}};
}

} // namespace ks::geometry::test
