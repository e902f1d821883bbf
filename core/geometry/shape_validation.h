#pragma once

#include "geometry/shape.h"

namespace ks::geometry {

/// Validates and normalises: drops duplicate/collinear-degenerate vertices, outer CCW, holes CW,
/// rejects < 3 vertices, zero area, non-finite coords, self-intersection (say where), holes
/// outside their outer boundary, holes inside other holes and overlapping parts. Rings that only
/// touch (share a vertex, or a vertex lies on another edge) are accepted: the triangulation
/// handles them. Throws ShapeError.
Shape normalized(const Shape& shape);

} // namespace ks::geometry
