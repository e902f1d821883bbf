#pragma once

#include "geometry/shape.h"

namespace ks::geometry {

/// Uniform scale + translation that fits `content` into `target` shrunk by `margin` on every side,
/// centred (aspect ratio kept). Maps p to scale * p + offset.
struct FitTransform
{
    double scale = 1.0;
    Point offset{0.0, 0.0};

    Point apply(const Point& p) const { return scale * p + offset; }
};

/// The fit of `content` into `target` with `margin`; throws ShapeError when content is empty or
/// has no extent, or the margin leaves no room.
FitTransform fitTransform(const Bounds& content, const Bounds& target, double margin);

/// `shape` scaled uniformly and centred inside `target` minus `margin` (the quick command and the
/// editor place imported shapes with it).
Shape fitted(const Shape& shape, const Bounds& target, double margin);

} // namespace ks::geometry
