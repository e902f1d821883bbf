#include "importers/painter_path_shape.h"

#include "geometry/ring_nesting.h"
#include "geometry/shape_error.h"

#include <cmath>
#include <string>

namespace ks::importers {
namespace {

/// Distance from the control points to the chord bounds the curve's distance from it.
double flatness(const QPointF& p0, const QPointF& c1, const QPointF& c2, const QPointF& p3)
{
    const QPointF d = p3 - p0;
    const double len = std::hypot(d.x(), d.y());
    auto dist = [&](const QPointF& c) {
        if (len == 0.0)
            return std::hypot(c.x() - p0.x(), c.y() - p0.y());
        return std::abs((c.x() - p0.x()) * d.y() - (c.y() - p0.y()) * d.x()) / len;
    };
    return std::max(dist(c1), dist(c2));
}

void take(SegmentBudget& budget)
{
    if (budget.left == 0)
        throw geometry::ShapeError("the outlines have more than " + std::to_string(geometry::kMaxUnionSegments) +
                                   " segments once their curves are flattened");
    --budget.left;
}

void flattenCubic(QPainterPath& out, const QPointF& p0, const QPointF& c1, const QPointF& c2,
                  const QPointF& p3, double tolerance, int depth, SegmentBudget& budget)
{
    if (depth >= 18 || flatness(p0, c1, c2, p3) <= tolerance) {
        take(budget);
        out.lineTo(p3);
        return;
    }
    // de Casteljau split at t = 1/2.
    const QPointF a = (p0 + c1) / 2, b = (c1 + c2) / 2, c = (c2 + p3) / 2;
    const QPointF ab = (a + b) / 2, bc = (b + c) / 2, mid = (ab + bc) / 2;
    flattenCubic(out, p0, a, ab, mid, tolerance, depth + 1, budget);
    flattenCubic(out, mid, bc, c, p3, tolerance, depth + 1, budget);
}

} // namespace

QPainterPath flattenedPath(const QPainterPath& path, double tolerance, SegmentBudget& budget)
{
    QPainterPath out;
    out.setFillRule(path.fillRule());
    QPointF current;
    for (int i = 0; i < path.elementCount(); ++i) {
        const QPainterPath::Element e = path.elementAt(i);
        switch (e.type) {
        case QPainterPath::MoveToElement:
            take(budget);
            out.moveTo(e);
            current = e;
            break;
        case QPainterPath::LineToElement:
            take(budget);
            out.lineTo(e);
            current = e;
            break;
        case QPainterPath::CurveToElement: {
            const QPointF c1 = e, c2 = path.elementAt(i + 1), p3 = path.elementAt(i + 2);
            flattenCubic(out, current, c1, c2, p3, tolerance, 0, budget);
            current = p3;
            i += 2;
            break;
        }
        case QPainterPath::CurveToDataElement:
            break; // consumed with its CurveToElement
        }
    }
    return out;
}

std::vector<geometry::Ring> pathRings(const QPainterPath& polygonalPath)
{
    std::vector<geometry::Ring> rings;
    for (int i = 0; i < polygonalPath.elementCount(); ++i) {
        const QPainterPath::Element e = polygonalPath.elementAt(i);
        if (e.type == QPainterPath::MoveToElement || rings.empty())
            rings.emplace_back();
        rings.back().points.emplace_back(e.x, e.y);
    }
    return rings;
}

geometry::FilledRings filledRings(const QPainterPath& path, double tolerance)
{
    geometry::FilledRings area;
    SegmentBudget budget;
    area.rings = pathRings(flattenedPath(path, tolerance, budget));
    area.rule = path.fillRule() == Qt::OddEvenFill ? geometry::FillRule::EvenOdd : geometry::FillRule::NonZero;
    return area;
}

geometry::Shape shapeFromPainterPath(const QPainterPath& path, double tolerance, double yFlip)
{
    SegmentBudget budget;
    const QPainterPath merged = flattenedPath(path, tolerance, budget).simplified();
    std::vector<geometry::Ring> rings = pathRings(merged);
    for (auto& r : rings)
        for (auto& p : r.points)
            p.y() = yFlip - p.y();
    return geometry::shapeFromNestedRings(std::move(rings));
}

geometry::BezierShape bezierShapeOf(const QPainterPath& path, double yFlip)
{
    geometry::BezierShape out;
    out.rule = path.fillRule() == Qt::WindingFill ? geometry::FillRule::NonZero : geometry::FillRule::EvenOdd;
    const auto at = [yFlip](const QPointF& q) { return geometry::Point(q.x(), yFlip - q.y()); };
    geometry::BezierPath current;
    const auto finish = [&] {
        auto& nodes = current.nodes;
        // The closing point repeats the first: the first node takes its in handle.
        if (nodes.size() >= 2 && nodes.back().p == nodes.front().p) {
            nodes.front().in = nodes.back().in;
            nodes.pop_back();
        }
        if (nodes.size() >= 2) {
            current.closed = true;
            out.paths.push_back(std::move(current));
        }
        current = geometry::BezierPath{};
    };
    for (int i = 0; i < path.elementCount(); ++i) {
        const QPainterPath::Element e = path.elementAt(i);
        switch (e.type) {
        case QPainterPath::MoveToElement:
            finish();
            current.nodes.push_back(geometry::PathNode{at(e), {}, {}});
            break;
        case QPainterPath::LineToElement:
            if (current.nodes.empty() || current.nodes.back().p != at(e))
                current.nodes.push_back(geometry::PathNode{at(e), {}, {}});
            break;
        case QPainterPath::CurveToElement: {
            if (i + 2 >= path.elementCount() || current.nodes.empty())
                break;
            const QPainterPath::Element c2 = path.elementAt(i + 1);
            const QPainterPath::Element end = path.elementAt(i + 2);
            current.nodes.back().out = at(e);
            current.nodes.push_back(geometry::PathNode{at(end), at(c2), {}});
            i += 2;
            break;
        }
        case QPainterPath::CurveToDataElement:
            break;
        }
    }
    finish();
    return out;
}

} // namespace ks::importers
