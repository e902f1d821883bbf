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
#include <cstdio>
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

    // Issue 29 item 4: every count in a file is checked against the bytes that remain (and the
    // limits) before anything is allocated for it; the campaign's files cost 2-30 s and 2-17 GB.
    void hostileCountsAreRefusedBeforeAnythingIsAllocated_data()
    {
        QTest::addColumn<QByteArray>("bytes");
        QTest::addColumn<QString>("format");
        QTest::addColumn<QString>("expected");
        QTest::newRow("OFF face of 1e9 corners (45 bytes)")
            << QByteArray("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n1000000000 0 1 2\n") << "off"
            << "face 0 names 1000000000 corners, but its line holds 3 numbers";
        QTest::newRow("OFF header of 1e8 faces")
            << QByteArray("OFF\n3 100000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n") << "off"
            << "the header names 3 vertices and 100000000 faces, more than the";
        QTest::newRow("OFF negative vertex count") << QByteArray("OFF\n-3 1 0\n3 0 1 2\n") << "off"
                                                   << "counts are negative (-3 vertices";
        QTest::newRow("OFF negative corner count")
            << QByteArray("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n-3 0 1 2\n") << "off" << "face 0 has -3 corners";
        const QByteArray plyHead("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                 "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                                 "end_header\n0 0 0\n1 0 0\n0 1 0\n");
        QTest::newRow("ASCII PLY list of 1e9") << plyHead + "1000000000 0 1 2\n" << "ply"
                                               << "face 0 has a list of 1000000000 items, more than the";
        QTest::newRow("ASCII PLY negative list") << plyHead + "-3 0 1 2\n" << "ply" << "face 0 has a list of -3 items";
        QByteArray negativeElement = plyHead;
        negativeElement.replace("element vertex 3", "element vertex -3");
        QTest::newRow("PLY negative element count") << negativeElement << "ply" << "negative count (-3)";
        QByteArray manyVertices = plyHead;
        manyVertices.replace("element vertex 3", "element vertex 4000000000");
        QTest::newRow("PLY header of 4e9 vertices") << manyVertices << "ply" << "limit of 6000000 vertices";
        QByteArray binary("ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
                          "property float y\nproperty float z\nelement face 1\n"
                          "property list uint int vertex_indices\nend_header\n");
        const float corners[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
        binary.append(reinterpret_cast<const char*>(corners), sizeof corners);
        binary.append("\xFF\xFF\xFF\xFF", 4); // 4294967295 indices, then three
        const std::int32_t tri[3] = {0, 1, 2};
        binary.append(reinterpret_cast<const char*>(tri), sizeof tri);
        QTest::newRow("binary PLY list of 0xFFFFFFFF") << binary << "ply"
                                                       << "face 0 has a list of 4294967295 items, more than the 12 bytes";
        QByteArray stl(80, 'x');
        stl.append("\x00\x00\x00\x40", 4); // 2^30 triangles in a 134-byte file
        stl.append(QByteArray(50, '\0'));
        QTest::newRow("binary STL of 2^30 triangles") << stl << "stl"
                                                      << "names 1073741824 triangles, but the file's 134 bytes hold 1";
        QTest::newRow("OBJ negative index before the first vertex")
            << QByteArray("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n") << "obj" << "comes before the first vertex";
    }

    void hostileCountsAreRefusedBeforeAnythingIsAllocated()
    {
        QFETCH(QByteArray, bytes);
        QFETCH(QString, format);
        QFETCH(QString, expected);
        const QString message =
            refusal(std::string_view(bytes.constData(), std::size_t(bytes.size())), format.toStdString());
        QVERIFY2(message.contains(expected), qPrintable(message));
        QVERIFY(message.startsWith(QLatin1String("cannot read the ") + format));
        QVERIFY(!message.contains(QLatin1Char('\n')));
    }

    // Item 5: the triangle limit stops reading at the face that passes it, in every format.
    void theTriangleLimitStopsReading_data()
    {
        QTest::addColumn<QString>("format");
        QTest::newRow("obj") << "obj";
        QTest::newRow("off") << "off";
        QTest::newRow("ply") << "ply";
        QTest::newRow("stl") << "stl";
    }

    void theTriangleLimitStopsReading()
    {
        QFETCH(QString, format);
        const std::size_t faces = kMaxMeshTriangles / 2 + 1; // quads (STL: 2M + 1 triangles)
        std::string text;
        if (format == "obj") {
            text = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";
            for (std::size_t i = 0; i < faces; ++i)
                text += "f 1\t2 3 4\n";
        } else if (format == "off") {
            text = "OFF\n4 " + std::to_string(faces) + " 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n";
            for (std::size_t i = 0; i < faces; ++i)
                text += "4 0 1 2 3\n";
        } else if (format == "ply") {
            text = "ply\nformat ascii 1.0\nelement vertex 4\nproperty double x\nproperty double y\nproperty double z\n"
                   "element face " + std::to_string(faces) + "\nproperty list uchar int vertex_indices\nend_header\n"
                   "0 0 0\n1 0 0\n1 1 0\n0 1 0\n";
            for (std::size_t i = 0; i < faces; ++i)
                text += "4 0 1 2 3\n";
        } else {
            // One loop of 2M + 3 corners: 26 MB, where 2M facets would be 160 MB.
            text = "solid s\nfacet normal 0 0 1\nouter loop\n";
            for (std::size_t i = 0; i < kMaxMeshTriangles + 3; ++i)
                text += "vertex 0 0 0\n";
            text += "endloop\nendfacet\nendsolid s\n";
        }
        const QString message = refusal(text, format.toStdString());
        const std::size_t stop = format == "stl" ? 0 : faces - 1;
        QVERIFY2(message.contains(QStringLiteral("face %1 makes more than the limit of 2000000 triangles").arg(stop)),
                 qPrintable(message));
    }

    // Item 6: a face that does not flatten goes to CGAL's hole filling, cubic in its corners
    // (10k corners: 48 s, 2 GB); flat faces of any size are a Delaunay triangulation.
    void bigFacesAreTriangulatedOrRefusedBounded()
    {
        const std::size_t n = 10'000;
        auto face = [n](bool flat) {
            std::string text;
            for (std::size_t i = 0; i < n; ++i) {
                // Flat: a circle. Not flat: round the circle three times, up and down.
                const double t = 2.0 * M_PI * double(i) / double(n) * (flat ? 1.0 : 3.0);
                char line[96];
                std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", std::cos(t), std::sin(t),
                              flat ? 0.0 : 0.3 * double(i % 2));
                text += line;
            }
            text += "f";
            for (std::size_t i = 1; i <= n; ++i) {
                text += ' ';
                text += std::to_string(i);
            }
            text += '\n';
            return text;
        };
        const Mesh disc = readMesh(face(true), "obj");
        QCOMPARE(disc.triangles.size(), n - 2);
        const QString message = refusal(face(false), "obj");
        QVERIFY2(message.contains(QLatin1String("mesh face 0 has 10000 corners and is not flat")), qPrintable(message));
        QVERIFY(message.contains(QLatin1String("at most 1000 corners")));
    }

    // Item 14: what real exporters write: a UTF-8 byte-order mark, tabs, CRLF, `vt`/`vn` corners.
    void readsObjWithAByteOrderMarkAndTabs()
    {
        const char* obj = "\xEF\xBB\xBF# exported\r\nv\t0\t0\t0\r\nv\t1\t0\t0\r\nv\t1\t1\t0\r\nv\t0\t1\t0\r\n"
                          "vt\t0\t0\r\nvn\t0\t0\t1\r\nf\t1/1/1\t2/1/1\t3/1/1\t4/1/1\r\n";
        const Mesh m = readMesh(obj, "obj");
        QCOMPARE(m.triangles.size(), std::size_t(2));
        QCOMPARE(m.vertices.size(), std::size_t(4));
        // And a binary STL, a binary PLY and a big-endian PLY give the same square.
        QByteArray stl(80, ' ');
        const std::uint32_t count = 2;
        stl.append(reinterpret_cast<const char*>(&count), 4);
        const float facets[2][12] = {{0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 1, 0}, {0, 0, 1, 0, 0, 0, 1, 1, 0, 0, 1, 0}};
        for (const auto& f : facets) {
            stl.append(reinterpret_cast<const char*>(f), sizeof f);
            stl.append("\0\0", 2);
        }
        const Mesh fromStl = readMesh(std::string_view(stl.constData(), std::size_t(stl.size())), "stl");
        QCOMPARE(fromStl.triangles.size(), std::size_t(2));
        QCOMPARE(fromStl.vertices.size(), std::size_t(4));
        QByteArray big("ply\nformat binary_big_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                       "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
                       "element face 1\nproperty list uchar uint vertex_indices\nend_header\n");
        const float xyz[4][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
        auto be = [&big](const void* p, int n) {
            for (int k = n - 1; k >= 0; --k)
                big.append(static_cast<const char*>(p)[k]);
        };
        for (const auto& v : xyz) {
            for (const float c : v)
                be(&c, 4);
            big.append("\xFF\x00\x80", 3);
        }
        big.append('\x04');
        for (std::uint32_t i = 0; i < 4; ++i)
            be(&i, 4);
        const Mesh fromPly = readMesh(std::string_view(big.constData(), std::size_t(big.size())), "ply");
        QCOMPARE(fromPly.triangles.size(), std::size_t(2));
        QCOMPARE(fromPly.colors.size(), std::size_t(4));
        QCOMPARE(fromPly.colors[0][0], 1.0);
        QCOMPARE(fromPly.colors[0][2], 128.0 / 255.0);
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
