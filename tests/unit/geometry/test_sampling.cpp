#include "base/rng.h"
#include "geometry/poisson_disk_fill.h"
#include "geometry/sampling.h"
#include "geometry/shape_error.h"
#include "geometry_test_shapes.h"

#include <QTest>
#include <algorithm>
#include <cmath>

using namespace ks::geometry;
using namespace ks::geometry::test;

Q_DECLARE_METATYPE(ks::geometry::Shape)
Q_DECLARE_METATYPE(ks::geometry::SamplingMethod)

namespace {

/// Independent even-odd ray test over every ring, so the check does not reuse the sampler's code.
bool insideByRays(const Shape& s, const Point& p)
{
    bool inside = false;
    auto ring = [&](const Ring& r) {
        for (std::size_t i = 0, n = r.points.size(), j = n - 1; i < n; j = i++) {
            const Point& a = r.points[i];
            const Point& b = r.points[j];
            if ((a.y() > p.y()) != (b.y() > p.y()) &&
                p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
                inside = !inside;
        }
    };
    for (const auto& part : s.parts) {
        ring(part.outer);
        for (const auto& h : part.holes)
            ring(h);
    }
    return inside;
}

double minSpacing(const std::vector<Point>& pts)
{
    std::vector<Point> sorted = pts;
    std::sort(sorted.begin(), sorted.end(), [](const Point& a, const Point& b) { return a.x() < b.x(); });
    double best = 1e300;
    for (std::size_t i = 0; i < sorted.size(); ++i)
        for (std::size_t j = i + 1; j < sorted.size() && sorted[j].x() - sorted[i].x() < best; ++j)
            best = std::min(best, (sorted[j] - sorted[i]).norm());
    return best;
}

/// A 120 x 70 rectangle, with uniform darts from a hash: at radius 0.2 its fill grid has 849 x 496
/// cells, i.e. 27 x 16 tiles of four colours.
FillDomain rectangleDomain()
{
    FillDomain d;
    d.bounds = Bounds{Point(0, 0), Point(120, 70), false};
    d.area = 120.0 * 70.0;
    d.contains = [](const Point& p) { return p.x() >= 0 && p.x() <= 120 && p.y() >= 0 && p.y() <= 70; };
    d.dart = [](std::uint64_t id) {
        return Point(120.0 * ks::sim::uniformDouble(ks::sim::randomBits(9, id, ks::sim::RandomPurpose::ShapeSampling, 0)),
                     70.0 * ks::sim::uniformDouble(ks::sim::randomBits(9, id, ks::sim::RandomPurpose::ShapeSampling, 1)));
    };
    return d;
}

/// The largest distance from a probe on a lattice of spacing `step` over b to its nearest point.
double largestGap(const std::vector<Point>& pts, const Bounds& b, double step, double cell)
{
    const int nx = static_cast<int>((b.max.x() - b.min.x()) / cell) + 1;
    const int ny = static_cast<int>((b.max.y() - b.min.y()) / cell) + 1;
    std::vector<std::vector<Point>> grid(static_cast<std::size_t>(nx * ny));
    auto cellOf = [&](const Point& p) {
        return std::pair{std::clamp(static_cast<int>((p.x() - b.min.x()) / cell), 0, nx - 1),
                         std::clamp(static_cast<int>((p.y() - b.min.y()) / cell), 0, ny - 1)};
    };
    for (const Point& p : pts) {
        const auto [x, y] = cellOf(p);
        grid[static_cast<std::size_t>(y * nx + x)].push_back(p);
    }
    double worst = 0.0;
    for (double py = b.min.y(); py <= b.max.y(); py += step)
        for (double px = b.min.x(); px <= b.max.x(); px += step) {
            const Point q(px, py);
            const auto [x0, y0] = cellOf(q);
            double best = 1e300;
            for (int y = std::max(0, y0 - 1); y <= std::min(ny - 1, y0 + 1); ++y)
                for (int x = std::max(0, x0 - 1); x <= std::min(nx - 1, x0 + 1); ++x)
                    for (const Point& p : grid[static_cast<std::size_t>(y * nx + x)])
                        best = std::min(best, (p - q).norm());
            worst = std::max(worst, std::min(best, cell));
        }
    return worst;
}

} // namespace

class TestSampling : public QObject
{
    Q_OBJECT

private slots:
    void samplesInsideNoneInHoles_data()
    {
        QTest::addColumn<Shape>("shape");
        QTest::addColumn<SamplingMethod>("method");
        const std::pair<const char*, Shape> shapes[] = {
            {"B", letterB()}, {"O", letterO()}, {"8", letter8()}, {"ring+island", ringWithIsland()}};
        for (const auto& [name, shape] : shapes) {
            QTest::newRow((std::string(name) + " uniform").c_str()) << shape << SamplingMethod::UniformRandom;
            QTest::newRow((std::string(name) + " blue").c_str()) << shape << SamplingMethod::BlueNoise;
        }
    }

