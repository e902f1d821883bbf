#pragma once

#include "geometry/bezier_path.h"

#include <QPainterPath>

namespace ks::ui {

/// The path as Qt draws it: cubicTo for curved segments, lineTo for straight ones, closed when the
/// path is closed.
void appendBezier(QPainterPath& out, const geometry::BezierPath& path);
/// Every path of the shape, with Qt's fill rule for its rule (winding for nonzero).
QPainterPath painterPath(const geometry::BezierShape& shape);

} // namespace ks::ui
