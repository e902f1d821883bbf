#include "geometry/poisson_disk_fill.h"

#include "base/rng.h"
#include "geometry/shape_error.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <emmintrin.h>
#include <initializer_list>
#include <limits>

namespace ks::geometry {
namespace {

constexpr int kCandidates = 30;
constexpr std::size_t kBatch = 8; // candidates prepared together: a few more than a hit needs on average
constexpr double kTwoPi = 2.0 * 3.14159265358979323846;

/// The next kBatch candidates of a centre: the random bits that define each exactly, and its
/// offset from the centre in cell units worked out in floats (within 3e-6 cells of the exact one:
/// 24-bit u and v, a float sqrt, Taylor polynomials), for Fill::classify. Structure of arrays, so
/// the float loop vectorises.
struct CandidateBatch
{
    std::array<std::uint64_t, kBatch> uBits{}, vBits{};
    std::array<float, kBatch> x{}, y{};

    /// Candidates first, first + 1, ... of the centre whose draws start at counter `draw`.
    void compute(std::uint64_t grow, std::uint64_t draw, int first)
    {
        for (std::size_t j = 0; j < kBatch; ++j) {
            const std::uint64_t d = draw + 2 * (static_cast<std::uint64_t>(first) + j);
            uBits[j] = sim::randomAt(grow, d);
            vBits[j] = sim::randomAt(grow, d + 1);
        }
        // rho = r sqrt(1 + 3u) is sqrt(2 + 6u) cells. cos / sin of 2 pi v: reduced by the nearest
        // quarter turn q (exact in binary) to t in [-pi/4, pi/4], Taylor polynomials to t^7 / t^8
        // there (error < 4e-7), then turned by q quarter turns: q odd takes (c, s) to (-s, c),
        // q = 2, 3 negate both. Four candidates per SSE2 vector.
        auto set = [](float v) { return _mm_set1_ps(v); };
        const __m128 signBit = set(-0.0f);
        for (std::size_t j = 0; j < kBatch; j += 4) {
            auto top24 = [&](const std::array<std::uint64_t, kBatch>& bits) {
                const __m128i i = _mm_setr_epi32(static_cast<int>(bits[j] >> 40), static_cast<int>(bits[j + 1] >> 40),
                                                 static_cast<int>(bits[j + 2] >> 40), static_cast<int>(bits[j + 3] >> 40));
                return _mm_mul_ps(_mm_cvtepi32_ps(i), set(0x1.0p-24f)); // sim::uniformFloat
            };
            const __m128 u = top24(uBits), v = top24(vBits);
            const __m128 rho = _mm_sqrt_ps(_mm_add_ps(set(2.0f), _mm_mul_ps(set(6.0f), u)));
            const __m128i q = _mm_cvttps_epi32(_mm_add_ps(_mm_mul_ps(set(4.0f), v), set(0.5f))); // floor: v >= 0
            const __m128 t = _mm_mul_ps(_mm_sub_ps(v, _mm_mul_ps(set(0.25f), _mm_cvtepi32_ps(q))),
                                        set(static_cast<float>(kTwoPi)));
            const __m128 t2 = _mm_mul_ps(t, t);
            auto poly = [&](std::initializer_list<float> coefficients) { // Horner, highest first
                __m128 acc = _mm_setzero_ps();
                for (const float k : coefficients)
                    acc = _mm_add_ps(_mm_mul_ps(acc, t2), set(k));
                return acc;
            };
            const __m128 sn = _mm_add_ps(t, _mm_mul_ps(_mm_mul_ps(t, t2), poly({-1.0f / 5040, 1.0f / 120, -1.0f / 6})));
            const __m128 cs = _mm_add_ps(set(1.0f), _mm_mul_ps(t2, poly({1.0f / 40320, -1.0f / 720, 1.0f / 24, -0.5f})));
            const __m128 odd = _mm_castsi128_ps(_mm_cmpeq_epi32(_mm_and_si128(q, _mm_set1_epi32(1)), _mm_set1_epi32(1)));
            const __m128 back = _mm_castsi128_ps(_mm_cmpeq_epi32(_mm_and_si128(q, _mm_set1_epi32(2)), _mm_set1_epi32(2)));
            const __m128 signedRho = _mm_xor_ps(rho, _mm_and_ps(back, signBit));
            const __m128 cq = _mm_or_ps(_mm_and_ps(odd, _mm_xor_ps(sn, signBit)), _mm_andnot_ps(odd, cs));
            const __m128 sq = _mm_or_ps(_mm_and_ps(odd, cs), _mm_andnot_ps(odd, sn));
            _mm_storeu_ps(x.data() + j, _mm_mul_ps(signedRho, cq));
            _mm_storeu_ps(y.data() + j, _mm_mul_ps(signedRho, sq));
        }
    }
};

/// How a spot compares with the points placed so far.
enum class Spot
{
    Taken,  ///< a point lies closer than r
    Free,   ///< every point lies farther than r
    Unsure, ///< a point lies within classify()'s error of r: ask isFree()
};

/// Bridson's grid of cells of side r / sqrt(2): a cell holds at most one point (two would be
/// closer than r), and every point closer than r to a spot lies in the 5 x 5 cells around the
/// spot's. Each cell is kept twice: the index of its point, for the exact test, and the point's
/// place inside the cell in cell units as floats, one array per axis, so that 4 cells of a row are
/// one SSE2 vector. The grid has 2 empty cells of padding on every side: no bounds checks.
class Fill
{
public:
    Fill(const FillDomain& domain, double radius, std::uint64_t seed);
    std::vector<Point> run();

private:
    /// The cell of p, clamped to the grid: [0, gx) x [0, gy).
    std::pair<long, long> cellOf(const Point& p) const
    {
        const long x = std::clamp(static_cast<long>((p.x() - m_origin.x()) / m_cellSize), 0L, m_gx - 1);
        const long y = std::clamp(static_cast<long>((p.y() - m_origin.y()) / m_cellSize), 0L, m_gy - 1);
        return {x, y};
    }
    /// Where cell (x, y) lies in the padded grid.
    std::size_t slotOf(long x, long y) const { return static_cast<std::size_t>((y + 2) * m_stride + x + 2); }
    /// p in cell units from the grid's corner.
    Point cellSpace(const Point& p) const { return (p - m_origin) * m_inverseCell; }

