#include "canvas_tools/snapper.h"

#include <algorithm>
#include <cmath>

namespace ks::ui {

void Snapper::setGridSpacing(double spacing)
{
    if (spacing > 0.0 && std::isfinite(spacing))
        m_grid = spacing;
}

void Snapper::clearGuides(Qt::Orientation orientation)
{
    std::erase_if(m_guides, [&](const Guide& g) { return g.orientation == orientation; });
}

void Snapper::removeGuide(std::size_t index)
{
    if (index < m_guides.size())
        m_guides.erase(m_guides.begin() + static_cast<std::ptrdiff_t>(index));
}

Snapper::Result Snapper::snap(QPointF p, const doc::Scene& scene, const PlacementOf& placement, double radius,
                              std::optional<std::uint32_t> exceptShape) const
{
    Result r{p, Kind::None, Kind::None};
    if (!m_enabled)
        return r;
    const doc::Settings& s = scene.settings;
    const double h = s.viewHeight;
    const double w = h * s.width / std::max(1, s.height);
    const double left = s.viewCenterX - w / 2, right = s.viewCenterX + w / 2;
    const double bottom = s.viewCenterY - h / 2, top = s.viewCenterY + h / 2;

    // 1. Points: nodes of the other drawn shapes, the frame's corners and centre.
    double best = radius;
    std::optional<QPointF> point;
    Kind pointKind = Kind::None;
    const auto consider = [&](QPointF c, Kind kind) {
        const double d = std::hypot(c.x() - p.x(), c.y() - p.y());
        if (d <= best) {
            best = d;
            point = c;
            pointKind = kind;
        }
    };
    for (const doc::Shape& shape : scene.shapes) {
        if (shape.origin != doc::ShapeOrigin::Drawn || shape.placement.fit || shape.id == exceptShape)
            continue;
        const QTransform t = placement(shape.id);
        for (const auto& path : shape.paths.paths)
            for (const auto& n : path.nodes)
                consider(t.map(QPointF(n.p.x(), n.p.y())), Kind::Node);
    }
    for (const double x : {left, s.viewCenterX, right})
        for (const double y : {bottom, s.viewCenterY, top})
            if ((x == s.viewCenterX) == (y == s.viewCenterY)) // the corners and the centre
                consider(QPointF(x, y), Kind::Frame);
    if (point) {
        r.point = *point;
        r.x = r.y = pointKind;
        return r;
    }

    // 2. Lines, each coordinate on its own: guides, the frame's edges and centre lines.
    const auto nearestLine = [&](double v, Qt::Orientation guideOrientation, std::initializer_list<double> frame,
                                 double& out) {
        double bestD = radius;
        Kind kind = Kind::None;
        for (const Guide& g : m_guides) {
            if (g.orientation == guideOrientation && std::abs(g.position - v) <= bestD) {
                bestD = std::abs(g.position - v);
                out = g.position;
                kind = Kind::Guide;
            }
        }
        for (const double f : frame) {
            if (std::abs(f - v) < bestD) {
                bestD = std::abs(f - v);
                out = f;
                kind = Kind::Frame;
            }
        }
        return kind;
    };
    double x = p.x(), y = p.y();
    r.x = nearestLine(p.x(), Qt::Vertical, {left, s.viewCenterX, right}, x);
    r.y = nearestLine(p.y(), Qt::Horizontal, {bottom, s.viewCenterY, top}, y);

    // 3. The grid for whatever did not snap to a line.
    if (r.x == Kind::None) {
        x = std::round(p.x() / m_grid) * m_grid;
        r.x = Kind::Grid;
    }
    if (r.y == Kind::None) {
        y = std::round(p.y() / m_grid) * m_grid;
        r.y = Kind::Grid;
    }
    r.point = QPointF(x, y);
    return r;
}

} // namespace ks::ui
