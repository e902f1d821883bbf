#pragma once

// Private to keyswarm_geometry: the Poisson-disk fill behind ShapeSampler's BlueNoise sampling.

#include "geometry/shape.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace ks::geometry {

/// What a fill needs to know of its domain.
struct FillDomain
{
    Bounds bounds;
    double area = 0.0;
    std::function<bool(const Point&)> contains; ///< closed point-in-domain test
    std::function<Point(std::uint64_t)> dart;   ///< uniform point number `id` of the seed's dart stream
};

/// Bridson 2007, "Fast Poisson disk sampling in arbitrary dimensions": every point at least
/// `radius` from every other, grown from active points by trying 30 candidates in the annulus
/// [r, 2r] and re-seeded from the domain's darts until they stop finding free space; tiles of the
/// domain grow in parallel (Wei 2008 phase groups) on `threads` threads (0: the machine's). A pure
/// function of (domain, radius, seed): the same points for any `threads`. Throws ShapeError when
/// the acceleration grid would need more than 2^26 cells (a long thin diagonal sliver).
std::vector<Point> poissonDiskFill(const FillDomain& domain, double radius, std::uint64_t seed,
                                   std::size_t threads = 0);

} // namespace ks::geometry