    /// The definition of a free spot: no point closer than r.
    bool isFree(const Point& p) const
    {
        const auto [x0, y0] = cellOf(p);
        for (long y = y0 - 2; y <= y0 + 2; ++y)
            for (long x = x0 - 2; x <= x0 + 2; ++x)
                if ((m_points[m_index[slotOf(x, y)]] - p).squaredNorm() < m_r2)
                    return false;
        return true;
    }

    /// isFree() of a spot known within 3e-6 cells, at `f` in cell units, from the float cells:
    /// squared distances (r^2 = 2 cells^2) clearly below or above 2 decide, the rare ones within
    /// the error band of 2 are Unsure. Of the 5 x 5 cells round the spot's only a 4 x 4 block can
    /// hold a point within r: on the far side of the spot's cell the fifth column (row) is more
    /// than 1.5 cells away. The two rows nearest the spot, where most candidates meet their
    /// conflict, come first.
    Spot classify(const Point& f) const
    {
        const long x0 = std::clamp(static_cast<long>(f.x()), 0L, m_gx - 1);
        const long y0 = std::clamp(static_cast<long>(f.y()), 0L, m_gy - 1);
        const auto a = static_cast<float>(f.x() - static_cast<double>(x0));
        const auto b = static_cast<float>(f.y() - static_cast<double>(y0));
        // Which half of its cell the spot is in, by rounding rather than comparing: GCC would
        // branch on these coin flips.
        const long right = std::clamp(static_cast<long>(a + 0.5f), 0L, 1L);
        const long up = std::clamp(static_cast<long>(b + 0.5f), 0L, 1L);
        const long left = x0 - 2 + right;
        const long down = 2 * up - 1; // the nearer of the rows beside y0
        // Lane k is cell left + k; the spot sits at x0 - left + a in those units.
        const __m128 ex = _mm_sub_ps(_mm_setr_ps(0.0f, 1.0f, 2.0f, 3.0f),
                                     _mm_set1_ps(static_cast<float>(x0 - left) + a));
        __m128 nearest = _mm_set1_ps(std::numeric_limits<float>::max());
        auto row = [&](long dy) {
            const std::size_t at = slotOf(left, y0 + dy);
            const __m128 dx = _mm_add_ps(_mm_loadu_ps(m_cellX.data() + at), ex);
            const __m128 dyv = _mm_add_ps(_mm_loadu_ps(m_cellY.data() + at), _mm_set1_ps(static_cast<float>(dy) - b));
            nearest = _mm_min_ps(nearest, _mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dyv, dyv)));
        };
        const __m128 takenBelow = _mm_set1_ps(m_takenBelow);
        row(0);
        row(down);
        if (_mm_movemask_ps(_mm_cmplt_ps(nearest, takenBelow)) != 0)
            return Spot::Taken;
        row(-down);
        row(2 * down);
        if (_mm_movemask_ps(_mm_cmplt_ps(nearest, takenBelow)) != 0)
            return Spot::Taken;
        return _mm_movemask_ps(_mm_cmplt_ps(nearest, _mm_set1_ps(m_farAbove))) != 0 ? Spot::Unsure : Spot::Free;
    }

