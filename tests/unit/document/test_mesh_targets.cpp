// Mesh targets end to end: the torus example's particles at arrival, measured against the placed
// mesh with CGAL (AABB distances, Side_of_triangle_mesh), not with the sampler's code.
#include "document/document_error.h"
#include "document/examples.h"
#include "document/scene_builder.h"
#include "sim/world.h"

#include "cgal_mesh_check.h"

#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/point_generators_3.h>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <iterator>

using namespace ks;

namespace {

using ks::testing::K;
using ks::testing::SM;
using ks::testing::Tree;
using ks::testing::toSurfaceMesh;

std::size_t meshShapeIndex(const doc::Scene& s)
{
    for (std::size_t i = 0; i < s.shapes.size(); ++i)
        if (s.shapes[i].origin == doc::ShapeOrigin::Mesh)
            return i;
    return s.shapes.size();
}

/// The particles of `scene` at the arrival of its first position keyframe.
std::vector<K::Point_3> atArrival(const doc::Scene& scene)
{
    sim::World world(doc::toSceneDef(scene, doc::exampleDir()), sim::WorldOptions{2});
    const auto form = std::find_if(scene.keyframes.begin(), scene.keyframes.end(),
                                   [](const doc::Keyframe& k) { return k.kind == sim::KeyframeKind::Position; });
    world.advanceTo(world.def().grid.frameToStep(static_cast<std::int64_t>(form->arrival)));
    const auto& p = world.particles();
    std::vector<K::Point_3> out;
    for (std::size_t i = 0; i < p.x().size(); ++i)
        out.emplace_back(p.x()[i], p.y()[i], p.z()[i]);
    return out;
}

} // namespace

class TestMeshTargets : public QObject
{
    Q_OBJECT

private slots:
    void surfaceArrivalIsOnTheMesh()
    {
        const doc::Scene scene = doc::exampleScene(QStringLiteral("torus"));
        const auto mesh = doc::resolveShape(scene, meshShapeIndex(scene), doc::exampleDir()).mesh;
        QVERIFY(mesh.has_value());
        const auto [lo, hi] = geometry::meshBounds(*mesh);
        const double diagonal = (hi - lo).norm();
        const SM sm = toSurfaceMesh(*mesh);
        Tree tree(faces(sm).first, faces(sm).second, sm);
        tree.accelerate_distance_queries();
        const auto particles = atArrival(scene);
        QVERIFY(particles.size() > 1000);
        std::size_t near = 0, exact = 0;
        for (const auto& q : particles) {
            const double d = std::sqrt(tree.squared_distance(q));
            near += d <= 0.005 * diagonal;
            exact += d <= 1e-5 * diagonal; // exact arrival: on the sample itself, float rounding aside
        }
        QVERIFY2(near >= particles.size() * 99 / 100, qPrintable(QString::number(near)));
        QCOMPARE(exact, particles.size());
    }

    void surfaceArrivalCoversTheMesh()
    {
        // Coverage: points of the mesh itself (its vertices, and CGAL's own area-uniform random
        // points on its triangles) each have a particle within kCoverRadius mean spacings, the
        // mean spacing being sqrt(area / particles): the fill leaves no bald patch.
        constexpr double kCoverRadius = 1.5;
        const doc::Scene scene = doc::exampleScene(QStringLiteral("torus"));
        const auto mesh = doc::resolveShape(scene, meshShapeIndex(scene), doc::exampleDir()).mesh;
        QVERIFY(mesh.has_value());
        const SM sm = toSurfaceMesh(*mesh);
        const auto particles = atArrival(scene);
        using Traits = CGAL::Search_traits_3<K>;
        using Search = CGAL::Orthogonal_k_neighbor_search<Traits>;
        const Search::Tree tree(particles.begin(), particles.end());
        const double spacing = std::sqrt(CGAL::Polygon_mesh_processing::area(sm) / static_cast<double>(particles.size()));

        std::vector<K::Point_3> probes;
        for (const auto v : vertices(sm))
            probes.push_back(sm.point(v));
        CGAL::Random random(16);
        CGAL::Random_points_in_triangle_mesh_3<SM> onSurface(sm, random);
        std::copy_n(onSurface, 20000, std::back_inserter(probes));
        double worst = 0.0;
        for (const K::Point_3& q : probes) {
            const Search search(tree, q, 1);
            worst = std::max(worst, std::sqrt(search.begin()->second));
        }
        qInfo("%zu mesh points: the farthest is %.3f mean spacings (%.4g u) from a particle; stated radius %.1f",
              probes.size(), worst / spacing, worst, kCoverRadius);
        QVERIFY2(worst <= kCoverRadius * spacing, qPrintable(QString::number(worst / spacing)));
    }

    void volumeArrivalIsInside()
    {
        doc::Scene scene = doc::exampleScene(QStringLiteral("torus"));
        const std::size_t i = meshShapeIndex(scene);
        scene.shapes[i].mesh.fill = geometry::MeshFill::Volume;
        const auto mesh = doc::resolveShape(scene, i, doc::exampleDir()).mesh;
        const SM sm = toSurfaceMesh(*mesh);
        const CGAL::Side_of_triangle_mesh<SM, K> side(sm);
        const auto particles = atArrival(scene);
        const auto inside = std::count_if(particles.begin(), particles.end(),
                                          [&](const K::Point_3& q) { return side(q) == CGAL::ON_BOUNDED_SIDE; });
        QVERIFY2(static_cast<std::size_t>(inside) >= particles.size() * 99 / 100, qPrintable(QString::number(inside)));
    }

    void meshColoursReachTheParticles()
    {
        const doc::Scene scene = doc::exampleScene(QStringLiteral("torus"));
        const sim::SceneDef def = doc::toSceneDef(scene, doc::exampleDir());
        const auto form = std::find_if(def.keyframes.begin(), def.keyframes.end(),
                                       [](const sim::KeyframeDef& k) { return k.kind == sim::KeyframeKind::Position; });
        QVERIFY(form->target.kind == sim::TargetKind::Mesh);
        QCOMPARE(form->target.mesh.colors.size(), form->target.mesh.vertices.size());
    }

    void aMeshIsNoPlanarArea()
    {
        doc::Scene scene = doc::exampleScene(QStringLiteral("torus"));
        doc::Obstacle o;
        o.def.id = 900;
        o.def.kind = sim::ObstacleKind::Polygon;
        o.fromShape = scene.shapes[meshShapeIndex(scene)].id;
        scene.obstacles.push_back(o);
        try {
            doc::toSceneDef(scene, doc::exampleDir());
            QFAIL("a mesh obstacle was accepted");
        } catch (const doc::DocumentError& e) {
            QVERIFY(QString::fromUtf8(e.what()).contains(QLatin1String("is a mesh")));
        }
    }
};

QTEST_GUILESS_MAIN(TestMeshTargets)
#include "test_mesh_targets.moc"
