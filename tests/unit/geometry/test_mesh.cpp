// Mesh import, sampling on and in meshes, and least-travel assignment in 3D. Distances and inside
// tests here use CGAL's AABB tree and Side_of_triangle_mesh directly, not the sampler's code.
#include "geometry/assignment.h"
#include "geometry/mesh.h"
#include "geometry/mesh_sampling.h"
#include "geometry/shape_error.h"

#include "cgal_mesh_check.h"

#include <Eigen/Geometry>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

using namespace ks::geometry;

namespace {

using ks::testing::K;
using ks::testing::SM;
using ks::testing::Tree;
using ks::testing::toSurfaceMesh;

std::string torusPath()
{
    return std::string(std::getenv("KEYSWARM_SOURCE_DIR")) + "/resources/examples/torus.ply";
}

double diagonal(const Mesh& m)
{
    const auto [lo, hi] = meshBounds(m);
    return (hi - lo).norm();
}

/// A unit cube of quads whose vertex colour is its position: OBJ `v x y z r g b`.
const char* kColouredCube = "v 0 0 0 0 0 0\nv 1 0 0 1 0 0\nv 1 1 0 1 1 0\nv 0 1 0 0 1 0\n"
                            "v 0 0 1 0 0 1\nv 1 0 1 1 0 1\nv 1 1 1 1 1 1\nv 0 1 1 0 1 1\n"
                            "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";

QString refusal(std::string_view bytes, std::string_view format)
{
    try {
        readMesh(bytes, format);
    } catch (const ShapeError& e) {
        return QString::fromStdString(e.what());
    }
    return {};
}

std::vector<double> nearestNeighbourDistances(const std::vector<Point3>& pts)
{
    std::vector<double> out(pts.size(), 1e300);
    for (std::size_t i = 0; i < pts.size(); ++i)
        for (std::size_t j = 0; j < pts.size(); ++j)
            if (i != j)
                out[i] = std::min(out[i], (pts[i] - pts[j]).norm());
    return out;
}

} // namespace

class TestMesh : public QObject
{
    Q_OBJECT

private slots:
    void readsThePlyTorusWithItsColours()
    {
        const Mesh m = readMeshFile(torusPath());
        QCOMPARE(m.vertices.size(), std::size_t(768));
        QCOMPARE(m.triangles.size(), std::size_t(1536)); // 768 quads, triangulated
        QVERIFY(m.closed);
        QCOMPARE(m.colors.size(), m.vertices.size());
        const auto [lo, hi] = std::minmax_element(m.colors.begin(), m.colors.end(),
                                                  [](const auto& a, const auto& b) { return a[0] < b[0]; });
        QVERIFY((*hi)[0] - (*lo)[0] > 0.3); // the colours change round the ring
    }

    void readsObjColoursStlAndOff()
    {
        const Mesh cube = readMesh(kColouredCube, "OBJ");
        QCOMPARE(cube.triangles.size(), std::size_t(12));
        QVERIFY(cube.closed);
        QCOMPARE(cube.colors.size(), std::size_t(8));
        for (std::size_t i = 0; i < 8; ++i)
            for (int a = 0; a < 3; ++a)
                QCOMPARE(cube.colors[i][static_cast<std::size_t>(a)], cube.vertices[i][a]);

        const char* stl = "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
                          "endloop\nendfacet\nendsolid t\n";
        const Mesh tri = readMesh(stl, "stl");
        QCOMPARE(tri.triangles.size(), std::size_t(1));
        QVERIFY(!tri.closed);
        QVERIFY(tri.colors.empty());

        const char* off = "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
        const Mesh tet = readMesh(off, "off");
        QCOMPARE(tet.triangles.size(), std::size_t(4));
        QVERIFY(tet.closed);
    }

    void repairsDuplicatePointsAndDegenerateFaces()
    {
        // Two triangles of a square given with their own copies of the shared corners, and a
        // face that collapses to a segment.
        const char* off = "OFF\n7 3 0\n0 0 0\n1 0 0\n1 1 0\n0 0 0\n1 1 0\n0 1 0\n2 2 2\n"
                          "3 0 1 2\n3 3 4 5\n3 0 3 6\n";
        const Mesh m = readMesh(off, "off");
        QCOMPARE(m.triangles.size(), std::size_t(2));
        QCOMPARE(m.vertices.size(), std::size_t(4)); // merged, the lone vertex of the dropped face gone
    }

