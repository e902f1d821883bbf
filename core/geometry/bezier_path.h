#pragma once

#include "geometry/polygon_union.h"
#include "geometry/shape.h"

#include <optional>
#include <vector>

namespace ks::geometry {

/// One node of a path: its position and, for a curve, absolute handle positions. A missing
/// handle is a corner on that side: the segment leaves (or arrives) as a straight line would.
struct PathNode
{
    Point p{0.0, 0.0};
    std::optional<Point> in;  ///< handle of the segment arriving at p
    std::optional<Point> out; ///< handle of the segment leaving p

    bool operator==(const PathNode&) const = default;
};

/// A sequence of cubic Bézier segments, node i to node i + 1 (and the last back to the first when
/// closed). A segment without handles is a straight line.
struct BezierPath
{
    std::vector<PathNode> nodes;
    bool closed = true;

    bool operator==(const BezierPath&) const = default;
};

/// A drawn shape: the area its paths enclose under `rule` (open paths are closed by a straight
/// line for the fill, as in SVG).
struct BezierShape
{
    std::vector<BezierPath> paths;
    FillRule rule = FillRule::NonZero;

    bool operator==(const BezierShape&) const = default;
};

/// The four control points of segment `i` of `path` (from node i to node i + 1, wrapping).
struct CubicSegment
{
    Point p0, p1, p2, p3;
    bool straight = true; ///< both handles missing
};

/// Flattening tolerance relative to the shape's size (its bounds' diagonal), so a target is the
/// same at any zoom. With 1e-4 a flattened circle loses 3.4e-4 of its area (the chords lie inside).
inline constexpr double kRelativeFlatness = 1e-4;
/// Most line pieces one segment is cut into, whatever its curvature.
inline constexpr int kMaxPiecesPerSegment = 1024;

/// Number of segments of a path (nodes - 1 open, nodes closed; 0 for fewer than 2 nodes).
int segmentCount(const BezierPath& path);
CubicSegment segment(const BezierPath& path, int i);

/// The point at parameter t in [0, 1] of a cubic.
Point pointAt(const CubicSegment& s, double t);

/// The path as a polyline whose distance to the curve is at most `tolerance`: each curved
/// segment is cut into n uniform pieces with n from the flatness bound
/// (max deviation <= 3/4 max(|p0 - 2 p1 + p2|, |p1 - 2 p2 + p3|) / n^2). A closed path's last
/// point is not repeated.
std::vector<Point> flatten(const BezierPath& path, double tolerance);

/// Bounds of every node and handle (they contain the curve).
Bounds bounds(const BezierShape& shape);

/// The flattening tolerance for `shape`: kRelativeFlatness times its bounds' diagonal.
double flatnessFor(const BezierShape& shape);

/// The filled area as polygons with holes, ready for validation and sampling. A shape of corner
/// nodes only whose rings nest without crossing (every shape drawn before curves, every migrated
/// `polygons`) gives exactly the polygons it was made from; anything else goes through the exact
/// union under the fill rule. Throws ShapeError on an empty or hopeless shape.
Shape fillOf(const BezierShape& shape);

/// Corner paths, one per ring (outer boundaries and holes), even-odd when there are holes so the
/// area is the polygons' whatever the rings' orientation.
BezierShape pathsFrom(const Shape& polygons);

/// A circle or ellipse as four cubic arcs (handles at kappa = 4 (sqrt 2 - 1) / 3 of the radii),
/// counter-clockwise from (cx + rx, cy).
BezierPath ellipsePath(Point center, double rx, double ry);

/// A rectangle with corners rounded by `radius` (clamped to half the shorter side) as cubic arcs;
/// radius 0 gives a plain four-corner rectangle. Counter-clockwise from the bottom-left.
BezierPath roundedRectPath(Point min, Point max, double radius);

/// Splits segment `i` of `path` at parameter t by de Casteljau: a node is inserted after node i
/// with the two halves' handles; the curve is unchanged. Returns the new node's index.
int splitSegment(BezierPath& path, int i, double t);

/// The segment and parameter of the point of `path` nearest to `p`, and its distance (sampled
/// then refined; good to well below a pixel for picking).
struct SegmentHit
{
    int segment = -1;
    double t = 0.0;
    double distance = 0.0;
};
SegmentHit nearestOnPath(const BezierPath& path, const Point& p);

} // namespace ks::geometry
