#include "geometry/shape_fit.h"

#include "geometry/shape_error.h"

#include <algorithm>
#include <cmath>

namespace ks::geometry {

FitTransform fitTransform(const Bounds& content, const Bounds& target, double margin)
{
    if (content.empty)
        throw ShapeError("fit: the shape is empty");
    if (target.empty || !std::isfinite(margin) || margin < 0.0)
        throw ShapeError("fit: the target rectangle is empty or the margin is negative");
    const Point size = content.max - content.min;
    const Point room = (target.max - target.min) - Point(2.0 * margin, 2.0 * margin);
    if (!(room.x() > 0.0 && room.y() > 0.0))
        throw ShapeError("fit: the margin leaves no room in the target rectangle");
    if (!(size.x() > 0.0 || size.y() > 0.0))
        throw ShapeError("fit: the shape has no extent");
    const double sx = size.x() > 0.0 ? room.x() / size.x() : INFINITY;
    const double sy = size.y() > 0.0 ? room.y() / size.y() : INFINITY;
    FitTransform t;
    t.scale = std::min(sx, sy);
    const Point contentCentre = 0.5 * (content.min + content.max);
    const Point targetCentre = 0.5 * (target.min + target.max);
    t.offset = targetCentre - t.scale * contentCentre;
    return t;
}

Shape fitted(const Shape& shape, const Bounds& target, double margin)
{
    const FitTransform t = fitTransform(bounds(shape), target, margin);
    Shape out = shape;
    for (auto& part : out.parts) {
        for (Point& p : part.outer.points)
            p = t.apply(p);
        for (auto& hole : part.holes)
            for (Point& p : hole.points)
                p = t.apply(p);
    }
    return out;
}

} // namespace ks::geometry
