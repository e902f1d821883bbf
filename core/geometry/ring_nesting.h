#pragma once

#include "geometry/shape.h"

#include <vector>

namespace ks::geometry {

/// Builds a shape from closed rings that do not cross (glyph outlines after Qt's simplified(),
/// marching-squares contours): a ring inside an even number of others is an outer boundary, one
/// inside an odd number is a hole of the smallest ring around it. Orientation of the input is
/// ignored (normalized() fixes it); rings with fewer than 3 vertices or no area are dropped.
Shape shapeFromNestedRings(std::vector<Ring> rings);

} // namespace ks::geometry
