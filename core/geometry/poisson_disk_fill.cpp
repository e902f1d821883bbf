#include "geometry/poisson_disk_fill.h"

#include "base/rng.h"
#include "geometry/parallel_for.h"
#include "geometry/shape_error.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <emmintrin.h>
#include <initializer_list>
#include <limits>
#include <new>
#include <numeric>
#if defined(__linux__)
#include <sys/mman.h>
#endif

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

/// A point a tile's growth retired while candidates of it outside the tile were still free: bit
/// (dy + 1) * 3 + (dx + 1) of `towards` is set for each neighbouring tile (dx, dy) they fell in.
struct FrontierPoint
{
    std::uint32_t handle = 0;
    std::uint32_t towards = 0;
};

/// One growth: its random stream and draw counter, its active points, and the tile it may add
/// points to (-1: anywhere), whose frontier it collects.
struct Growth
{
    std::uint64_t stream = 0;
    std::uint64_t draw = 0;
    long tile = -1;
    std::vector<std::uint32_t> active;
    std::vector<FrontierPoint> frontier;
};

/// Zeroed memory for the grid and the darts, on transparent huge pages where Linux offers them
/// (from 2 MB on): a fresh fill
/// would otherwise take a page fault per 4 KB of it (~4000 for Howdy's 100k points, ~6 us each on
/// a VM, a fifth of the whole fill).
class GridMemory
{
public:
    explicit GridMemory(std::size_t bytes)
    {
#if defined(__linux__)
        constexpr std::size_t kHuge = std::size_t(2) << 20;
        const bool huge = bytes >= kHuge; // a small grid would pay for the zeroing of a whole huge page
        const std::size_t length = huge ? (bytes + kHuge - 1) / kHuge * kHuge : std::max<std::size_t>(bytes, 1);
        m_length = huge ? length + kHuge : length; // room to align the start to a huge page
        m_map = mmap(nullptr, m_length, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        if (m_map == MAP_FAILED)
            throw std::bad_alloc();
        m_data = m_map;
        if (huge) {
            const auto start = (reinterpret_cast<std::uintptr_t>(m_map) + kHuge - 1) / kHuge * kHuge;
            m_data = reinterpret_cast<void*>(start);
            madvise(m_data, length, MADV_HUGEPAGE);
        }
#else
        m_map = std::calloc(bytes, 1);
        if (m_map == nullptr)
            throw std::bad_alloc();
        m_data = m_map;
#endif
    }
    ~GridMemory()
    {
#if defined(__linux__)
        munmap(m_map, m_length);
#else
        std::free(m_map);
#endif
    }
    GridMemory(const GridMemory&) = delete;
    GridMemory& operator=(const GridMemory&) = delete;
    void* data() const { return m_data; }

private:
    void* m_map = nullptr;
    void* m_data = nullptr;
    std::size_t m_length = 0;
};

/// Bridson's grid of cells of side r / sqrt(2): a cell holds at most one point (two would be
/// closer than r), and every point closer than r to a spot lies in the 5 x 5 cells around the
/// spot's. Each cell is kept twice: the handle of its point, for the exact test, and the point's
/// place inside the cell in cell units as floats, one array per axis, so that 4 cells of a row are
/// one SSE2 vector. The grid has 2 empty cells of padding on every side: no bounds checks.
///
/// The grid is cut into tiles of kTile x kTile cells, coloured by the parity of their column and
/// row (Wei 2008, "Parallel Poisson disk sampling"). The four colours are filled one after the
/// other; the tiles of one colour are kTile cells apart, farther than any spot a growth in one of
/// them reads or writes, so they grow at the same time, each from its own darts with its own
/// random stream keyed by the tile's number: the points are a pure function of (domain, radius,
/// seed), whatever the number of threads. A tile's growth adds points only inside the tile; its
/// frontier goes to the neighbours that grow later, and what is left of it grows on one thread
/// afterwards with candidates anywhere,
/// so every point retires, as in Bridson's loop, only after 30 candidates that were all taken or
/// outside the domain.
class Fill
{
public:
    Fill(const FillDomain& domain, double radius, std::uint64_t seed);
    std::vector<Point> run(std::size_t threads);

private:
    static constexpr long kTile = 32;                    // cells; >= 6 keeps same-colour tiles apart
    static constexpr std::uint32_t kTileShift = 10;      // a tile holds at most kTile^2 = 2^10 points
    static constexpr std::uint32_t kTileMask = (1u << kTileShift) - 1;

