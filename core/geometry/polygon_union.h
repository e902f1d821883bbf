#pragma once

#include "geometry/shape.h"

#include <cstddef>
#include <vector>

namespace ks::geometry {

enum class FillRule { EvenOdd, NonZero };

/// Closed polylines that fill an area by a fill rule, like one SVG element's flattened path. The
/// rings may cross themselves and each other.
struct FilledRings
{
    std::vector<Ring> rings;
    FillRule rule = FillRule::NonZero;
};

/// Bounds on what one union may cost. All segments (and the clip rectangle's) go into one exact
/// arrangement built by a plane sweep, O((n + k) log n) for n segments and k crossings, each crossing
/// one exact construction from input points. The sweep counts its work as it runs, one unit per
/// event (a segment end or a crossing), and gives up once kMaxUnionWork units are spent; there is no
/// separate count of crossings beforehand. Measured (tests/bench/bench_limits.cpp, 2 shared cores):
/// the 62-path clip-art scorpion (~3k segments) fills in well under a second, a 3,000-segment
/// self-crossing rosette likewise, and an input that spends the whole budget is refused within a
/// few seconds.
inline constexpr std::size_t kMaxUnionSegments = 100'000;
inline constexpr std::size_t kMaxUnionWork = 150'000;

struct UnionResult
{
    Shape shape;       ///< outer boundaries counter-clockwise, holes clockwise, disjoint parts
    bool clipped = false; ///< some filled area lay outside the clip rectangle and was cut off
};

/// The union of the filled areas of `areas`, each under its own fill rule, intersected with the
/// rectangle `clip` (unless it is empty). Exact (CGAL's arrangements and Boolean set operations
/// over exact constructions); only the result's vertices are rounded to double. Throws ShapeError
/// when the input has more than kMaxUnionSegments segments or its sweep spends kMaxUnionWork.
UnionResult filledUnion(const std::vector<FilledRings>& areas, const Bounds& clip);

} // namespace ks::geometry
