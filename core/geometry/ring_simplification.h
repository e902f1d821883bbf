#pragma once

#include "geometry/shape.h"

#include <cstddef>

namespace ks::geometry {

/// Shapes with at most this many vertices in all are kept exactly as they are (every glyph, logo
/// and drawn polygon of the examples): only far denser outlines are simplified.
inline constexpr std::size_t kSimplifyAboveVertices = 20'000;

/// How far a simplified outline may move from the original, as a fraction of the diagonal of the
/// shape's bounding box: 1e-5 is a hundredth of the spacing of 20M particles spread over a square
/// box (2.2e-4 of its diagonal), so no particle count the limits accept could show the difference.
inline constexpr double kSimplifyTolerance = 1.0e-5;

/// `shape` with each ring simplified by Douglas-Peucker (no vertex removed that would move the
/// outline by more than kSimplifyTolerance of the shape's size), then validated again; if the
/// simplified rings touch or cross (possible only where the drawing ran closer than the tolerance)
/// the shape is returned as it was. Shapes with at most kSimplifyAboveVertices vertices are
/// returned unchanged. Expects a normalized() shape.
Shape simplifiedForSampling(const Shape& shape);

/// Every vertex of every ring.
std::size_t vertexCount(const Shape& shape);

} // namespace ks::geometry
