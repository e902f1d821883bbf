#include "geometry/morph_correspondence.h"

#include "geometry/hungarian.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace ks::geometry {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// Weight of the placement term (see WorkModel); 10 makes a half-turned correspondence of two
/// unit-RMS rings (mean |s^ - t^|^2 ~ 2-4) cost more than several mismatched corners.
constexpr double kPlacementWeight = 10.0;

/// Longest stretch of either ring one DP step may map onto a single edge of the other: slopes of the
/// correspondence between 1/kMaxStep and kMaxStep.
constexpr int kMaxStep = 4;

/// MorphDef's default `samples`: the resolution the stretching work is scaled for.
constexpr double kReferenceSamples = 96.0;

/// Signed turning angle at each vertex of a closed ring (0 on straight runs, > 0 turning left).
std::vector<double> turningAngles(const std::vector<Point>& p)
{
    const std::size_t n = p.size();
    std::vector<double> a(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        const Point in = p[i] - p[(i + n - 1) % n];
        const Point out = p[(i + 1) % n] - p[i];
        const double c = in.x() * out.y() - in.y() * out.x();
        const double d = in.dot(out);
        a[i] = (c == 0.0 && d == 0.0) ? 0.0 : std::atan2(c, d);
    }
    return a;
}

/// Vertices relative to the ring's vertex mean, in units of their RMS distance from it.
std::vector<Point> normalizedRing(const std::vector<Point>& p)
{
    Point c(0.0, 0.0);
    for (const Point& q : p)
        c += q;
    c /= static_cast<double>(p.size());
    double rms = 0.0;
    for (const Point& q : p)
        rms += (q - c).squaredNorm();
    rms = std::sqrt(rms / static_cast<double>(p.size()));
    std::vector<Point> out;
    out.reserve(p.size());
    for (const Point& q : p)
        out.push_back(rms > 0.0 ? Point((q - c) / rms) : Point(0.0, 0.0));
    return out;
}

std::vector<double> edgeLengths(const std::vector<Point>& p)
{
    const std::size_t n = p.size();
    std::vector<double> l(n);
    for (std::size_t i = 0; i < n; ++i)
        l[i] = (p[(i + 1) % n] - p[i]).norm();
    return l;
}

/// The work of a correspondence path, tabulated once so each DP transition is a few adds.
/// A step (i, j) -> (i + a, j + b), 1 <= a, b <= kMaxStep, maps the source arc of a edges linearly
/// onto the target arc of b edges (the interior vertices of each get a partner at the same arc
/// fraction on the other, so nothing repeats). Its work (SG92, for arcs instead of edges):
///   stretching  ws (Lb - La)^2 / ((La + Lb) L)  (L = mean perimeter / 96: dimensionless, and the
///               same for a strained stretch of outline whatever `samples` is),
///   bending     wb (x - y)^2 at the node reached (turning angles x, y) and wb x^2 (or y^2) at each
///               interior vertex, whose partner lies on a straight piece,
///   placement   kPlacementWeight |s^ - t^|^2 / (mean ring size) at the node reached.
/// SG92's work is blind to placement (invariant under rotation), but B(t) interpolates positions,
/// so a correspondence that turns the shape half round would collapse B(t) through a point; s^, t^
/// are the vertices relative to their ring's centroid in units of its RMS radius, so the placement
/// term is small for the upright correspondence and independent of position and scale.
struct WorkModel
{
    static constexpr int kSteps = kMaxStep * kMaxStep;
    /// Largest n * m whose step costs are tabulated (32 MB); beyond it they are computed per cell.
    static constexpr std::size_t kTabulateLimit = std::size_t(1) << 18;
    int n = 0, m = 0;
    std::vector<double> cumS, cumT; ///< arc length up to vertex k (cumT over two turns of t)
    /// When tabulated, [(i * m + v) * kSteps + (a - 1) * kMaxStep + (b - 1)]: stretching + interior
    /// bending of the step of a source edges ending at source vertex i and b target edges ending at
    /// target vertex v (rotation-independent: the rotation only shifts which v a grid column is).
    std::vector<double> steps;
    std::vector<double> node; ///< when tabulated, [i * m + v]: wb (as[i] - at[v])^2 + placement(i, v)

