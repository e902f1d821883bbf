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
/// separate count of crossings beforehand. Measured (Release, 2 shared cores): 64 overlapping
/// self-crossing cubic paths (tests/data/overlapping_blobs.svg) import in 0.22 s and a 3,000-segment
/// self-crossing star (~30k crossings, tests/data/star_3000.svg) in 1.1-1.3 s, most of it
/// validating the many-part even-odd result; spending the whole budget takes 0.8-1.4 s on non-degenerate
/// crossings and 3 s on 3,001 nearly concurrent chords (each such crossing falls back to exact
/// arithmetic).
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