    void samplesInsideNoneInHoles()
    {
        QFETCH(Shape, shape);
        QFETCH(SamplingMethod, method);
        const ShapeSampler sampler(shape);
        QVERIFY(std::abs(sampler.area() - area(sampler.shape())) < 1e-9 * sampler.area());
        const auto pts = sampler.sample(5000, method, 7);
        QCOMPARE(pts.size(), std::size_t(5000));
        for (const Point& p : pts) {
            QVERIFY(std::isfinite(p.x()) && std::isfinite(p.y()));
            if (sampler.distanceToBoundary(p) > 1e-9)
                QVERIFY2(insideByRays(sampler.shape(), p),
                         qPrintable(QString("(%1, %2)").arg(p.x()).arg(p.y())));
            QVERIFY(sampler.contains(p));
        }
    }

    void queries()
    {
        const ShapeSampler b(letterB());
        QCOMPARE(b.area(), 60.0 - 10.0);
        QVERIFY(b.contains(Point(1, 1)));
        QVERIFY(!b.contains(Point(3, 3)));    // lower hole
        QVERIFY(!b.contains(Point(3, 7)));    // upper hole
        QVERIFY(!b.contains(Point(-0.1, 5))); // outside
        QVERIFY(b.contains(Point(0, 5)));     // boundary counts as inside
        QCOMPARE(b.distanceToBoundary(Point(1, 5)), 1.0);
        QCOMPARE(b.distanceToBoundary(Point(3, 3)), 1.0);
        QCOMPARE(b.distanceToBoundary(Point(-2, 5)), 2.0);
        QVERIFY((b.centroid() - Point(3, 5)).norm() < 1e-9); // symmetric
        double triArea = 0.0;
        for (const auto& t : b.triangles())
            triArea += 0.5 * ((t[1] - t[0]).x() * (t[2] - t[0]).y() - (t[1] - t[0]).y() * (t[2] - t[0]).x());
        QCOMPARE(triArea, 50.0);
    }

    void deterministicInSeed()
    {
        const ShapeSampler s(letterO());
        for (auto method : {SamplingMethod::UniformRandom, SamplingMethod::BlueNoise}) {
            QCOMPARE(s.sample(2000, method, 42), s.sample(2000, method, 42));
            QVERIFY(s.sample(2000, method, 42) != s.sample(2000, method, 43));
            const ShapeSampler again(letterO());
            QCOMPARE(again.sample(2000, method, 42), s.sample(2000, method, 42));
        }
    }

    void uniformityChiSquare_data()
    {
        QTest::addColumn<SamplingMethod>("method");
        QTest::newRow("uniform") << SamplingMethod::UniformRandom;
        QTest::newRow("blue") << SamplingMethod::BlueNoise;
    }

    void uniformityChiSquare()
    {
        // An L-shaped domain split by a 10x10 grid of unit-area cells (75 of them inside); every
        // cell should get count/75 points. With 74 degrees of freedom the 99.9% chi-square quantile
        // is ~118.
        QFETCH(SamplingMethod, method);
        const Shape l{{PolygonWithHoles{
            Ring{{Point(0, 0), Point(10, 0), Point(10, 5), Point(5, 5), Point(5, 10), Point(0, 10)}}, {}}}};
        const ShapeSampler s(l);
        constexpr std::size_t count = 30000;
        const auto pts = s.sample(count, method, 1234);
        std::vector<int> cells(100, 0);
        for (const Point& p : pts)
            ++cells[std::min(9, int(p.y())) * 10 + std::min(9, int(p.x()))];
        const double expected = double(count) / 75.0;
        double chi2 = 0.0;
        for (int y = 0; y < 10; ++y)
            for (int x = 0; x < 10; ++x) {
                const int c = cells[y * 10 + x];
                if (x >= 5 && y >= 5) {
                    QCOMPARE(c, 0);
                    continue;
                }
                chi2 += (c - expected) * (c - expected) / expected;
            }
        QVERIFY2(chi2 < 118.0, qPrintable(QString("chi2 = %1").arg(chi2)));
    }