    WorkModel(const std::vector<Point>& s, const std::vector<Point>& t, MorphWorkWeights w)
        : n(static_cast<int>(s.size())), m(static_cast<int>(t.size())), m_weights(w)
    {
        const auto ls = edgeLengths(s), lt = edgeLengths(t);
        m_as = turningAngles(s);
        m_at = turningAngles(t);
        const double perimeter =
            std::accumulate(ls.begin(), ls.end(), 0.0) + std::accumulate(lt.begin(), lt.end(), 0.0);
        // Stretching in units of 1/kReferenceSamples of the mean perimeter (the mean edge length at
        // the default 96 samples), so a strained stretch of outline costs the same at any `samples`.
        m_meanEdge = perimeter > 0.0 ? perimeter / (2.0 * kReferenceSamples) : 1.0;
        cumS.assign(n + 1, 0.0);
        for (int i = 0; i < n; ++i)
            cumS[i + 1] = cumS[i] + ls[i];
        cumT.assign(2 * m + 1, 0.0);
        for (int j = 0; j < 2 * m; ++j)
            cumT[j + 1] = cumT[j] + lt[j % m];
        // Arc length and interior bending of the a edges ending at vertex i (cyclic).
        auto arcs = [&](const std::vector<double>& len, const std::vector<double>& turn, int count) {
            std::vector<std::array<double, 2 * kMaxStep>> out(count);
            for (int i = 0; i < count; ++i) {
                double arc = 0.0, bend = 0.0;
                for (int a = 1; a <= kMaxStep; ++a) {
                    arc += len[((i - a) % count + count) % count];
                    out[i][a - 1] = arc;
                    out[i][kMaxStep + a - 1] = bend;
                    const double x = turn[((i - a) % count + count) % count];
                    bend += w.bend * x * x;
                }
            }
            return out;
        };
        m_arcS = arcs(ls, m_as, n);
        m_arcT = arcs(lt, m_at, m);
        m_sn = normalizedRing(s);
        m_tn = normalizedRing(t);
        m_placeScale = kPlacementWeight / (0.5 * (n + m));
        if (static_cast<std::size_t>(n) * m > kTabulateLimit)
            return;
        steps.resize(static_cast<std::size_t>(n) * m * kSteps);
        node.resize(static_cast<std::size_t>(n) * m);
        for (int i = 0; i < n; ++i) {
            for (int v = 0; v < m; ++v) {
                const std::size_t k = static_cast<std::size_t>(i) * m + v;
                fillSteps(i, v, &steps[k * kSteps]);
                node[k] = nodeCost(i, v);
            }
        }
    }

    bool tabulated() const { return !node.empty(); }

    /// The kSteps step costs into node (source vertex i, target vertex v), from the table or `buf`.
    const double* stepsInto(int i, int v, double* buf) const
    {
        if (tabulated())
            return &steps[(static_cast<std::size_t>(i) * m + v) * kSteps];
        fillSteps(i, v, buf);
        return buf;
    }
    double nodeInto(int i, int v) const
    {
        return tabulated() ? node[static_cast<std::size_t>(i) * m + v] : nodeCost(i, v);
    }

