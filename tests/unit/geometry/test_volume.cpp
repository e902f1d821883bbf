// Volumes (issue 16): boxes, spheres and closed meshes with an inside test, the nearest surface
// point with its outward normal and signed distance, and uniform samples inside. The mesh answers
// are checked against closed forms (a cube against the box, an octahedron against |x|+|y|+|z|).
#include "geometry/shape_error.h"
#include "geometry/volume.h"

#include "solid_meshes.h"

#include <QTest>

#include <cmath>
#include <random>

using namespace ks::geometry;

namespace {

VolumeDef box(const Point3& c, const Point3& h)
{
    VolumeDef v;
    v.kind = VolumeKind::Box;
    v.center = c;
    v.halfExtents = h;
    return v;
}

VolumeDef sphere(const Point3& c, double r)
{
    VolumeDef v;
    v.kind = VolumeKind::Sphere;
    v.center = c;
    v.radius = r;
    return v;
}

VolumeDef meshVolume(const Mesh& m)
{
    VolumeDef v;
    v.kind = VolumeKind::Mesh;
    v.mesh = m;
    return v;
}

QString refusal(const VolumeDef& d)
{
    try {
        Volume v(d);
    } catch (const ShapeError& e) {
        return QString::fromStdString(e.what());
    }
    return {};
}

} // namespace

class TestVolume : public QObject
{
    Q_OBJECT

private slots:
    void boxInsideAndNearest();
    void sphereInsideAndNearest();
    void cubeMeshAgreesWithTheBox();
    void octahedronNormalsAndDistances();
    void badVolumesAreRefused();
    void samplesAreUniformInside();
};

void TestVolume::boxInsideAndNearest()
{
    const Volume v(box({1, 2, 3}, {1, 0.5, 2}));
    QVERIFY(v.contains({1.5, 2.2, 4.5}));
    QVERIFY(!v.contains({2.5, 2.0, 3.0}));
    QVERIFY(!v.contains({2.0, 2.0, 3.0})); // on a face: outside
    QCOMPARE(v.measure(), 8.0 * 1.0 * 0.5 * 2.0);
    // Inside, nearest the +y face (0.1 away; the others are farther).
    SurfacePoint s = v.nearest({1.2, 2.4, 3.5});
    QVERIFY((s.normal - Point3(0, 1, 0)).norm() < 1e-12);
    QVERIFY((s.point - Point3(1.2, 2.5, 3.5)).norm() < 1e-12);
    QVERIFY(std::abs(s.signedDistance + 0.1) < 1e-12);
    // Inside, nearest the -z face.
    s = v.nearest({1.0, 2.0, 1.2});
    QVERIFY((s.normal - Point3(0, 0, -1)).norm() < 1e-12);
    QVERIFY(std::abs(s.point.z() - 1.0) < 1e-12);
    // Outside beyond an edge: the clamped point, the normal toward the query point.
    s = v.nearest({3.0, 3.5, 3.0});
    QVERIFY((s.point - Point3(2.0, 2.5, 3.0)).norm() < 1e-12);
    QVERIFY((s.normal - Point3(1, 1, 0).normalized()).norm() < 1e-12);
    QVERIFY(std::abs(s.signedDistance - std::sqrt(2.0)) < 1e-12);
}

void TestVolume::sphereInsideAndNearest()
{
    const Volume v(sphere({0, 0, 1}, 2.0));
    QVERIFY(v.contains({0, 1.9, 1}));
    QVERIFY(!v.contains({0, 0, 3.0001}));
    const SurfacePoint in = v.nearest({0, 0, 2.5});
    QVERIFY((in.normal - Point3(0, 0, 1)).norm() < 1e-12);
    QVERIFY((in.point - Point3(0, 0, 3)).norm() < 1e-12);
    QVERIFY(std::abs(in.signedDistance + 0.5) < 1e-12);
    const SurfacePoint out = v.nearest({3, 4, 1});
    QVERIFY(std::abs(out.signedDistance - 3.0) < 1e-12);
    const auto [lo, hi] = v.bounds();
    QVERIFY((lo - Point3(-2, -2, -1)).norm() < 1e-12 && (hi - Point3(2, 2, 3)).norm() < 1e-12);
}