    void add(const Point& p)
    {
        const auto [x, y] = cellOf(p);
        const std::size_t slot = slotOf(x, y);
        const Point f = cellSpace(p);
        m_index[slot] = static_cast<std::uint32_t>(m_points.size());
        m_cellX[slot] = static_cast<float>(f.x() - static_cast<double>(x));
        m_cellY[slot] = static_cast<float>(f.y() - static_cast<double>(y));
        m_active.push_back(static_cast<std::uint32_t>(m_points.size()));
        m_points.push_back(p);
    }

    bool growFrom(const Point& centre);

    const FillDomain& m_domain;
    Point m_origin{0, 0};
    double m_radius = 0.0;
    double m_r2 = 0.0;
    double m_cellSize = 0.0;
    double m_inverseCell = 0.0;
    float m_takenBelow = 0.0f, m_farAbove = 0.0f; // classify()'s band round r^2 = 2 cells^2
    long m_gx = 1, m_gy = 1;
    long m_stride = 5;        // gx + 4
    std::uint64_t m_grow = 0; // the growth's random stream
    std::uint64_t m_draw = 0; // one counter for the whole fill keeps it a pure function of the seed
    std::vector<std::uint32_t> m_index;
    std::vector<float> m_cellX, m_cellY; // empty cells: far away
    std::vector<Point> m_points;         // [0] is a NaN point no distance test passes: empty cells hold 0
    std::vector<std::uint32_t> m_active;
};