    /// Work of the step (i - a, j - b) -> (i, j), the target rotated to start at vertex r.
    double step(int i, int j, int a, int b, int r) const
    {
        double buf[kSteps];
        const int si = i % n, v = (r + j) % m;
        return stepsInto(si, v, buf)[(a - 1) * kMaxStep + (b - 1)] + nodeInto(si, v);
    }

private:
    void fillSteps(int i, int v, double* out) const
    {
        for (int a = 1; a <= kMaxStep; ++a) {
            for (int b = 1; b <= kMaxStep; ++b) {
                const double la = m_arcS[i][a - 1], lb = m_arcT[v][b - 1];
                const double stretch =
                    la + lb > 0.0 ? m_weights.stretch * (lb - la) * (lb - la) / ((la + lb) * m_meanEdge)
                                  : 0.0;
                out[(a - 1) * kMaxStep + (b - 1)] =
                    stretch + m_arcS[i][kMaxStep + a - 1] + m_arcT[v][kMaxStep + b - 1];
            }
        }
    }
    double nodeCost(int i, int v) const
    {
        const double d = m_as[i] - m_at[v];
        return m_weights.bend * d * d + m_placeScale * (m_sn[i] - m_tn[v]).squaredNorm();
    }

    MorphWorkWeights m_weights;
    double m_meanEdge = 1.0, m_placeScale = 0.0;
    std::vector<double> m_as, m_at;
    std::vector<std::array<double, 2 * kMaxStep>> m_arcS, m_arcT;
    std::vector<Point> m_sn, m_tn;
};

/// Minimum work of a path (0,0) -> (n,m) of steps (a, b); `choice` (if given) records the step
/// into each node as a * (kMaxStep + 1) + b. Ties prefer the smaller code (diagonal (1,1) first).
double pathCost(const WorkModel& w, int r, std::vector<std::uint8_t>* choice)
{
    const int n = w.n, m = w.m;
    // kMaxStep + 1 rolling rows, padded by kMaxStep columns of infinity on the left.
    constexpr int kRows = kMaxStep + 1;
    const std::size_t stride = static_cast<std::size_t>(m) + 1 + kMaxStep;
    std::vector<double> cost(kRows * stride, kInf);
    auto row = [&](int i) { return &cost[static_cast<std::size_t>(i % kRows) * stride + kMaxStep]; };
    row(0)[0] = 0.0;
    double buf[WorkModel::kSteps];
    for (int i = 1; i <= n; ++i) {
        const int si = i == n ? 0 : i;
        const int maxA = std::min(kMaxStep, i);
        double* out = row(i);
        std::fill(out - kMaxStep, out + m + 1, kInf);
        for (int j = 1; j <= m; ++j) {
            const int v = r + j >= m ? (r + j >= 2 * m ? r + j - 2 * m : r + j - m) : r + j;
            const double* step = w.stepsInto(si, v, buf);
            double best = kInf;
            int code = 0;
            for (int a = 1; a <= maxA; ++a) {
                const double* from = row(i - a) + j;
                for (int b = 1; b <= kMaxStep; ++b) {
                    const double c = from[-b] + step[(a - 1) * kMaxStep + (b - 1)];
                    if (c < best) {
                        best = c;
                        code = a * (kMaxStep + 1) + b;
                    }
                }
            }
            out[j] = best + w.nodeInto(si, v);
            if (choice)
                (*choice)[static_cast<std::size_t>(i) * (m + 1) + j] = static_cast<std::uint8_t>(code);
        }
    }
    return row(n)[m];
}

/// Rotations to try: all of them for rings of <= 48 vertices; up to 192, every 4th and then a full
/// window around the three best (the work changes smoothly with the rotation on resampled rings);
/// beyond, coarse to fine: the best rotation of both rings at half resolution (every other vertex),
/// then the 5 rotations around twice it.
int bestRotation(const std::vector<Point>& s, const std::vector<Point>& t, MorphWorkWeights weights,
                 const WorkModel& w)
{
    const int m = w.m;
    int best = 0;
    double bestCost = kInf;
    auto tryRotation = [&](int r) {
        r = ((r % m) + m) % m;
        const double c = pathCost(w, r, nullptr);
        if (c < bestCost || (c == bestCost && r < best)) {
            bestCost = c;
            best = r;
        }
    };
    if (m <= 48) {
        for (int r = 0; r < m; ++r)
            tryRotation(r);
    } else if (m <= 192) {
        constexpr int kStride = 4;
        std::vector<std::pair<double, int>> coarse;
        for (int r = 0; r < m; r += kStride)
            coarse.emplace_back(pathCost(w, r, nullptr), r);
        std::sort(coarse.begin(), coarse.end());
        coarse.resize(std::min<std::size_t>(3, coarse.size()));
        for (const auto& [cost, r0] : coarse) {
            for (int d = -kStride + 1; d < kStride; ++d)
                tryRotation(r0 + d);
        }
    } else {
        std::vector<Point> hs, ht;
        for (std::size_t i = 0; i < s.size(); i += 2)
            hs.push_back(s[i]);
        for (std::size_t j = 0; j < t.size(); j += 2)
            ht.push_back(t[j]);
        const WorkModel half(hs, ht, weights);
        const int r2 = bestRotation(hs, ht, weights, half);
        for (int d = -2; d <= 2; ++d)
            tryRotation(2 * r2 + d);
    }
    return best;
}

} // namespace

