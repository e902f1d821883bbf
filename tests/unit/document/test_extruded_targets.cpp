// Extruded shapes as targets, end to end: particles at arrival are measured against the solid with
// this file's own geometry (an even-odd test in the plane, |z| <= depth / 2, the distance to caps
// and walls), not with the extrusion's or the sampler's code; bad depths are refused by name.
#include "document/document_error.h"
#include "document/fields/item_fields.h"
#include "document/quick_scene.h"
#include "document/scene_builder.h"
#include "document/scene_reader.h"
#include "document/scene_writer.h"
#include "geometry/extrusion.h"
#include "sim/world.h"

#include "cgal_mesh_check.h"

#include <Eigen/Geometry>

#include <QDir>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace ks;

namespace {

constexpr double kDepth = 0.4;
constexpr double kTargetZ = 0.25;

/// A square frame: 1.2 x 1.2 with a 0.6 x 0.6 hole, centred on (0.1, 0).
geometry::Shape frameShape()
{
    geometry::PolygonWithHoles p;
    p.outer.points = {{-0.5, -0.6}, {0.7, -0.6}, {0.7, 0.6}, {-0.5, 0.6}};
    p.holes.push_back({{{-0.2, -0.3}, {-0.2, 0.3}, {0.4, 0.3}, {0.4, -0.3}}});
    return geometry::Shape{{p}};
}

/// The quick scene with the frame as a drawn shape `kDepth` deep, its form keyframe at z = kTargetZ.
doc::Scene frameScene(geometry::MeshFill fill, geometry::AssignmentMethod assignment = geometry::AssignmentMethod::LeastTravel)
{
    doc::QuickTarget target;
    target.text = QStringLiteral("x");
    target.particles = 3000;
    doc::Scene scene = doc::quickScene(target);
    doc::Shape& s = scene.shapes.front();
    s.origin = doc::ShapeOrigin::Drawn;
    s.text = {};
    s.paths = geometry::pathsFrom(frameShape());
    s.placement = {};
    s.extrusion.depth = kDepth;
    s.extrusion.fill = fill;
    for (doc::Keyframe& k : scene.keyframes)
        if (k.kind == sim::KeyframeKind::Position) {
            k.target.z = kTargetZ;
            k.target.assignment = assignment;
        }
    return scene;
}

const doc::Keyframe& form(const doc::Scene& scene)
{
    return *std::find_if(scene.keyframes.begin(), scene.keyframes.end(),
                         [](const doc::Keyframe& k) { return k.kind == sim::KeyframeKind::Position; });
}

struct Run
{
    std::vector<Eigen::Vector3d> atActivation, atArrival;
};

Run run(const doc::Scene& scene)
{
    sim::World world(doc::toSceneDef(scene, QDir::current()), sim::WorldOptions{2});
    const auto& grid = world.def().grid;
    auto positions = [&] {
        const auto& p = world.particles();
        std::vector<Eigen::Vector3d> out;
        for (std::size_t i = 0; i < p.x().size(); ++i)
            out.emplace_back(p.x()[i], p.y()[i], p.z()[i]);
        return out;
    };
    Run r;
    world.advanceTo(grid.frameToStep(static_cast<std::int64_t>(form(scene).activation)));
    r.atActivation = positions();
    world.advanceTo(grid.frameToStep(static_cast<std::int64_t>(form(scene).arrival)));
    r.atArrival = positions();
    return r;
}

std::vector<geometry::Ring> rings(const geometry::Shape& s)
{
    std::vector<geometry::Ring> out;
    for (const auto& p : s.parts) {
        out.push_back(p.outer);
        out.insert(out.end(), p.holes.begin(), p.holes.end());
    }
    return out;
}

/// Even-odd rule over every ring.
bool insideInPlane(const geometry::Shape& s, double x, double y)
{
    bool in = false;
    for (const auto& ring : rings(s))
        for (std::size_t i = 0, n = ring.points.size(); i < n; ++i) {
            const auto& a = ring.points[i];
            const auto& b = ring.points[(i + 1) % n];
            if ((a.y() > y) != (b.y() > y) && x < a.x() + (y - a.y()) / (b.y() - a.y()) * (b.x() - a.x()))
                in = !in;
        }
    return in;
}

double distanceToBoundaryInPlane(const geometry::Shape& s, double x, double y)
{
    double best = std::numeric_limits<double>::infinity();
    const geometry::Point q(x, y);
    for (const auto& ring : rings(s))
        for (std::size_t i = 0, n = ring.points.size(); i < n; ++i) {
            const geometry::Point a = ring.points[i], ab = ring.points[(i + 1) % n] - a;
            const double t = std::clamp((q - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
            best = std::min(best, (q - a - t * ab).norm());
        }
    return best;
}

/// Distance from p to the surface of `s` swept over z in [zc - h, zc + h]: the caps and the walls.
double distanceToSolidSurface(const geometry::Shape& s, double h, double zc, const Eigen::Vector3d& p)
{
    const double dz = std::abs(p.z() - zc) - h;  // > 0 beyond the caps
    const double dWall = distanceToBoundaryInPlane(s, p.x(), p.y());
    const double toWall = dz > 0 ? std::hypot(dWall, dz) : dWall;
    const double toCap = insideInPlane(s, p.x(), p.y()) ? std::abs(dz) : std::hypot(dWall, std::max(dz, 0.0));
    return std::min(toWall, toCap);
}

double travel(const Run& r)
{
    double sum = 0.0;
    for (std::size_t i = 0; i < r.atArrival.size(); ++i)
        sum += (r.atArrival[i] - r.atActivation[i]).norm();
    return sum;
}

QString refusal(const doc::Scene& scene)
{
    try {
        doc::toSceneDef(scene, QDir::current());
    } catch (const doc::DocumentError& e) {
        return QString::fromUtf8(e.what());
    }
    return {};
}

} // namespace

class TestExtrudedTargets : public QObject
{
    Q_OBJECT

private slots:
    void theSolidIsAClosedMeshOfTheRightSize()
    {
        const geometry::Mesh m = geometry::extrude(frameShape(), kDepth);
        QVERIFY(m.closed);
        const testing::SM sm = testing::toSurfaceMesh(m);
        QVERIFY(CGAL::is_closed(sm));
        QCOMPARE(sm.number_of_faces(), m.triangles.size()); // every face went in: manifold
        double area = 0.0, volume = 0.0;
        for (const auto& t : m.triangles) {
            const auto &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
            area += 0.5 * (b - a).cross(c - a).norm();
            volume += a.dot(b.cross(c)) / 6.0;
        }
        const double planar = 1.2 * 1.2 - 0.6 * 0.6, perimeter = 4 * 1.2 + 4 * 0.6;
        QVERIFY(std::abs(volume - planar * kDepth) < 1e-9); // positive: the normals point outward
        QVERIFY(std::abs(area - (2 * planar + perimeter * kDepth)) < 1e-9);
        const auto [lo, hi] = geometry::meshBounds(m);
        QCOMPARE(lo.z(), -kDepth / 2);
        QCOMPARE(hi.z(), kDepth / 2);
    }

    void volumeArrivalIsInsideTheSolid()
    {
        const doc::Scene scene = frameScene(geometry::MeshFill::Volume);
        const sim::SceneDef def = doc::toSceneDef(scene, QDir::current());
        const auto kf = std::find_if(def.keyframes.begin(), def.keyframes.end(),
                                     [](const sim::KeyframeDef& k) { return k.kind == sim::KeyframeKind::Position; });
        QVERIFY(kf->target.kind == sim::TargetKind::Mesh);
        const Run r = run(scene);
        QCOMPARE(r.atArrival.size(), std::size_t(3000));
        std::size_t inside = 0, layers = 0;
        for (const auto& p : r.atArrival) {
            inside += insideInPlane(frameShape(), p.x(), p.y()) && std::abs(p.z() - kTargetZ) <= kDepth / 2 + 1e-5;
            layers += std::abs(p.z() - kTargetZ) < kDepth / 4; // the middle half of the depth
        }
        QVERIFY2(inside >= r.atArrival.size() * 99 / 100, qPrintable(QString::number(inside)));
        // A volume, not a sheet: about half the particles in the middle half of the depth.
        QVERIFY2(layers > r.atArrival.size() * 2 / 5 && layers < r.atArrival.size() * 3 / 5,
                 qPrintable(QString::number(layers)));
    }

    void surfaceArrivalIsOnCapsAndWalls()
    {
        const doc::Scene scene = frameScene(geometry::MeshFill::Surface);
        const Run r = run(scene);
        const double diagonal = std::sqrt(1.2 * 1.2 * 2 + kDepth * kDepth);
        std::size_t near = 0, exact = 0, onWalls = 0;
        for (const auto& p : r.atArrival) {
            const double d = distanceToSolidSurface(frameShape(), kDepth / 2, kTargetZ, p);
            near += d <= 0.005 * diagonal;
            exact += d <= 1e-5 * diagonal; // exact arrival: on the sample, float rounding aside
            onWalls += std::abs(p.z() - kTargetZ) < kDepth / 2 - 1e-3;
        }
        QVERIFY2(near >= r.atArrival.size() * 99 / 100, qPrintable(QString::number(near)));
        QCOMPARE(exact, r.atArrival.size());
        // The walls hold perimeter * depth of the area 2 * planar + perimeter * depth (57%).
        QVERIFY2(onWalls > r.atArrival.size() / 2 && onWalls < r.atArrival.size() * 13 / 20,
                 qPrintable(QString::number(onWalls)));
    }

    void leastTravelIsShorterThanRandom()
    {
        const double least = travel(run(frameScene(geometry::MeshFill::Volume)));
        const double random = travel(run(frameScene(geometry::MeshFill::Volume, geometry::AssignmentMethod::Random)));
        qInfo("total travel in 3D: least travel %.1f, random %.1f", least, random);
        QVERIFY(least < 0.7 * random);
    }

    void flatShapesAreWhatTheyWere()
    {
        doc::Scene scene = frameScene(geometry::MeshFill::Volume);
        scene.shapes.front().extrusion = {};
        const sim::SceneDef def = doc::toSceneDef(scene, QDir::current());
        const auto kf = std::find_if(def.keyframes.begin(), def.keyframes.end(),
                                     [](const sim::KeyframeDef& k) { return k.kind == sim::KeyframeKind::Position; });
        QVERIFY(kf->target.kind == sim::TargetKind::Shape);
        const QByteArray json = doc::SceneWriter::write(scene);
        QVERIFY(!json.contains("extrusion"));
    }

    void depthAndFillRoundTrip()
    {
        const doc::Scene scene = frameScene(geometry::MeshFill::Surface);
        const QByteArray json = doc::SceneWriter::write(scene);
        QVERIFY(json.contains("\"extrusion\""));
        const doc::Scene back = doc::SceneReader::read(json);
        QCOMPARE(back.shapes.front().extrusion.depth, kDepth);
        QVERIFY(back.shapes.front().extrusion.fill == geometry::MeshFill::Surface);
    }

    void badDepthsAreRefusedByName()
    {
        doc::Scene scene = frameScene(geometry::MeshFill::Volume);
        const QString field = QStringLiteral("shapes[0].extrusion.depth");
        for (const double bad : {-1.0, std::nan("")}) {
            scene.shapes.front().extrusion.depth = bad;
            try {
                doc::checkScene(scene);
                QFAIL("a bad depth was accepted");
            } catch (const doc::DocumentError& e) {
                QVERIFY2(QString::fromUtf8(e.what()).startsWith(field), e.what());
            }
        }
        scene.shapes.front().extrusion.depth = 1000.0; // the frame is 1.2 wide
        const QString absurd = refusal(scene);
        QVERIFY2(absurd.startsWith(field) && absurd.contains(QLatin1String("100 times")), qPrintable(absurd));
    }

    void anExtrudedShapeIsNoMorphTarget()
    {
        doc::Scene scene = frameScene(geometry::MeshFill::Volume);
        doc::Shape other = scene.shapes.front();
        other.id = 77;
        other.extrusion = {};
        scene.shapes.push_back(other);
        for (doc::Keyframe& k : scene.keyframes)
            if (k.kind == sim::KeyframeKind::Position)
                k.target.morphFrom = other.id;
        const QString why = refusal(scene);
        QVERIFY2(why.contains(QLatin1String("target.morphFrom")) && why.contains(QLatin1String("extruded")), qPrintable(why));
    }
};

QTEST_GUILESS_MAIN(TestExtrudedTargets)
#include "test_extruded_targets.moc"
