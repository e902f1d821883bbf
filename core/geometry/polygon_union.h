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

/// Bounds on what one union may cost. The exact union costs O((n + k) log n) for n segments and k
/// crossings, but each crossing is an exact construction, and near-degenerate ones (many almost
/// concurrent chords) are the expensive kind: measured, star polygons of 150, 200 and 300 chords
/// (7k, 13k, 30k crossings) take 0.05, 0.9 and 2.2 s, a circle of 100k segments 2.6 s (500k:
/// 14 s, 630 MB). An input beyond these bounds is refused before any exact construction.
inline constexpr std::size_t kMaxUnionSegments = 100'000;
inline constexpr std::size_t kMaxUnionCrossings = 10'000;
/// Pairs of segments whose bounding boxes overlap, each tested for a crossing (~50 ns a pair).
inline constexpr std::size_t kMaxUnionBoxPairs = 5'000'000;

struct UnionResult
{
    Shape shape;       ///< outer boundaries counter-clockwise, holes clockwise, disjoint parts
    bool clipped = false; ///< some filled area lay outside the clip rectangle and was cut off
};

/// The union of the filled areas of `areas`, each under its own fill rule, intersected with the
/// rectangle `clip` (unless it is empty). Exact (CGAL's arrangements and Boolean set operations
/// over exact constructions); only the result's vertices are rounded to double. Throws ShapeError
/// when the input exceeds kMaxUnionSegments, kMaxUnionCrossings (crossings of all segments, within
/// and between the areas) or kMaxUnionBoxPairs.
UnionResult filledUnion(const std::vector<FilledRings>& areas, const Bounds& clip);

} // namespace ks::geometry
