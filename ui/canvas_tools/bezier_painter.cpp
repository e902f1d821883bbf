#include "canvas_tools/bezier_painter.h"

namespace ks::ui {

namespace {

QPointF q(const geometry::Point& p)
{
    return {p.x(), p.y()};
}

} // namespace

void appendBezier(QPainterPath& out, const geometry::BezierPath& path)
{
    if (path.nodes.empty())
        return;
    out.moveTo(q(path.nodes.front().p));
    for (int i = 0, n = geometry::segmentCount(path); i < n; ++i) {
        const geometry::CubicSegment s = geometry::segment(path, i);
        if (s.straight)
            out.lineTo(q(s.p3));
        else
            out.cubicTo(q(s.p1), q(s.p2), q(s.p3));
    }
    if (path.closed)
        out.closeSubpath();
}

QPainterPath painterPath(const geometry::BezierShape& shape)
{
    QPainterPath out;
    out.setFillRule(shape.rule == geometry::FillRule::NonZero ? Qt::WindingFill : Qt::OddEvenFill);
    for (const geometry::BezierPath& path : shape.paths)
        appendBezier(out, path);
    return out;
}

} // namespace ks::ui
