#pragma once

#include "geometry/shape.h"

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace ks::geometry {

enum class SamplingMethod
{
    UniformRandom, ///< the paper's §5 method: triangle picked by area, then barycentric sampling
    BlueNoise,     ///< Poisson-disk fill (Bridson 2007): even, no clumps, exactly `count` points
};

/// A validated, triangulated shape that answers sampling and point queries. Construction does the
/// expensive part once (normalisation + CGAL constrained Delaunay triangulation with holes); every
/// query is const and thread-safe.
class ShapeSampler
{
public:
    /// Normalises (see normalized()) and triangulates; throws ShapeError on bad shapes.
    explicit ShapeSampler(const Shape& shape);
    ~ShapeSampler();
    ShapeSampler(ShapeSampler&&) noexcept;
    ShapeSampler& operator=(ShapeSampler&&) noexcept;

    /// Exactly `count` points inside the shape, a pure function of (shape, count, method, seed).
    /// BlueNoise picks the disk radius from area/count (see blueNoiseRadius()), shrinks it by 10%
    /// and refills until at least `count` points fit, then thins the surplus by repeatedly
    /// removing the point with the closest neighbour, so spacing never drops below the radius.
    /// The fill grows tiles of the shape on all threads, with the same points for any thread count.
    /// BlueNoise throws ShapeError when the bounding box is so much larger than the area (a long
    /// thin diagonal sliver) that its acceleration grid would need more than 2^26 cells.
    std::vector<Point> sample(std::size_t count, SamplingMethod method, std::uint64_t seed) const;

    /// Closed point-in-shape test (points on the boundary count as inside).
    bool contains(const Point& p) const;
    /// Filled area (sum of the domain triangles).
    double area() const;
    /// Area centroid of the filled region.
    Point centroid() const;
    /// Euclidean distance from p to the nearest boundary edge (outer or hole), whichever side p is.
    double distanceToBoundary(const Point& p) const;
    /// Triangles of the domain (holes excluded), counter-clockwise.
    const std::vector<std::array<Point, 3>>& triangles() const;
    /// The normalised shape the sampler was built from.
    const Shape& shape() const;
    /// First Poisson-disk radius tried for `count` points: sqrt(kBlueNoiseDensity * area / count).
    double blueNoiseRadius(std::size_t count) const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

/// Fraction of A / r^2 that a Bridson fill reaches (random close packing of disks of diameter r
/// covers ~0.55 of the plane, i.e. N ~ 0.7 A / r^2); a little under it so the first fill overshoots.
inline constexpr double kBlueNoiseDensity = 0.62;

} // namespace ks::geometry
