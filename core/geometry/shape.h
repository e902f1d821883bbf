#pragma once

#include <Eigen/Core>

#include <vector>

namespace ks::geometry {

using Point = Eigen::Vector2d;

/// A closed ring of vertices; the last vertex connects back to the first (not repeated).
struct Ring
{
    std::vector<Point> points;

    bool operator==(const Ring&) const = default;
};

/// One connected filled region: an outer boundary (counter-clockwise once validated) and holes
/// (clockwise once validated), each hole strictly inside the outer boundary.
struct PolygonWithHoles
{
    Ring outer;
    std::vector<Ring> holes;

    bool operator==(const PolygonWithHoles&) const = default;
};

/// What a keyframe forms: one or more disjoint parts ("Howdy" is five, "i" is two). Plain data;
/// the CGAL machinery that validates, triangulates and samples it lives in the .cpp files.
struct Shape
{
    std::vector<PolygonWithHoles> parts;

    bool operator==(const Shape&) const = default;
};

struct Bounds
{
    Point min{0.0, 0.0};
    Point max{0.0, 0.0};
    bool empty = true;

    bool operator==(const Bounds&) const = default;
};

/// Signed area of a ring (shoelace): positive when counter-clockwise.
double signedArea(const Ring& ring);

/// Filled area of a shape: outer areas minus hole areas, orientation-independent.
double area(const Shape& shape);

/// Axis-aligned bounds of every vertex of the shape.
Bounds bounds(const Shape& shape);

} // namespace ks::geometry