std::vector<Point> resampleRing(const std::vector<Point>& ring, int n)
{
    const std::size_t v = ring.size();
    const auto len = edgeLengths(ring);
    const double perimeter = std::accumulate(len.begin(), len.end(), 0.0);
    std::vector<Point> out;
    out.reserve(static_cast<std::size_t>(n));
    if (v <= static_cast<std::size_t>(n)) {
        // Largest-remainder apportionment of the extra vertices by edge length (ties: lower edge).
        const std::size_t extra = static_cast<std::size_t>(n) - v;
        std::vector<std::size_t> count(v);
        std::vector<std::pair<double, std::size_t>> remainder(v);
        std::size_t given = 0;
        for (std::size_t k = 0; k < v; ++k) {
            const double quota = static_cast<double>(extra) * len[k] / perimeter;
            count[k] = static_cast<std::size_t>(std::floor(quota));
            given += count[k];
            remainder[k] = {quota - std::floor(quota), k};
        }
        std::stable_sort(remainder.begin(), remainder.end(),
                         [](const auto& a, const auto& b) { return a.first > b.first; });
        for (std::size_t q = 0; given < extra; ++q, ++given)
            ++count[remainder[q % v].second];
        for (std::size_t k = 0; k < v; ++k) {
            const Point& a = ring[k];
            const Point& b = ring[(k + 1) % v];
            out.push_back(a);
            for (std::size_t q = 1; q <= count[k]; ++q)
                out.push_back(a + (static_cast<double>(q) / static_cast<double>(count[k] + 1)) * (b - a));
        }
        return out;
    }
    const double step = perimeter / n;
    std::size_t edge = 0;
    double edgeStart = 0.0;
    for (int s = 0; s < n; ++s) {
        const double arc = s * step;
        while (edge + 1 < v && edgeStart + len[edge] <= arc) {
            edgeStart += len[edge];
            ++edge;
        }
        const double f = len[edge] > 0.0 ? std::clamp((arc - edgeStart) / len[edge], 0.0, 1.0) : 0.0;
        out.push_back(ring[edge] + f * (ring[(edge + 1) % v] - ring[edge]));
    }
    return out;
}