    void refusesBadMeshes()
    {
        QVERIFY(refusal("", "obj").contains(QLatin1String("empty")));
        QVERIFY(refusal("this is not a mesh\n\x01\x02", "ply").contains(QLatin1String("cannot read")));
        QVERIFY(refusal("OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n", "off").contains(QLatin1String("no area")));
        QVERIFY(refusal("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "dae").contains(QLatin1String("unknown mesh format")));
        QVERIFY(refusal("OFF\n0 0 0\n", "off").contains(QLatin1String("no faces")));
        std::string many = "OFF\n4 " + std::to_string(kMaxMeshTriangles / 2 + 1) + " 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n";
        for (std::size_t i = 0; i <= kMaxMeshTriangles / 2; ++i)
            many += "4 0 1 2 3\n";
        QVERIFY(refusal(many, "off").contains(QLatin1String("more than the limit")));
        for (const QString& message : {refusal("", "obj"), refusal(many, "off")})
            QVERIFY(!message.contains(QLatin1Char('\n')));
    }

    void refusesToFillAnOpenMesh()
    {
        const Mesh open = readMesh("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "off");
        QVERIFY_THROWS_EXCEPTION(ShapeError, MeshSampler(open, MeshFill::Volume));
        QCOMPARE(MeshSampler(open, MeshFill::Surface).sample(50, 1).points.size(), std::size_t(50));
    }

    void surfaceSamplesLieOnTheSurfaceEvenlyAndDeterministically()
    {
        const Mesh m = readMeshFile(torusPath());
        const MeshSampler sampler(m, MeshFill::Surface);
        const std::size_t n = 4000;
        const MeshSamples s = sampler.sample(n, 7);
        QCOMPARE(s.points.size(), n);
        QCOMPARE(s.colors.size(), n);
        QVERIFY(s.points == sampler.sample(n, 7).points);
        QVERIFY(s.points != sampler.sample(n, 8).points);

        const SM sm = toSurfaceMesh(m);
        Tree tree(faces(sm).first, faces(sm).second, sm);
        tree.accelerate_distance_queries();
        const double tolerance = 0.005 * diagonal(m);
        std::size_t near = 0;
        for (const Point3& p : s.points)
            if (std::sqrt(tree.squared_distance(K::Point_3(p.x(), p.y(), p.z()))) <= tolerance)
                ++near;
        QVERIFY2(near >= n * 99 / 100, qPrintable(QString::number(near)));

        // Blue noise: almost no pair closer than a fifth of the hexagonal spacing, where a uniform
        // random fill has about 13% of its points.
        const double hexSpacing = std::sqrt(2.0 * sampler.measure() / (std::sqrt(3.0) * double(n)));
        const auto nn = nearestNeighbourDistances(s.points);
        const auto close = std::count_if(nn.begin(), nn.end(), [&](double d) { return d < 0.2 * hexSpacing; });
        QVERIFY2(close < static_cast<long>(n / 100), qPrintable(QString::number(close)));
    }

    void surfaceColoursInterpolateTheVertexColours()
    {
        const Mesh cube = readMesh(kColouredCube, "obj");
        const MeshSamples s = MeshSampler(cube, MeshFill::Surface).sample(500, 3);
        for (std::size_t i = 0; i < s.points.size(); ++i)
            for (int a = 0; a < 3; ++a)
                QVERIFY(std::abs(s.colors[i][static_cast<std::size_t>(a)] - s.points[i][a]) < 1e-9);
    }

    void volumeSamplesLieInside()
    {
        const Mesh m = readMeshFile(torusPath());
        const MeshSampler sampler(m, MeshFill::Volume);
        const std::size_t n = 3000;
        const MeshSamples s = sampler.sample(n, 11);
        QCOMPARE(s.points.size(), n);
        QCOMPARE(s.colors.size(), n);
        QVERIFY(s.points == sampler.sample(n, 11).points);
        const SM sm = toSurfaceMesh(m);
        const CGAL::Side_of_triangle_mesh<SM, K> side(sm);
        std::size_t inside = 0;
        for (const Point3& p : s.points)
            if (side(K::Point_3(p.x(), p.y(), p.z())) == CGAL::ON_BOUNDED_SIDE)
                ++inside;
        QVERIFY2(inside >= n * 99 / 100, qPrintable(QString::number(inside)));
        // Interior points, not a shell: a good share lies away from the surface.
        Tree tree(faces(sm).first, faces(sm).second, sm);
        tree.accelerate_distance_queries();
        const auto deep = std::count_if(s.points.begin(), s.points.end(), [&](const Point3& p) {
            return std::sqrt(tree.squared_distance(K::Point_3(p.x(), p.y(), p.z()))) > 0.1;
        });
        QVERIFY(deep > static_cast<long>(n / 4));
    }

    void leastTravelIn3dBeatsRandom()
    {
        const Mesh m = readMeshFile(torusPath());
        const std::size_t n = 6000;
        const MeshSamples targets = MeshSampler(m, MeshFill::Surface).sample(n, 5);
        // Sources: smoke spread through a ball round the torus, as at a keyframe's activation.
        std::vector<Point3> sources;
        for (std::size_t i = 0; sources.size() < n; ++i) {
            const Point3 q(std::fmod(i * 0.6180339887, 1.0) * 2 - 1, std::fmod(i * 0.7548776662, 1.0) * 2 - 1,
                           std::fmod(i * 0.5698402910, 1.0) * 2 - 1);
            if (q.norm() <= 1.0)
                sources.push_back(Point3(0.0, -0.3, 0.0) + 1.5 * q);
        }
        const auto random = assign3d(sources, targets.points, AssignmentMethod::Random, 1);
        const auto least = assign3d(sources, targets.points, AssignmentMethod::LeastTravel, 1);
        std::vector<std::uint32_t> sorted = least;
        std::sort(sorted.begin(), sorted.end());
        for (std::size_t i = 0; i < n; ++i)
            QCOMPARE(sorted[i], std::uint32_t(i));
        const double r = totalTravel3d(sources, targets.points, random);
        const double l = totalTravel3d(sources, targets.points, least);
        QVERIFY2(l <= 0.7 * r, qPrintable(QStringLiteral("least %1, random %2").arg(l).arg(r)));
        QVERIFY(least == assign3d(sources, targets.points, AssignmentMethod::LeastTravel, 1));
    }
};

QTEST_GUILESS_MAIN(TestMesh)
#include "test_mesh.moc"
