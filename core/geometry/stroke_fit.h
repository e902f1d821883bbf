#pragma once

#include "geometry/bezier_path.h"

#include <cstddef>
#include <vector>

namespace ks::geometry {

/// The stroke resampled at even steps of `spacing` along its length (a closed stroke along its
/// closing segment too), keeping its first point and, when open, its last: pointer events come
/// bunched where the hand slowed and far apart where it sped, and a closed stroke's closing gap
/// may be long; smoothing wants even steps.
std::vector<Point> resampleStroke(const std::vector<Point>& points, double spacing, bool closed);

/// A pointer stroke smoothed by `passes` rounds of the [1/4, 1/2, 1/4] filter (each point moves
/// towards the mean of its neighbours; an open stroke keeps its two ends, a closed one wraps).
/// Jitter of a pixel or two goes, the stroke's shape stays (Synfig's draw tool smooths likewise).
std::vector<Point> smoothStroke(const std::vector<Point>& points, int passes, bool closed);

/// Indices (increasing) of the points that CGAL's Polyline_simplification_2 keeps with the squared
/// distance cost stopped above tolerance²: the polyline through them passes within `tolerance` of
/// every input point and does not cross itself where the input did not. An open stroke keeps both
/// ends; a closed one may start anywhere. Consecutive repeated points must be removed first.
std::vector<std::size_t> simplifyStroke(const std::vector<Point>& points, double tolerance, bool closed);

/// The stroke as few cubic Bézier segments: repeated points dropped, the polyline simplified
/// (simplifyStroke), then cubics fitted (least squares with fixed end tangents, Schneider's
/// "An algorithm for automatically fitting digitized curves", Graphics Gems 1990) from each kept
/// point over as many following kept points as one cubic covers within `tolerance` of every
/// input point it spans. Tangents at the kept points come from their simplified neighbours, so
/// joins are smooth (handles in line) unless the stroke turns by more than 60° there, which is a
/// corner. The path's first node is the stroke's first point, an open path's last its last.
BezierPath fitStroke(const std::vector<Point>& points, double tolerance, bool closed);

} // namespace ks::geometry