    void blueNoiseSpacing()
    {
        // Minimum spacing holds: no two points closer than a fixed fraction of the mean spacing
        // sqrt(A / N), while uniform random sampling of the same count clumps far below it.
        for (const Shape& shape : {letterB(), letterO(), ringWithIsland()}) {
            const ShapeSampler s(shape);
            const std::size_t n = 3000;
            const double mean = std::sqrt(s.area() / n);
            const double blue = minSpacing(s.sample(n, SamplingMethod::BlueNoise, 5));
            const double uniform = minSpacing(s.sample(n, SamplingMethod::UniformRandom, 5));
            QVERIFY2(blue >= 0.6 * mean, qPrintable(QString("blue %1 mean %2").arg(blue).arg(mean)));
            QVERIFY(blue >= 0.9 * 0.9 * s.blueNoiseRadius(n));
            QVERIFY(uniform < 0.1 * mean);
        }
    }

    void tiledFillIsTheSameOnAnyThreadCount()
    {
        // The tiles of one colour grow concurrently, each from its own stream: the points must not
        // depend on how many threads share them, or on which thread takes which tile.
        const FillDomain d = rectangleDomain();
        const std::vector<Point> one = poissonDiskFill(d, 0.2, 7, 1);
        QVERIFY(one.size() > 100000);
        QCOMPARE(poissonDiskFill(d, 0.2, 7, 2), one);
        QCOMPARE(poissonDiskFill(d, 0.2, 7, 3), one);
        QVERIFY(poissonDiskFill(d, 0.2, 8, 2) != one);
    }

    void tiledFillKeepsSpacingAndLeavesNoGaps()
    {
        // Every pair at least r apart, across tile borders too, and no spot of the rectangle farther
        // than 2r from every point: a hole that wide is one no growth reached (a seam or a tile
        // piece without darts). A maximal set would keep every spot within r; Bridson's 30 tries
        // per point leave a few up to ~1.3r.
        const FillDomain d = rectangleDomain();
        const double r = 0.2;
        const std::vector<Point> pts = poissonDiskFill(d, r, 7, 2);
        QVERIFY(minSpacing(pts) >= r);
        const double gap = largestGap(pts, d.bounds, 0.05, 1.0);
        QVERIFY2(gap < 2.0 * r, qPrintable(QString("largest gap %1").arg(gap)));
    }

    void blueNoiseSpacingAtManyTiles()
    {
        // Enough points for the fill to cut the shapes into many tiles: still exactly n points,
        // all inside, none closer than the first radius tried (one fill overshoots).
        for (const Shape& shape : {letterB(), ringWithIsland()}) {
            const ShapeSampler s(shape);
            const std::size_t n = 60000;
            const auto pts = s.sample(n, SamplingMethod::BlueNoise, 3);
            QCOMPARE(pts.size(), n);
            QVERIFY(std::all_of(pts.begin(), pts.end(), [&](const Point& p) { return s.contains(p); }));
            QVERIFY(minSpacing(pts) >= s.blueNoiseRadius(n));
        }
    }

    void badShapeThrows() { QVERIFY_THROWS_EXCEPTION(ShapeError, ShapeSampler(Shape{})); }

    void thinSliverBlueNoiseIsAnErrorNotACrash()
    {
        const ShapeSampler s(
            Shape{{PolygonWithHoles{Ring{{Point(0, 0), Point(1000, 1000), Point(1000, 1000.001)}}, {}}}});
        QCOMPARE(s.sample(100000, SamplingMethod::UniformRandom, 1).size(), std::size_t(100000));
        QVERIFY_THROWS_EXCEPTION(ShapeError, s.sample(100000, SamplingMethod::BlueNoise, 1));
    }

    void moveKeepsState()
    {
        ShapeSampler a(letterB());
        ShapeSampler b(std::move(a));
        QCOMPARE(b.area(), 50.0);
    }
};

QTEST_GUILESS_MAIN(TestSampling)
#include "test_sampling.moc"