    /// The cell of p, clamped to the grid: [0, gx) x [0, gy).
    std::pair<long, long> cellOf(const Point& p) const
    {
        const long x = std::clamp(static_cast<long>((p.x() - m_origin.x()) / m_cellSize), 0L, m_gx - 1);
        const long y = std::clamp(static_cast<long>((p.y() - m_origin.y()) / m_cellSize), 0L, m_gy - 1);
        return {x, y};
    }
    long tileOf(long x, long y) const { return (y / kTile) * m_tilesX + x / kTile; }
    /// Tiles of one colour grow together: the parity of the tile's column and row.
    static long colourOf(long tx, long ty) { return (tx & 1) + 2 * (ty & 1); }
    /// Where cell (x, y) lies in the padded grid.
    std::size_t slotOf(long x, long y) const { return static_cast<std::size_t>((y + 2) * m_stride + x + 2); }
    /// p in cell units from the grid's corner.
    Point cellSpace(const Point& p) const { return (p - m_origin) * m_inverseCell; }
    /// The point behind a non-zero handle: (tile << kTileShift | place in the tile) + 1.
    const Point& pointOf(std::uint32_t handle) const
    {
        return m_tilePoints[(handle - 1) >> kTileShift][(handle - 1) & kTileMask];
    }

    /// The definition of a free spot: no point closer than r.
    bool isFree(const Point& p) const
    {
        const auto [x0, y0] = cellOf(p);
        for (long y = y0 - 2; y <= y0 + 2; ++y)
            for (long x = x0 - 2; x <= x0 + 2; ++x) {
                const std::uint32_t h = m_index[slotOf(x, y)];
                if (h != 0 && (pointOf(h) - p).squaredNorm() < m_r2)
                    return false;
            }
        return true;
    }

    /// isFree() of a spot known within 3e-6 cells, at `f` in cell units, from the float cells:
    /// squared distances (r^2 = 2 cells^2) clearly below or above 2 decide, the rare ones within
    /// the error band of 2 are Unsure. Of the 5 x 5 cells round the spot's only a 4 x 4 block can
    /// hold a point within r: on the far side of the spot's cell the fifth column (row) is more
    /// than 1.5 cells away. The two rows nearest the spot, where most candidates meet their
    /// conflict, come first.
    [[gnu::always_inline]] Spot classify(const Point& f) const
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
            const __m128 dx = _mm_add_ps(_mm_loadu_ps(m_cellX + at), ex);
            const __m128 dyv = _mm_add_ps(_mm_loadu_ps(m_cellY + at), _mm_set1_ps(static_cast<float>(dy) - b));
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

    /// Adds p to the tile of its cell and makes it active in `g`.
    void add(const Point& p, Growth& g)
    {
        const auto [x, y] = cellOf(p);
        const std::size_t slot = slotOf(x, y);
        const Point f = cellSpace(p);
        auto& tile = m_tilePoints[static_cast<std::size_t>(tileOf(x, y))];
        const auto handle =
            (static_cast<std::uint32_t>(tileOf(x, y)) << kTileShift | static_cast<std::uint32_t>(tile.size())) + 1;
        m_index[slot] = handle;
        m_cellX[slot] = static_cast<float>(f.x() - static_cast<double>(x));
        m_cellY[slot] = static_cast<float>(f.y() - static_cast<double>(y));
        tile.push_back(p);
        g.active.push_back(handle);
    }

    bool growFrom(const Point& centre, Growth& g, std::uint32_t& towards);
    void grow(Growth& g);
    void growTile(long tile, const std::uint32_t* darts, const std::uint32_t* dartsEnd, const double* dartXY);

