#pragma once

#include "geometry/mesh.h"
#include "geometry/shape.h"

namespace ks::geometry {

/// The solid swept by `shape` (in the plane z = 0) from z = -depth / 2 to z = +depth / 2, as a
/// closed, consistently oriented triangle mesh (outward normals): the shape's constrained
/// triangulation as the two caps and a wall of two triangles on every boundary edge, the caps
/// and walls sharing their vertices. Sampled with MeshSampler, it is the extruded shape's surface
/// (caps and walls) or its volume. Throws ShapeError for an invalid shape (normalized()'s
/// message) or a depth that is not positive and finite.
Mesh extrude(const Shape& shape, double depth);

} // namespace ks::geometry