void TestVolume::cubeMeshAgreesWithTheBox()
{
    const Point3 c(0.5, -1.0, 2.0);
    const Volume m(meshVolume(ks::testing::cubeMesh(c, 0.75)));
    const Volume b(box(c, Point3::Constant(0.75)));
    QVERIFY(std::abs(m.measure() - b.measure()) < 1e-9);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-1.2, 1.2);
    int inside = 0;
    for (int i = 0; i < 4000; ++i) {
        const Point3 p = c + Point3(u(rng), u(rng), u(rng));
        const SurfacePoint sb = b.nearest(p);
        if (std::abs(sb.signedDistance) < 1e-6)
            continue;
        QCOMPARE(m.contains(p), b.contains(p));
        inside += b.contains(p);
        const SurfacePoint sm = m.nearest(p);
        QVERIFY2(std::abs(sm.signedDistance - sb.signedDistance) < 1e-9, qPrintable(QString::number(i)));
        QVERIFY((sm.point - sb.point).norm() < 1e-9);
        // Normals agree away from the edges (where the nearest face is a tie).
        if (std::abs(sb.signedDistance) > 0.05 || sb.signedDistance > 0.0) {
            const Point3 q = p - c;
            const Point3 a = q.cwiseAbs();
            const double gap = a.maxCoeff() - (a.sum() - a.maxCoeff() - a.minCoeff());
            if (sb.signedDistance > 0.0 || gap > 1e-3)
                QVERIFY2((sm.normal - sb.normal).norm() < 1e-6, qPrintable(QString::number(i)));
        }
    }
    QVERIFY(inside > 500);
}

void TestVolume::octahedronNormalsAndDistances()
{
    const double r = 1.0;
    const Volume v(meshVolume(ks::testing::octahedronMesh({0, 0, 0}, r)));
    QVERIFY(std::abs(v.measure() - 4.0 / 3.0) < 1e-12);
    // Inside, near the middle of the (+,+,+) face: the normal is (1,1,1)/sqrt(3) and the distance
    // that of the plane x + y + z = 1.
    const Point3 p(0.3, 0.25, 0.35);
    QVERIFY(v.contains(p));
    const SurfacePoint s = v.nearest(p);
    const Point3 n = Point3(1, 1, 1).normalized();
    QVERIFY((s.normal - n).norm() < 1e-9);
    QVERIFY(std::abs(s.signedDistance - (p.sum() - 1.0) / std::sqrt(3.0)) < 1e-12);
    QVERIFY(std::abs(s.point.sum() - 1.0) < 1e-12);
    // A point on the surface gets the face's outward normal too.
    const SurfacePoint on = v.nearest(s.point);
    QVERIFY((on.normal - n).norm() < 1e-9);
    QVERIFY(!v.contains({0.5, 0.4, 0.2}));
    QVERIFY(v.contains({-0.2, -0.3, -0.4}));
}

void TestVolume::badVolumesAreRefused()
{
    QVERIFY(refusal(box({0, 0, 0}, {1, 0, 1})).contains("box half size"));
    QVERIFY(refusal(sphere({0, 0, 0}, -1)).contains("sphere radius"));
    QVERIFY(refusal(sphere({NAN, 0, 0}, 1)).contains("finite"));
    Mesh open = ks::testing::cubeMesh({0, 0, 0}, 1);
    open.triangles.pop_back();
    open.closed = false;
    QVERIFY(refusal(meshVolume(open)).contains("open"));
    QVERIFY(refusal(meshVolume(Mesh{})).contains("no triangles"));
}

void TestVolume::samplesAreUniformInside()
{
    for (const VolumeDef& d : {box({1, 0, -1}, {0.5, 1, 2}), sphere({0, 2, 0}, 1.5),
                               meshVolume(ks::testing::octahedronMesh({0, 0, 1}, 2))}) {
        const Volume v(d);
        const std::size_t n = 20000;
        const auto pts = v.sample(n, 42);
        QCOMPARE(pts.size(), n);
        QCOMPARE(v.sample(n, 42), pts); // a pure function of the seed
        QVERIFY(v.sample(n, 43) != pts);
        // Inside, and uniform: the share in the half of the volume below its centre's z is 1/2,
        // and for the sphere the share within half the radius is 1/8.
        const auto [lo, hi] = v.bounds();
        const double zMid = 0.5 * (lo.z() + hi.z());
        std::size_t below = 0, core = 0;
        for (const Point3& p : pts) {
            QVERIFY(v.contains(p) || v.nearest(p).signedDistance > -1e-12);
            below += p.z() < zMid;
            core += (p - d.center).norm() < 0.5 * d.radius;
        }
        QVERIFY(std::abs(double(below) / double(n) - 0.5) < 0.015);
        if (d.kind == VolumeKind::Sphere)
            QVERIFY(std::abs(double(core) / double(n) - 0.125) < 0.01);
    }
}

QTEST_APPLESS_MAIN(TestVolume)
#include "test_volume.moc"