    const FillDomain& m_domain;
    std::uint64_t m_seed = 0;
    Point m_origin{0, 0};
    double m_radius = 0.0;
    double m_r2 = 0.0;
    double m_cellSize = 0.0;
    double m_inverseCell = 0.0;
    float m_takenBelow = 0.0f, m_farAbove = 0.0f; // classify()'s band round r^2 = 2 cells^2
    long m_gx = 1, m_gy = 1;
    long m_stride = 5; // gx + 4
    long m_tilesX = 1, m_tilesY = 1;
    std::size_t m_cells = 0;
    GridMemory m_memory;
    std::uint32_t* m_index = nullptr;  // point handles, 0 in empty cells
    float* m_cellX = nullptr;          // empty cells: far away
    float* m_cellY = nullptr;
    std::vector<std::vector<Point>> m_tilePoints;
    std::vector<std::vector<FrontierPoint>> m_frontiers; // per tile
};

constexpr std::uint64_t kGrowId = 0xB1'0E'00'00ULL; // stream ids kGrowId + 1 + tile: far above the darts'

/// Cells along one side of the grid over `extent` (one more than needed: a point on the far edge
/// has a cell). Throws ShapeError, as poissonDiskFill() promises, when the grid would be too large.
long cellsAlong(double extent, double cellSize, double otherExtent)
{
    const auto along = [&](double e) { return std::max<long>(1, static_cast<long>(std::ceil(e / cellSize)) + 1); };
    // A thin diagonal shape has a bounding box far larger than its area; refuse rather than
    // allocate a grid of billions of cells.
    if (static_cast<double>(along(extent)) * static_cast<double>(along(otherExtent)) > static_cast<double>(1 << 26))
        throw ShapeError("blue-noise sampling: the shape's bounding box is too large for its area at this "
                         "count; use uniform random sampling");
    return along(extent);
}

Fill::Fill(const FillDomain& domain, double radius, std::uint64_t seed)
    : m_domain(domain), m_seed(seed), m_origin(domain.bounds.min), m_radius(radius), m_r2(radius * radius),
      m_cellSize(radius / std::sqrt(2.0)),
      m_gx(cellsAlong((domain.bounds.max - domain.bounds.min).x(), m_cellSize, (domain.bounds.max - domain.bounds.min).y())),
      m_gy(cellsAlong((domain.bounds.max - domain.bounds.min).y(), m_cellSize, (domain.bounds.max - domain.bounds.min).x())),
      m_stride(m_gx + 4), m_cells(static_cast<std::size_t>(m_stride * (m_gy + 4))),
      m_memory(m_cells * (sizeof(std::uint32_t) + 2 * sizeof(float)))
{
    const Bounds& b = domain.bounds;
    m_inverseCell = 1.0 / m_cellSize;
    m_index = static_cast<std::uint32_t*>(m_memory.data());
    m_cellX = reinterpret_cast<float*>(m_index + m_cells);
    m_cellY = m_cellX + m_cells;
    std::fill_n(m_cellX, 2 * m_cells, 1e4f);
    m_tilesX = (m_gx + kTile - 1) / kTile;
    m_tilesY = (m_gy + kTile - 1) / kTile;
    m_tilePoints.resize(static_cast<std::size_t>(m_tilesX * m_tilesY));
    m_frontiers.resize(m_tilePoints.size());
    // classify()'s error in squared cell units: < 2e-5 from the floats, plus the double roundings of
    // coordinates up to `magnitude` (a few ulps, relative to the cell). The band is far wider.
    const double magnitude = b.min.cwiseAbs().cwiseMax(b.max.cwiseAbs()).maxCoeff() + 2.0 * radius;
    const double band = 2e-4 + 64.0 * std::numeric_limits<double>::epsilon() * magnitude * m_inverseCell;
    m_takenBelow = static_cast<float>(2.0 - band);
    m_farAbove = static_cast<float>(2.0 + band);
}

/// Tries the candidates of one centre in draw order; adds the first free one inside the domain
/// (and inside g's tile, if it has one). A candidate that classify() finds taken is rejected on
/// that alone; any other is computed exactly (libm cosine and sine) and tested exactly where
/// classify() was unsure. `towards` gets the FrontierPoint bits of the tiles that free candidates
/// outside g's tile fell in.
bool Fill::growFrom(const Point& centre, Growth& g, std::uint32_t& towards)
{
    CandidateBatch batch;
    const Point f = cellSpace(centre);
    const std::uint64_t first = g.draw;
    towards = 0;
    for (int k = 0; k < kCandidates; ++k) {
        const auto j = static_cast<std::size_t>(k) % kBatch;
        if (j == 0)
            batch.compute(g.stream, first, k);
        const Point spotCell = f + Point(batch.x[j], batch.y[j]);
        const Spot spot = classify(spotCell);
        if (spot == Spot::Taken)
            continue;
        // Area-uniform in the annulus: rho^2 uniform in [r^2, 4r^2].
        const double rho = m_radius * std::sqrt(1.0 + 3.0 * sim::uniformDouble(batch.uBits[j]));
        const double angle = kTwoPi * sim::uniformDouble(batch.vBits[j]);
        const Point c = centre + rho * Point(std::cos(angle), std::sin(angle));
        if (!(spot == Spot::Free || isFree(c)) || !m_domain.contains(c))
            continue;
        const auto [x, y] = cellOf(c);
        if (g.tile >= 0 && tileOf(x, y) != g.tile) {
            // A centre lies in g's tile or within 3 cells of it, so the candidate's tile is a
            // neighbour; were it not, the own-tile bit sends the centre to the last pass.
            const long dx = x / kTile - g.tile % m_tilesX, dy = y / kTile - g.tile / m_tilesX;
            const bool near = std::abs(dx) <= 1 && std::abs(dy) <= 1;
            towards |= 1u << static_cast<std::uint32_t>(near ? (dy + 1) * 3 + dx + 1 : 4);
            continue;
        }
        add(c, g);
        g.draw = first + 2 * static_cast<std::uint64_t>(k + 1);
        return true;
    }
    g.draw = first + 2 * kCandidates;
    return false;
}

/// Bridson's loop: grows from a random active point until none is left.
void Fill::grow(Growth& g)
{
    while (!g.active.empty()) {
        const std::uint64_t pick = sim::randomAt(g.stream, g.draw++);
        const std::size_t slot = static_cast<std::size_t>(pick % g.active.size());
        std::uint32_t towards = 0;
        if (!growFrom(pointOf(g.active[slot]), g, towards)) {
            if (towards != 0)
                g.frontier.push_back({g.active[slot], towards});
            g.active[slot] = g.active.back();
            g.active.pop_back();
        }
    }
}

/// Grows the tile from the frontier its neighbours (earlier colours) left towards it, then from
/// each of its darts (domain dart numbers, ascending; dart i at dartXY[2i], dartXY[2i + 1]) that
/// lands on free space.
void Fill::growTile(long tile, const std::uint32_t* darts, const std::uint32_t* dartsEnd, const double* dartXY)
{
    Growth g;
    g.stream = sim::randomStream(m_seed, kGrowId + 1 + static_cast<std::uint64_t>(tile), sim::RandomPurpose::ShapeSampling);
    g.tile = tile;
    const long tx = tile % m_tilesX, ty = tile / m_tilesX;
    for (long dy = -1; dy <= 1; ++dy)
        for (long dx = -1; dx <= 1; ++dx) {
            if ((dx == 0 && dy == 0) || tx + dx < 0 || tx + dx >= m_tilesX || ty + dy < 0 || ty + dy >= m_tilesY)
                continue;
            const std::uint32_t bit = 1u << static_cast<std::uint32_t>((1 - dy) * 3 + 1 - dx); // from it to us
            for (const FrontierPoint& p : m_frontiers[static_cast<std::size_t>((ty + dy) * m_tilesX + tx + dx)])
                if ((p.towards & bit) != 0)
                    g.active.push_back(p.handle);
        }
    grow(g);
    for (const std::uint32_t* id = darts; id != dartsEnd; ++id) {
        const Point s(dartXY[2 * *id], dartXY[2 * *id + 1]);
        const Spot spot = classify(cellSpace(s));
        if (spot == Spot::Taken || (spot == Spot::Unsure && !isFree(s)))
            continue;
        add(s, g);
        grow(g);
    }
    m_frontiers[static_cast<std::size_t>(tile)] = std::move(g.frontier);
}

/// The tiles, one colour at a time, each from its share of the domain's darts: thin letters split
/// the domain into many pieces, and darts also find the spots growth left free. A fixed budget of
/// darts (one per expected point, a little more than the plain loop spent) bounds the cost of
/// darts into the last tiny gaps. Then, on one thread, the frontier no later tile took.
std::vector<Point> Fill::run(std::size_t threads)
{
    const std::size_t expected = static_cast<std::size_t>(m_domain.area / m_r2);
    const std::size_t dartCount = 1024 + expected;
    // The darts on all threads (and huge pages), then bucketed by tile in number order.
    const GridMemory dartMemory(dartCount * (2 * sizeof(double) + sizeof(std::uint32_t)));
    auto* const dartXY = static_cast<double*>(dartMemory.data());
    auto* const dartTile = reinterpret_cast<std::uint32_t*>(dartXY + 2 * dartCount);
    parallelFor(dartCount, 4096, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            const Point d = m_domain.dart(i);
            dartXY[2 * i] = d.x();
            dartXY[2 * i + 1] = d.y();
            const auto [x, y] = cellOf(d);
            dartTile[i] = static_cast<std::uint32_t>(tileOf(x, y));
        }
    });
    std::vector<std::uint32_t> dartStart(m_tilePoints.size() + 1, 0);
    for (std::size_t i = 0; i < dartCount; ++i)
        ++dartStart[dartTile[i] + 1];
    std::partial_sum(dartStart.begin(), dartStart.end(), dartStart.begin());
    std::vector<std::uint32_t> darts(dartCount);
    std::vector<std::uint32_t> fill(dartStart.begin(), dartStart.end() - 1);
    for (std::size_t i = 0; i < dartCount; ++i)
        darts[fill[dartTile[i]]++] = static_cast<std::uint32_t>(i);
    for (long colour = 0; colour < 4; ++colour) {
        std::vector<long> tiles;
        for (long ty = colour / 2; ty < m_tilesY; ty += 2) // colourOf(tx, ty) == colour
            for (long tx = colour % 2; tx < m_tilesX; tx += 2)
                tiles.push_back(ty * m_tilesX + tx);
        parallelForEach(tiles.size(), threads, [&](std::size_t i) {
            const auto t = static_cast<std::size_t>(tiles[i]);
            growTile(tiles[i], darts.data() + dartStart[t], darts.data() + dartStart[t + 1], dartXY);
        });
    }

    Growth g;
    g.stream = sim::randomStream(m_seed, kGrowId, sim::RandomPurpose::ShapeSampling);
    // What the tiles left towards tiles of earlier colours (or of their own: a centre from a
    // neighbour whose candidate fell beyond the tile's neighbours) grows here.
    for (long tile = 0; tile < m_tilesX * m_tilesY; ++tile) {
        const long tx = tile % m_tilesX, ty = tile / m_tilesX;
        for (const FrontierPoint& p : m_frontiers[static_cast<std::size_t>(tile)]) {
            bool earlier = false;
            for (long dy = -1; dy <= 1; ++dy)
                for (long dx = -1; dx <= 1; ++dx)
                    if ((p.towards & (1u << static_cast<std::uint32_t>((dy + 1) * 3 + dx + 1))) != 0)
                        earlier = earlier || (dx == 0 && dy == 0) || colourOf(tx + dx, ty + dy) < colourOf(tx, ty);
            if (earlier)
                g.active.push_back(p.handle);
        }
    }
    grow(g);
    // Tile by tile into one array; the copy (and the page faults of a fresh array) on all threads.
    std::vector<std::size_t> start(m_tilePoints.size() + 1, 0);
    for (std::size_t t = 0; t < m_tilePoints.size(); ++t)
        start[t + 1] = start[t] + m_tilePoints[t].size();
    std::vector<Point> out(start.back()); // Eigen's default constructor leaves the memory alone
    parallelForEach(m_tilePoints.size(), threads, [&](std::size_t t) {
        std::copy(m_tilePoints[t].begin(), m_tilePoints[t].end(), out.begin() + static_cast<std::ptrdiff_t>(start[t]));
    });
    return out;
}

} // namespace

std::vector<Point> poissonDiskFill(const FillDomain& domain, double radius, std::uint64_t seed, std::size_t threads)
{
    return Fill(domain, radius, seed).run(threads);
}

} // namespace ks::geometry
