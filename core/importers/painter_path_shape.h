#pragma once

#include "geometry/bezier_path.h"
#include "geometry/polygon_union.h"
#include "geometry/shape.h"

#include <QPainterPath>
#include <vector>

namespace ks::importers {

/// The segments flattening may still make, shared by every path of one input: no more than the
/// union accepts (geometry::kMaxUnionSegments), so a tiny tolerance (a curve in a 1e6-times scaled
/// SVG group) is refused when it runs out instead of splitting each curve into 2^18 segments.
struct SegmentBudget
{
    std::size_t left = geometry::kMaxUnionSegments;
};

/// Flattens every curve of `path` into line segments that stay within `tolerance` of the curve
/// (adaptive subdivision), keeping the fill rule. The result has only MoveTo/LineTo elements.
/// Each element is taken from `budget`; throws geometry::ShapeError when it is used up.
QPainterPath flattenedPath(const QPainterPath& path, double tolerance, SegmentBudget& budget);

/// Closed rings of a polygonal path (one per subpath, in path coordinates, y as in the path).
std::vector<geometry::Ring> pathRings(const QPainterPath& polygonalPath);

/// The rings of `path` with curves flattened within `tolerance`, and its fill rule, in path
/// coordinates: the input of geometry::filledUnion.
geometry::FilledRings filledRings(const QPainterPath& path, double tolerance);

/// The filled area of `path` (its own fill rule) as a shape in a y-up frame: curves flattened
/// within `tolerance`, overlaps merged with simplified(), then (x, y) -> (x, yFlip - y) and rings
/// classified outer/hole by nesting. Not validated: callers run geometry::normalized().
geometry::Shape shapeFromPainterPath(const QPainterPath& path, double tolerance, double yFlip = 0.0);

/// The subpaths of `path` as closed Bézier paths in a y-up frame, (x, y) -> (x, yFlip - y): lines
/// become corner segments and cubics keep their control points (Qt stores quadratics and arcs as
/// cubics), so the outline is the path's own curve, not a flattening. A subpath that ends where it
/// began is closed there; one that does not is closed by a line, as the fill closes it. Subpaths
/// of fewer than two points are dropped. The fill rule is the path's (winding: nonzero).
geometry::BezierShape bezierShapeOf(const QPainterPath& path, double yFlip = 0.0);

} // namespace ks::importers
