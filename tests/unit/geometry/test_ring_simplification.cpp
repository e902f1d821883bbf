// geometry::simplifiedForSampling: dense rings lose only what lies within the stated tolerance of
// the shape's size, ordinary shapes are untouched, and a million-vertex ring becomes cheap.

#include "geometry/ring_simplification.h"
#include "geometry/shape_validation.h"

#include <QElapsedTimer>
#include <QtTest>

#include <cmath>

using namespace ks::geometry;

namespace {

Ring circle(double r, std::size_t n)
{
    Ring ring;
    for (std::size_t i = 0; i < n; ++i) {
        const double a = 2.0 * M_PI * static_cast<double>(i) / static_cast<double>(n);
        ring.points.emplace_back(r * std::cos(a), r * std::sin(a));
    }
    return ring;
}

} // namespace

class TestRingSimplification : public QObject
{
    Q_OBJECT

private slots:
    void ordinaryShapesAreKept()
    {
        Shape s;
        s.parts.push_back({circle(1.0, 5000), {circle(0.5, 5000)}});
        const Shape out = simplifiedForSampling(normalized(s));
        QCOMPARE(vertexCount(out), std::size_t(10000));
    }

    void millionVertexRingWithinTolerance()
    {
        Shape s;
        s.parts.push_back({circle(1.0, 1'000'000), {circle(0.5, 200'000)}});
        const Shape in = normalized(s);
        QElapsedTimer timer;
        timer.start();
        const Shape out = simplifiedForSampling(in);
        qInfo("1.2M vertices -> %zu in %lld ms", vertexCount(out), static_cast<long long>(timer.elapsed()));
        QVERIFY(vertexCount(out) < 5000);
        QCOMPARE(out.parts.size(), std::size_t(1));
        QCOMPARE(out.parts[0].holes.size(), std::size_t(1));
        // Every kept vertex is an original one, and the outline moved by at most the tolerance: a
        // chord of the unit circle lies within 1 - cos(half angle) of it.
        const double tolerance = kSimplifyTolerance * std::hypot(2.0, 2.0);
        const std::vector<Point>& p = out.parts[0].outer.points;
        for (std::size_t i = 0; i < p.size(); ++i) {
            QVERIFY(std::abs(p[i].norm() - 1.0) < 1e-12);
            const Point mid = (p[i] + p[(i + 1) % p.size()]) / 2.0;
            QVERIFY2(1.0 - mid.norm() <= tolerance * 1.0001, qPrintable(QString::number(1.0 - mid.norm())));
        }
        QVERIFY(std::abs(area(out) - area(in)) < 1e-3 * area(in));
    }
};

QTEST_GUILESS_MAIN(TestRingSimplification)
#include "test_ring_simplification.moc"
