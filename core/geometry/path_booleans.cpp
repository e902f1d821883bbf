#include "geometry/path_booleans.h"

#include "geometry/shape_error.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_set_2.h>

#include <algorithm>
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <utility>

namespace ks::geometry {

namespace {

using Kernel = CGAL::Epeck;
using PolygonSet = CGAL::Polygon_set_2<Kernel>;
using Polygon2 = PolygonSet::Polygon_2;
using PolygonWithHoles2 = PolygonSet::Polygon_with_holes_2;

Polygon2 polygonOf(const Ring& ring, bool counterClockwise)
{
    Polygon2 polygon;
    for (const Point& p : ring.points)
        polygon.push_back(Kernel::Point_2(p.x(), p.y()));
    if (polygon.is_counterclockwise_oriented() != counterClockwise)
        polygon.reverse_orientation();
    return polygon;
}

Ring ringOf(const Polygon2& polygon)
{
    Ring ring;
    ring.points.reserve(polygon.size());
    for (auto v = polygon.vertices_begin(); v != polygon.vertices_end(); ++v)
        ring.points.emplace_back(CGAL::to_double(v->x()), CGAL::to_double(v->y()));
    return ring;
}

/// The polygon set of a shape's area: its parts are disjoint, so each is one more join.
PolygonSet setOf(const Shape& shape)
{
    PolygonSet set;
    for (const PolygonWithHoles& part : shape.parts) {
        if (part.outer.points.size() < 3)
            continue;
        PolygonWithHoles2 pwh(polygonOf(part.outer, true));
        for (const Ring& hole : part.holes)
            if (hole.points.size() >= 3)
                pwh.add_hole(polygonOf(hole, false));
        set.join(pwh);
    }
    return set;
}

using PointKey = std::pair<double, double>;

/// Where a flattened point of an operand lies: curved segment `segment` of path `path` of operand
/// `operand`, point `index` of its flattening (0: the segment's first node).
struct PieceRef
{
    std::size_t operand = 0;
    std::size_t path = 0;
    int segment = 0;
};

/// The flattened points of one curved segment, both nodes included, and its control points.
struct FlatSegment
{
    std::vector<Point> points;
    CubicSegment cubic;
};

/// A ring of the result as a path: where a run of its vertices is exactly one whole curved segment
/// of an operand (its first node, its flattened points in order, its last node; either direction),
/// the run becomes that segment's two nodes with its handles; every other vertex is a corner node.
BezierPath curvesOf(const Ring& ring, const std::map<PointKey, std::vector<PieceRef>>& starts,
                    const std::vector<std::vector<std::vector<FlatSegment>>>& segments)
{
    const std::size_t m = ring.points.size();
    std::vector<bool> interior(m, false);
    std::vector<std::optional<Point>> in(m), out(m);
    const auto key = [&](std::size_t i) { return PointKey{ring.points[i % m].x(), ring.points[i % m].y()}; };
    for (std::size_t i = 0; i < m; ++i) {
        const auto found = starts.find(key(i));
        if (found == starts.end())
            continue;
        for (const PieceRef& ref : found->second) {
            const FlatSegment& f = segments[ref.operand][ref.path][static_cast<std::size_t>(ref.segment)];
            const std::size_t n = f.points.size() - 1; // vertices the run spans after its start
            if (n >= m || interior[i] || out[i])
                continue;
            // Forward from the first node, or backward from the last one (f's end at i).
            for (const bool forward : {true, false}) {
                bool same = true;
                for (std::size_t t = 0; t <= n && same; ++t) {
                    const Point& want = forward ? f.points[t] : f.points[n - t];
                    same = key(i + t) == PointKey{want.x(), want.y()};
                }
                bool free = same;
                for (std::size_t t = 1; t < n && free; ++t)
                    free = !interior[(i + t) % m];
                if (!free || in[(i + n) % m])
                    continue;
                for (std::size_t t = 1; t < n; ++t)
                    interior[(i + t) % m] = true;
                out[i] = forward ? f.cubic.p1 : f.cubic.p2;
                in[(i + n) % m] = forward ? f.cubic.p2 : f.cubic.p1;
                break;
            }
            if (out[i])
                break;
        }
    }
    BezierPath path;
    for (std::size_t i = 0; i < m; ++i)
        if (!interior[i])
            path.nodes.push_back(PathNode{ring.points[i], in[i], out[i]});
    return path;
}

} // namespace

Point applyAffine(const Affine& m, const Point& p)
{
    return {m[0] * p.x() + m[1] * p.y() + m[2], m[3] * p.x() + m[4] * p.y() + m[5]};
}

BezierShape mapped(const BezierShape& shape, const Affine& m)
{
    BezierShape out = shape;
    // A reflection turns every path the other way, which nonzero does not mind (all of them turn).
    for (BezierPath& path : out.paths) {
        for (PathNode& n : path.nodes) {
            n.p = applyAffine(m, n.p);
            if (n.in)
                n.in = applyAffine(m, *n.in);
            if (n.out)
                n.out = applyAffine(m, *n.out);
        }
    }
    return out;
}

Shape booleanFill(BooleanOp op, const std::vector<Shape>& operands)
{
    if (operands.empty())
        throw ShapeError("a Boolean operation needs at least one shape");
    PolygonSet result = setOf(operands.front());
    for (std::size_t i = 1; i < operands.size(); ++i) {
        const PolygonSet other = setOf(operands[i]);
        switch (op) {
        case BooleanOp::Union:
            result.join(other);
            break;
        case BooleanOp::Difference:
            result.difference(other);
            break;
        case BooleanOp::Intersection:
            result.intersection(other);
            break;
        case BooleanOp::Exclusion:
            result.symmetric_difference(other);
            break;
        }
    }
    std::vector<PolygonWithHoles2> polygons;
    result.polygons_with_holes(std::back_inserter(polygons));
    Shape out;
    for (const PolygonWithHoles2& pwh : polygons) {
        if (pwh.is_unbounded())
            continue;
        PolygonWithHoles part;
        part.outer = ringOf(pwh.outer_boundary());
        for (auto h = pwh.holes_begin(); h != pwh.holes_end(); ++h)
            part.holes.push_back(ringOf(*h));
        out.parts.push_back(std::move(part));
    }
    return out;
}

BezierShape booleanOf(BooleanOp op, const std::vector<BezierShape>& operands)
{
    if (operands.empty())
        throw ShapeError("a Boolean operation needs at least one shape");
    std::vector<Shape> fills;
    fills.reserve(operands.size());
    for (const BezierShape& shape : operands)
        fills.push_back(fillOf(shape));
    const Shape filled = booleanFill(op, fills);

    // Every ring of the result, outer boundaries each followed by its holes (fillOf's nesting).
    std::vector<const Ring*> rings;
    for (const PolygonWithHoles& part : filled.parts) {
        rings.push_back(&part.outer);
        for (const Ring& hole : part.holes)
            rings.push_back(&hole);
    }
    BezierShape out;
    out.rule = FillRule::EvenOdd;
    out.paths.resize(rings.size());
    std::vector<bool> matched(rings.size(), false);

    // A path that comes through whole is a ring with exactly its flattened vertices (fillOf
    // flattens with the same tolerance, and a vertex made from input doubles rounds back to itself;
    // a crossing is a new vertex).
    for (const BezierShape& shape : operands) {
        const double tolerance = flatnessFor(shape);
        for (const BezierPath& path : shape.paths) {
            const std::vector<Point> flat = flatten(path, tolerance);
            if (flat.size() < 3)
                continue;
            std::set<PointKey> keys;
            for (const Point& p : flat)
                keys.emplace(p.x(), p.y());
            if (keys.size() != flat.size())
                continue; // a path through one point twice: not a simple ring
            for (std::size_t r = 0; r < rings.size(); ++r) {
                if (matched[r] || rings[r]->points.size() != flat.size())
                    continue;
                const bool same = std::all_of(rings[r]->points.begin(), rings[r]->points.end(),
                                              [&](const Point& p) { return keys.count({p.x(), p.y()}) != 0; });
                if (!same)
                    continue;
                matched[r] = true;
                out.paths[r] = path;
                out.paths[r].closed = true; // an open path's fill closes it with a line anyway
                break;
            }
        }
    }
    // The other rings keep every curved segment that comes through whole (cut only at its nodes):
    // runs of their vertices that are a segment's flattening from node to node.
    std::map<PointKey, std::vector<PieceRef>> starts;
    std::vector<std::vector<std::vector<FlatSegment>>> segments(operands.size());
    for (std::size_t o = 0; o < operands.size(); ++o) {
        const double tolerance = flatnessFor(operands[o]);
        segments[o].resize(operands[o].paths.size());
        for (std::size_t j = 0; j < operands[o].paths.size(); ++j) {
            const BezierPath& path = operands[o].paths[j];
            for (int i = 0, n = segmentCount(path); i < n; ++i) {
                BezierPath one;
                one.closed = false;
                const CubicSegment cubic = segment(path, i);
                one.nodes = {PathNode{cubic.p0, {}, cubic.p1}, PathNode{cubic.p3, cubic.p2, {}}};
                FlatSegment f{cubic.straight ? std::vector<Point>{} : flatten(one, tolerance), cubic};
                if (!cubic.straight) {
                    const PieceRef ref{o, j, static_cast<int>(segments[o][j].size())};
                    starts[{cubic.p0.x(), cubic.p0.y()}].push_back(ref);
                    starts[{cubic.p3.x(), cubic.p3.y()}].push_back(ref);
                }
                segments[o][j].push_back(std::move(f));
            }
        }
    }
    for (std::size_t r = 0; r < rings.size(); ++r)
        if (!matched[r])
            out.paths[r] = curvesOf(*rings[r], starts, segments);
    return out;
}

} // namespace ks::geometry