Fill::Fill(const FillDomain& domain, double radius, std::uint64_t seed)
    : m_domain(domain), m_origin(domain.bounds.min), m_radius(radius), m_r2(radius * radius),
      m_cellSize(radius / std::sqrt(2.0))
{
    const Bounds& b = domain.bounds;
    const Point ext = b.max - b.min;
    m_gx = std::max<long>(1, static_cast<long>(std::ceil(ext.x() / m_cellSize)) + 1);
    m_gy = std::max<long>(1, static_cast<long>(std::ceil(ext.y() / m_cellSize)) + 1);
    // A thin diagonal shape has a bounding box far larger than its area; refuse rather than
    // allocate a grid of billions of cells.
    if (static_cast<double>(m_gx) * static_cast<double>(m_gy) > static_cast<double>(1 << 26))
        throw ShapeError("blue-noise sampling: the shape's bounding box is too large for its area at this "
                         "count; use uniform random sampling");
    m_stride = m_gx + 4;
    m_inverseCell = 1.0 / m_cellSize;
    const auto cells = static_cast<std::size_t>(m_stride * (m_gy + 4));
    m_index.assign(cells, 0);
    m_cellX.assign(cells, 1e4f);
    m_cellY.assign(cells, 1e4f);
    m_points.push_back(Point::Constant(std::numeric_limits<double>::quiet_NaN()));
    // classify()'s error in squared cell units: < 2e-5 from the floats, plus the double roundings of
    // coordinates up to `magnitude` (a few ulps, relative to the cell). The band is far wider.
    const double magnitude = b.min.cwiseAbs().cwiseMax(b.max.cwiseAbs()).maxCoeff() + 2.0 * radius;
    const double band = 2e-4 + 64.0 * std::numeric_limits<double>::epsilon() * magnitude * m_inverseCell;
    m_takenBelow = static_cast<float>(2.0 - band);
    m_farAbove = static_cast<float>(2.0 + band);
    const std::uint64_t growId = 0xB1'0E'00'00ULL;
    m_grow = sim::randomStream(seed, growId, sim::RandomPurpose::ShapeSampling);
}

/// Tries the candidates of one centre in draw order; adds the first free one inside the domain.
/// A candidate that classify() finds taken is rejected on that alone; any other is computed
/// exactly as the plain loop computes it (libm cosine and sine) and tested exactly where
/// classify() was unsure, so the points are the plain Bridson loop's, bit for bit.
bool Fill::growFrom(const Point& centre)
{
    CandidateBatch batch;
    const Point f = cellSpace(centre);
    const std::uint64_t first = m_draw;
    for (int k = 0; k < kCandidates; ++k) {
        const auto j = static_cast<std::size_t>(k) % kBatch;
        if (j == 0)
            batch.compute(m_grow, first, k);
        const Spot spot = classify(f + Point(batch.x[j], batch.y[j]));
        if (spot == Spot::Taken)
            continue;
        // Area-uniform in the annulus: rho^2 uniform in [r^2, 4r^2].
        const double rho = m_radius * std::sqrt(1.0 + 3.0 * sim::uniformDouble(batch.uBits[j]));
        const double angle = kTwoPi * sim::uniformDouble(batch.vBits[j]);
        const Point c = centre + rho * Point(std::cos(angle), std::sin(angle));
        if ((spot == Spot::Free || isFree(c)) && m_domain.contains(c)) {
            add(c);
            m_draw = first + 2 * static_cast<std::uint64_t>(k + 1);
            return true;
        }
    }
    m_draw = first + 2 * kCandidates;
    return false;
}

/// Thin letters split the domain into many pieces, so growth is re-seeded from the darts until
/// they stop finding free space: kMisses consecutive rejections, or a total budget, because darts
/// into the last tiny gaps would otherwise cost O(N) each.
std::vector<Point> Fill::run()
{
    const std::size_t expected = static_cast<std::size_t>(m_domain.area / m_r2);
    const std::size_t kMisses = 256 + expected / 32;
    const std::size_t kBudget = 1024 + 2 * expected;
    std::size_t misses = 0;
    for (std::uint64_t seedId = 0; misses < kMisses && seedId < kBudget; ++seedId) {
        const Point s = m_domain.dart(seedId);
        const Spot spot = classify(cellSpace(s));
        if (spot == Spot::Taken || (spot == Spot::Unsure && !isFree(s))) {
            ++misses;
            continue;
        }
        misses = 0;
        add(s);
        while (!m_active.empty()) {
            const std::uint64_t pick = sim::randomAt(m_grow, m_draw++);
            const std::size_t slot = static_cast<std::size_t>(pick % m_active.size());
            if (!growFrom(m_points[m_active[slot]])) {
                m_active[slot] = m_active.back();
                m_active.pop_back();
            }
        }
    }
    return {m_points.begin() + 1, m_points.end()};
}

} // namespace

std::vector<Point> poissonDiskFill(const FillDomain& domain, double radius, std::uint64_t seed)
{
    return Fill(domain, radius, seed).run();
}

} // namespace ks::geometry
