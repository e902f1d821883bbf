#pragma once

#include "geometry/bezier_path.h"
#include "geometry/shape.h"

#include <array>
#include <vector>

namespace ks::geometry {

/// The Boolean operations of a vector editor's Path menu.
enum class BooleanOp
{
    Union,        ///< the area of any operand
    Difference,   ///< the first operand minus all the others
    Intersection, ///< the area common to every operand
    Exclusion,    ///< the area an odd number of operands cover
};

/// `op` applied to the filled areas of `operands` (each under its own fill rule, all in one frame),
/// exactly: each operand's fill is flattened as fillOf() does, and CGAL's Boolean set operations
/// (Polygon_set_2 over exact constructions) combine them; only the result's vertices are rounded to
/// double. The result is one shape under the even-odd rule, one path per boundary ring (outer
/// boundaries and holes). A ring of the result that is an operand's path come through whole (the
/// same flattened vertices, in either direction) is that path itself, Bézier handles and all; every
/// other ring is a corner path on the flattened outline. Empty (no paths) when nothing is left.
/// Throws ShapeError for an operand fillOf() refuses or fewer than one operand.
BezierShape booleanOf(BooleanOp op, const std::vector<BezierShape>& operands);

/// `op` on polygon areas (normalized() ones or anything fillOf() gives): the area booleanOf()
/// fills, as polygons with holes (outer counter-clockwise, holes clockwise).
Shape booleanFill(BooleanOp op, const std::vector<Shape>& operands);

/// An affine map of the plane, x' = m[0] x + m[1] y + m[2], y' = m[3] x + m[4] y + m[5].
using Affine = std::array<double, 6>;
inline constexpr Affine kIdentity{1.0, 0.0, 0.0, 0.0, 1.0, 0.0};

Point applyAffine(const Affine& m, const Point& p);
/// Every node and handle mapped (a cubic's image under an affine map is the cubic of the mapped
/// control points, so the curve is exactly the mapped curve).
BezierShape mapped(const BezierShape& shape, const Affine& m);

} // namespace ks::geometry