RingCorrespondence correspondRings(const std::vector<Point>& source, const std::vector<Point>& target,
                                   MorphWorkWeights weights)
{
    const WorkModel w(source, target, weights);
    const int n = w.n, m = w.m;
    const int r = bestRotation(source, target, weights, w);
    const std::size_t stride = static_cast<std::size_t>(m) + 1;
    std::vector<std::uint8_t> choice(static_cast<std::size_t>(n + 1) * stride, 0);
    RingCorrespondence out;
    out.work = pathCost(w, r, &choice);

    std::vector<std::pair<int, int>> nodes{{n, m}};
    while (nodes.back() != std::pair{0, 0}) {
        const auto [i, j] = nodes.back();
        const int code = choice[static_cast<std::size_t>(i) * stride + j];
        nodes.emplace_back(i - code / (kMaxStep + 1), j - code % (kMaxStep + 1));
    }
    std::reverse(nodes.begin(), nodes.end());
    // Each step's interior vertices, merged by arc fraction, get partners on the other arc.
    for (std::size_t k = 0; k + 1 < nodes.size(); ++k) {
        const auto [i0, j0] = nodes[k];
        const auto [i1, j1] = nodes[k + 1];
        const int t0 = (r + j0) % m;
        out.source.push_back(source[i0]);
        out.target.push_back(target[t0]);
        const double la = w.cumS[i1] - w.cumS[i0];
        const double lb = w.cumT[r + j1] - w.cumT[r + j0];
        const int na = i1 - i0, nb = j1 - j0;
        // Arc fraction of interior vertex q of each side (1 at the step's end node).
        auto fracS = [&](int q) { return q < na && la > 0.0 ? (w.cumS[i0 + q] - w.cumS[i0]) / la : 1.0; };
        auto fracT = [&](int q) {
            return q < nb && lb > 0.0 ? (w.cumT[r + j0 + q] - w.cumT[r + j0]) / lb : 1.0;
        };
        // The point at fraction f on the edge between vertices q - 1 and q of the step's arc, whose
        // fractions are fracX(q - 1) and fracX(q): placed on that edge so the order never backtracks.
        auto onEdge = [](const Point& p0, const Point& p1, double f0, double f1, double f) {
            const double u = f1 > f0 ? std::clamp((f - f0) / (f1 - f0), 0.0, 1.0) : 0.0;
            return Point(p0 + u * (p1 - p0));
        };
        int a = 1, b = 1;
        while (a < na || b < nb) {
            const double fa = a < na ? fracS(a) : 2.0;
            const double fb = b < nb ? fracT(b) : 2.0;
            if (std::abs(fa - fb) <= 1e-9) {
                out.source.push_back(source[i0 + a++]);
                out.target.push_back(target[(t0 + b++) % m]);
            } else if (fa < fb) {
                out.source.push_back(source[i0 + a]);
                out.target.push_back(
                    onEdge(target[(t0 + b - 1) % m], target[(t0 + b) % m], fracT(b - 1), fracT(b), fa));
                ++a;
            } else {
                out.source.push_back(
                    onEdge(source[i0 + a - 1], source[(i0 + a) % n], fracS(a - 1), fracS(a), fb));
                out.target.push_back(target[(t0 + b) % m]);
                ++b;
            }
        }
    }
    return out;
}

double diagonalWork(const std::vector<Point>& source, const std::vector<Point>& target, int rotation,
                    MorphWorkWeights weights)
{
    if (source.size() != target.size() || source.empty())
        throw std::invalid_argument("diagonalWork: rings must have the same, non-zero size");
    const WorkModel w(source, target, weights);
    const int r = ((rotation % w.m) + w.m) % w.m;
    double sum = 0.0;
    for (int i = 1; i <= w.n; ++i)
        sum += w.step(i, i, 1, 1, r);
    return sum;
}

std::vector<int> matchByDistance(const std::vector<Point>& a, const std::vector<Point>& b)
{
    std::vector<int> result(a.size(), -1);
    if (a.empty() || b.empty())
        return result;
    // Rows are the smaller side, so every row gets a column.
    const bool swapped = a.size() > b.size();
    const auto& rows = swapped ? b : a;
    const auto& cols = swapped ? a : b;
    std::vector<double> cost(rows.size() * cols.size());
    for (std::size_t i = 0; i < rows.size(); ++i)
        for (std::size_t j = 0; j < cols.size(); ++j)
            cost[i * cols.size() + j] = (rows[i] - cols[j]).norm();
    std::vector<std::size_t> rowToCol;
    HungarianWorkspace workspace;
    minimumCostAssignment(rows.size(), cols.size(), cost, rowToCol, workspace);
    for (std::size_t i = 0; i < rows.size(); ++i) {
        if (swapped)
            result[rowToCol[i]] = static_cast<int>(i);
        else
            result[i] = static_cast<int>(rowToCol[i]);
    }
    return result;
}

} // namespace ks::geometry
