#include "geometry/assignment.h"
#include "geometry/sampling.h"
#include "geometry_test_shapes.h"

#include <QTest>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

using namespace ks::geometry;
using namespace ks::geometry::test;

namespace {

bool isPermutation(std::vector<std::uint32_t> a)
{
    std::sort(a.begin(), a.end());
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i] != i)
            return false;
    return true;
}

/// A Howdy-like scene without fonts: a ball of particles centred on five block "letters" in a row.
std::pair<std::vector<Point>, std::vector<Point>> ballToLetters(std::size_t n)
{
    const ShapeSampler ball(Shape{{PolygonWithHoles{circle({23.5, 0}, 8, 128), {}}}});
    Shape letters;
    for (int i = 0; i < 5; ++i) {
        const double x = 10.0 * i;
        letters.parts.push_back(PolygonWithHoles{rect(x, -5, x + 7, 5), {rect(x + 2, -3, x + 5, 3)}});
    }
    const ShapeSampler text(letters);
    return {ball.sample(n, SamplingMethod::UniformRandom, 1),
            text.sample(n, SamplingMethod::UniformRandom, 2)};
}

} // namespace

class TestAssignment : public QObject
{
    Q_OBJECT

private slots:
    void permutationsAndDeterminism()
    {
        const auto [src, dst] = ballToLetters(5003);
        for (auto m : {AssignmentMethod::Random, AssignmentMethod::LeastTravel}) {
            const auto a = assign(src, dst, m, 9);
            QCOMPARE(a.size(), src.size());
            QVERIFY(isPermutation(a));
            QCOMPARE(assign(src, dst, m, 9), a);
        }
        QVERIFY(assign(src, dst, AssignmentMethod::Random, 9) !=
                assign(src, dst, AssignmentMethod::Random, 10));
    }

    void sizeMismatchThrows()
    {
        const std::vector<Point> a(3), b(4);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, assign(a, b, AssignmentMethod::Random, 0));
    }

    void nonFiniteThrows()
    {
        const std::vector<Point> a{Point(0, 0), Point(1, 1)}, b{Point(0, 0), Point(std::nan(""), 0)};
        try {
            assign(a, b, AssignmentMethod::LeastTravel, 0);
            QFAIL("no exception");
        } catch (const std::invalid_argument& e) {
            QCOMPARE(QString(e.what()), QString("assign: targets[1] is not finite"));
        }
    }

    void emptyAndTiny()
    {
        QVERIFY(assign({}, {}, AssignmentMethod::LeastTravel, 0).empty());
        const std::vector<Point> s{Point(0, 0), Point(10, 0)}, t{Point(11, 0), Point(1, 0)};
        QCOMPARE(assign(s, t, AssignmentMethod::LeastTravel, 0), (std::vector<std::uint32_t>{1, 0}));
    }

    void leastTravelBeatsRandomBy30Percent()
    {
        const auto [src, dst] = ballToLetters(20000);
        const double random = totalTravel(src, dst, assign(src, dst, AssignmentMethod::Random, 3));
        const double least = totalTravel(src, dst, assign(src, dst, AssignmentMethod::LeastTravel, 3));
        qInfo("random %.1f least-travel %.1f (%.1f%% less)", random, least, 100.0 * (1.0 - least / random));
        QVERIFY(least <= 0.7 * random);
    }

    void translationIsNearlyIdentity()
    {
        // Optimal transport of a set onto its own translate is the translation: every particle moves
        // by the offset, so the total equals n * |offset| and no paths cross.
        const ShapeSampler s(letterB());
        const auto src = s.sample(4000, SamplingMethod::BlueNoise, 4);
        std::vector<Point> dst = src;
        for (Point& p : dst)
            p += Point(0.5, 0.25);
        std::reverse(dst.begin(), dst.end());
        const double least = totalTravel(src, dst, assign(src, dst, AssignmentMethod::LeastTravel, 0));
        const double ideal = src.size() * Point(0.5, 0.25).norm();
        QVERIFY2(least < 1.25 * ideal, qPrintable(QString("%1 vs %2").arg(least).arg(ideal)));
    }
};

QTEST_GUILESS_MAIN(TestAssignment)
#include "test_assignment.moc"
