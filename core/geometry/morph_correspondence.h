#pragma once

#include "geometry/shape.h"

#include <vector>

// Private helpers of Morph (morph.cpp): ring resampling, the Sederberg & Greenwood (1992) work and
// its dynamic-programming minimisation, and position-based matching of parts and holes. Public
// only so tests can compare the chosen correspondence with naive ones.
namespace ks::geometry {

/// Weights of the two work terms (MorphDef::stretchWeight / bendWeight).
struct MorphWorkWeights
{
    double stretch = 1.0;
    double bend = 1.0;
};

/// Two rings' vertex lists of equal length: source[k] moves to target[k].
struct RingCorrespondence
{
    std::vector<Point> source;
    std::vector<Point> target;
    double work = 0.0; ///< SG92 work of the chosen correspondence path
};

/// `ring` resampled to exactly `n` vertices by arc length, starting at vertex 0. A ring with at
/// most `n` vertices keeps every vertex (its corners) and spreads the extra ones over the edges in
/// proportion to their length; a finer ring gets `n` vertices at equal arc-length steps.
std::vector<Point> resampleRing(const std::vector<Point>& ring, int n);

/// Minimum-work correspondence of two resampled closed rings (same orientation): a monotone path
/// over the source x target vertex grid from (0, r) round to (n, r + m), each step mapping an arc of
/// 1..4 edges of one ring linearly onto an arc of 1..4 edges of the other; every start rotation r
/// of the target tried for rings of up to 48 vertices, every 4th and a window around the best
/// three up to 192, coarse to fine (the best at half resolution first) beyond. Work = SG92 stretching +
/// bending plus a placement term (morph_correspondence.cpp). Both returned lists hold every vertex of their
/// ring in order, plus partners at equal arc fraction for the other ring's vertices inside a step, so neither
/// has duplicate points.
RingCorrespondence correspondRings(const std::vector<Point>& source, const std::vector<Point>& target,
                                   MorphWorkWeights weights);

/// Work of the naive 1:1 correspondence source[i] <-> target[(i + rotation) % n] (rings of equal
/// size n), under the same work model as correspondRings().
double diagonalWork(const std::vector<Point>& source, const std::vector<Point>& target, int rotation,
                    MorphWorkWeights weights);

/// Minimum-cost matching of two point sets by Euclidean distance (Hungarian): result[i] is the index
/// of b matched to a[i], or -1 for the |a| - |b| points of a left unmatched when a is larger.
std::vector<int> matchByDistance(const std::vector<Point>& a, const std::vector<Point>& b);

} // namespace ks::geometry
