// From document to engine: the examples and quick scenes build SceneDefs World accepts, assets
// resolve relative to the document, errors carry document paths, and the formed frame shows the
// target (upright).

#include "document/document_error.h"
#include "document/examples.h"
#include "document/quick_scene.h"
#include "document/scene_builder.h"
#include "document/scene_reader.h"
#include "document/scene_writer.h"
#include "geometry/assignment.h"
#include "geometry/morph.h"
#include "geometry/sampling.h"
#include "render/particle_view.h"
#include "render/splat_renderer.h"
#include "sim/world.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>

using namespace ks;
using namespace ks::doc;

namespace {

QString sourceDir()
{
    return qEnvironmentVariable("KEYSWARM_SOURCE_DIR");
}

QString buildError(const Scene& scene, const QDir& dir)
{
    try {
        toSceneDef(scene, dir);
    } catch (const DocumentError& e) {
        return QString::fromStdString(e.what());
    }
    return {};
}

/// Fraction of the keyframe's particles that lie inside `shape` (scene units).
double fractionInside(const sim::World& world, const geometry::Shape& shape)
{
    const geometry::ShapeSampler sampler(shape);
    const auto& p = world.particles();
    std::size_t inside = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
        inside += sampler.contains({p.x()[i], p.y()[i]}) ? 1 : 0;
    return p.size() == 0 ? 0.0 : static_cast<double>(inside) / static_cast<double>(p.size());
}

/// Writes the frame as PNG when KEYSWARM_DOC_FRAMES names a folder (for looking at the look).
void maybeRender(const Scene& scene, const sim::World& world, const QString& name)
{
    const QString dir = qEnvironmentVariable("KEYSWARM_DOC_FRAMES");
    if (dir.isEmpty())
        return;
    render::SplatRenderer renderer(renderSettingsOf(scene.settings));
    const QImage image = renderer.render(render::ParticleView::fromBuffer(world.particles()), cameraOf(scene.settings));
    image.save(QDir(dir).filePath(name + ".png"));
}

} // namespace

class TestSceneBuilder : public QObject
{
    Q_OBJECT

private slots:
    void examplesBuild_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<int>("particles");
        QTest::newRow("howdy") << "howdy" << 12000;
        QTest::newRow("letter-s") << "letter-s" << 6000;
        QTest::newRow("image-morph") << "image-morph" << 2000;
        QTest::newRow("morph-square-triangle") << "morph-square-triangle" << 8000;
        QTest::newRow("obstacles") << "obstacles" << 5000;
    }

    void examplesBuild()
    {
        QFETCH(QString, name);
        QFETCH(int, particles);
        const Scene scene = exampleScene(name);
        const sim::SceneDef def = toSceneDef(scene, exampleDir());
        sim::World::validate(def);
        sim::World world(def);
        world.advanceTo(def.grid.frameToStep(1));
        QCOMPARE(static_cast<int>(world.particles().size()), particles);

        // The same document from its folder on disk builds the same SceneDef's particles.
        const QString onDisk = sourceDir() + "/resources/examples";
        const sim::SceneDef fromDisk = toSceneDef(SceneReader::readFile(onDisk + "/" + name + ".keyswarm"), QDir(onDisk));
        QCOMPARE(fromDisk.keyframes.size(), def.keyframes.size());
    }

    void textExamplesFormTheirShape_data()
    {
        QTest::addColumn<QString>("name");
        QTest::newRow("howdy") << "howdy";
        QTest::newRow("letter-s") << "letter-s";
    }

    void textExamplesFormTheirShape()
    {
        QFETCH(QString, name);
        const Scene scene = exampleScene(name);
        const sim::SceneDef def = toSceneDef(scene, exampleDir());
        const sim::KeyframeDef& form = def.keyframes.front();
        sim::World world(def, {2});
        world.advanceTo(form.activation);
        maybeRender(scene, world, name + "-activation");
        world.advanceTo((form.activation + form.arrival) / 2);
        maybeRender(scene, world, name + "-middle");
        world.advanceTo(form.arrival);
        maybeRender(scene, world, name + "-formed");
        QVERIFY2(fractionInside(world, form.target.shape) > 0.999, "the formed frame shows the shape");
        world.advanceTo(form.arrival + form.hold.duration);
        maybeRender(scene, world, name + "-held");
        QVERIFY(fractionInside(world, form.target.shape) > 0.95);
        world.advanceTo(def.grid.frameToStep(scene.settings.durationFrames - 1));
        maybeRender(scene, world, name + "-released");
        QVERIFY2(fractionInside(world, form.target.shape) < 0.8, "released smoke drifts off the shape");
    }

    void issue6ExamplesCarryTheirFields()
    {
        const Scene morph = exampleScene("morph-square-triangle");
        const sim::SceneDef m = toSceneDef(morph, exampleDir());
        QCOMPARE(m.keyframes.size(), std::size_t(1));
        const sim::KeyframeDef& k = m.keyframes[0];
        QVERIFY(k.plausibility.enabled);
        QCOMPARE(k.plausibility.k, 500.0);
        QVERIFY(k.target.morphSource.has_value());
        // The source fills the morph source: the square the particles start in.
        const geometry::Bounds sq = geometry::bounds(*k.target.morphSource);
        QCOMPARE(sq.min, geometry::Point(-1.45, -0.55));
        QCOMPARE(sq.max, geometry::Point(-0.35, 0.55));
        const geometry::ShapeSampler square(*k.target.morphSource);
        QCOMPARE(m.sources[0].points.size(), std::size_t(8000));
        for (const auto& p : m.sources[0].points)
            QVERIFY(square.contains({p.x(), p.y()}));
        QVERIFY(m.obstacles.empty());

        const Scene obstacles = exampleScene("obstacles");
        const sim::SceneDef o = toSceneDef(obstacles, exampleDir());
        QCOMPARE(o.obstacles.size(), std::size_t(2));
        QCOMPARE(o.obstacles[0].kind, sim::ObstacleKind::Circle);
        QCOMPARE(o.obstacles[1].kind, sim::ObstacleKind::Polygon);
        QCOMPARE(o.obstacles[1].shape.parts.size(), std::size_t(1));
        QVERIFY(o.keyframes[0].plausibility.enabled);
        QVERIFY(o.keyframes[0].plausibility.viability);
        // The word forms beyond the obstacles: its bounds start right of both.
        const double wordLeft = geometry::bounds(o.keyframes[0].target.shape).min.x();
        QVERIFY(wordLeft > o.obstacles[0].center.x() + o.obstacles[0].radius);
        QVERIFY(wordLeft > geometry::bounds(o.obstacles[1].shape).max.x());
    }

    void morphExampleStaysNearB()
    {
        // Issue 6: in the morph example, at sampled times >= 95% of the keyframed particles lie
        // inside B(t) or within 5% of the target's size of it; without plausibility fewer do.
        const Scene scene = exampleScene("morph-square-triangle");
        sim::SceneDef def = toSceneDef(scene, exampleDir());
        const sim::KeyframeDef& k = def.keyframes[0];
        const geometry::Morph morph(*k.target.morphSource, k.target.shape, k.target.morph);
        const geometry::Bounds tb = geometry::bounds(k.target.shape);
        const double band = 0.05 * (tb.max - tb.min).norm();
        auto worstNear = [&](const sim::SceneDef& d) {
            sim::World w(d, {2});
            double worst = 1.0;
            for (const double u : {0.25, 0.5, 0.75}) {
                const auto step = k.activation + static_cast<std::int64_t>(u * static_cast<double>(k.arrival - k.activation));
                w.advanceTo(step);
                const double t = static_cast<double>(step - k.activation) / static_cast<double>(k.arrival - k.activation);
                const geometry::ShapeSampler b(morph.at(t));
                const auto* targets = w.keyframeTargets(k.id);
                std::size_t near = 0;
                for (const std::uint32_t i : targets->particles) {
                    const geometry::Point q(w.particles().x()[i], w.particles().y()[i]);
                    near += b.contains(q) || b.distanceToBoundary(q) <= band ? 1 : 0;
                }
                worst = std::min(worst, static_cast<double>(near) / static_cast<double>(targets->particles.size()));
                if (u == 0.5)
                    maybeRender(scene, w, d.keyframes[0].plausibility.enabled ? "morph-on-half" : "morph-off-half");
            }
            return worst;
        };
        const double on = worstNear(def);
        def.keyframes[0].plausibility.enabled = false;
        const double off = worstNear(def);
        qInfo("morph example near B(t) (worst of t = 1/4, 1/2, 3/4): %.1f%% with plausibility, %.1f%% without",
              100.0 * on, 100.0 * off);
        QVERIFY(on >= 0.95);
        QVERIFY(on > off);
    }

    void obstaclesExampleAvoidsTheObstacles()
    {
        // Issue 6: with plausibility and hc on, no keyframed particle of the obstacles example ends
        // a step inside an obstacle; with plausibility off some do.
        const Scene scene = exampleScene("obstacles");
        sim::SceneDef def = toSceneDef(scene, exampleDir());
        const sim::KeyframeDef& k = def.keyframes[0];
        auto entries = [&](const sim::SceneDef& d) {
            sim::World w(d, {2});
            w.advanceTo((k.activation + k.arrival) / 2);
            maybeRender(scene, w, d.keyframes[0].plausibility.enabled ? "obstacles-on-half" : "obstacles-off-half");
            w.advanceTo(k.arrival);
            return w.keyframeDiagnostics(k.id)->obstacleEntries;
        };
        const std::uint64_t on = entries(def);
        def.keyframes[0].plausibility.enabled = false;
        const std::uint64_t off = entries(def);
        qInfo("obstacles example: %llu obstacle entries of keyframed particles with plausibility, %llu without",
              static_cast<unsigned long long>(on), static_cast<unsigned long long>(off));
        QCOMPARE(on, std::uint64_t(0));
        QVERIFY(off > 0);
    }

    void issue6ExamplesForm_data()
    {
        QTest::addColumn<QString>("name");
        QTest::newRow("morph-square-triangle") << "morph-square-triangle";
        QTest::newRow("obstacles") << "obstacles";
    }

    void issue6ExamplesForm()
    {
        // Plausibility chooses paths; the arrival stays exact (paper §6), so the formed frame
        // shows the target whatever the engine's candidates did.
        QFETCH(QString, name);
        const Scene scene = exampleScene(name);
        const sim::SceneDef def = toSceneDef(scene, exampleDir());
        const sim::KeyframeDef& form = def.keyframes.front();
        sim::World world(def, {2});
        world.advanceTo((form.activation + form.arrival) / 2);
        maybeRender(scene, world, name + "-middle");
        world.advanceTo(form.arrival);
        maybeRender(scene, world, name + "-formed");
        // Only the keyframe's particles (the obstacles example leaves some smoke free).
        const geometry::ShapeSampler target(form.target.shape);
        const auto* driven = world.keyframeTargets(form.id);
        QVERIFY(driven && !driven->particles.empty());
        std::size_t inside = 0;
        for (const std::uint32_t i : driven->particles)
            inside += target.contains({world.particles().x()[i], world.particles().y()[i]}) ? 1 : 0;
        QVERIFY2(static_cast<double>(inside) > 0.999 * static_cast<double>(driven->particles.size()),
                 "the formed frame shows the target");
    }

    void howdyEveryParticleArrivesInsideByLeastTravel()
    {
        // Issue 3 on the real default scene: 12,000 smoke particles, turbulence, random r_i.
        const sim::SceneDef def = toSceneDef(exampleScene(QStringLiteral("howdy")), exampleDir());
        const sim::KeyframeDef& form = def.keyframes.front();
        QCOMPARE(form.target.assignment, geometry::AssignmentMethod::LeastTravel);
        sim::World world(def, {2});
        world.advanceTo(form.activation);
        const sim::ParticleBuffer atActivation = world.particles();
        world.step();
        const sim::KeyframeTargets* t = world.keyframeTargets(form.id);
        QVERIFY(t && t->particles.size() == 12000);

        // Least travel against the paper's random pairing of the same particles and points.
        std::vector<geometry::Point> from, to;
        double leastTravel = 0.0;
        for (std::size_t k = 0; k < t->particles.size(); ++k) {
            const std::uint32_t i = t->particles[k];
            from.emplace_back(atActivation.x()[i], atActivation.y()[i]);
            to.emplace_back(t->tx[k], t->ty[k]);
            leastTravel += (from.back() - to.back()).norm();
        }
        const auto random = geometry::assign(from, to, geometry::AssignmentMethod::Random, 7);
        double randomTravel = 0.0;
        for (std::size_t k = 0; k < from.size(); ++k)
            randomTravel += (from[k] - to[random[k]]).norm();
        qInfo("howdy travel: least %.1f, random %.1f (%.1f%% less)", leastTravel, randomTravel,
              100.0 * (1.0 - leastTravel / randomTravel));
        QVERIFY(leastTravel < 0.7 * randomTravel);

        // At arrival every keyframed particle is on its destination and inside the letters.
        world.advanceTo(form.arrival);
        const geometry::ShapeSampler letters(form.target.shape);
        const double size = (geometry::bounds(form.target.shape).max - geometry::bounds(form.target.shape).min).norm();
        const auto& p = world.particles();
        for (std::size_t k = 0; k < t->particles.size(); ++k) {
            const std::uint32_t i = t->particles[k];
            const geometry::Point at(p.x()[i], p.y()[i]);
            QVERIFY2((at - to[k]).norm() <= 1e-5 * size, qPrintable(QStringLiteral("particle %1 missed").arg(i)));
            QVERIFY2(letters.contains(at) || letters.distanceToBoundary(at) <= 1e-5 * size,
                     qPrintable(QStringLiteral("particle %1 outside the letters").arg(i)));
        }
    }

    void howdyPlausibilitySmoothsThePathsAndStillArrives()
    {
        // Issue 6 on the real default scene: the form keyframe with the default PlausibilityDef
        // against the file as it is. Every keyframed particle still lands on its destination, and
        // the 99th percentile of per-step |dv| / |v| drops by at least 30%.
        const sim::SceneDef off = toSceneDef(exampleScene(QStringLiteral("howdy")), exampleDir());
        sim::SceneDef on = off;
        on.keyframes.front().plausibility.enabled = true;
        const sim::KeyframeDef& form = on.keyframes.front();
        double p99[2] = {0.0, 0.0};
        for (int pass = 0; pass < 2; ++pass) {
            sim::World world(pass == 0 ? off : on, {2});
            world.advanceTo(form.arrival);
            const sim::KeyframeTargets* t = world.keyframeTargets(form.id);
            const sim::KeyframeDiagnostics* d = world.keyframeDiagnostics(form.id);
            QVERIFY(t && d && t->particles.size() == 12000);
            QVERIFY(d->velocitySamples > 1000000);
            QCOMPARE(d->evaluations > 0, pass == 1);
            p99[pass] = d->velocityChangeP99;
            const double size = (geometry::bounds(form.target.shape).max - geometry::bounds(form.target.shape).min).norm();
            const auto& p = world.particles();
            for (std::size_t k = 0; k < t->particles.size(); ++k) {
                const std::uint32_t i = t->particles[k];
                const double miss = std::hypot(p.x()[i] - t->tx[k], p.y()[i] - t->ty[k]);
                QVERIFY2(miss <= 1e-5 * size, qPrintable(QStringLiteral("particle %1 missed by %2").arg(i).arg(miss)));
            }
        }
        qInfo("howdy p99 |dv|/|v|: %.4f without plausibility, %.4f with (%.0f%% lower)", p99[0], p99[1],
              100.0 * (1.0 - p99[1] / p99[0]));
        QVERIFY(p99[1] <= 0.7 * p99[0]);
    }

    void imageMorphReformsInColour()
    {
        const Scene scene = exampleScene("image-morph");
        const sim::SceneDef def = toSceneDef(scene, exampleDir());
        sim::World world(def, {2});
        const ResolvedShape image = resolveShape(scene, 0, exampleDir());
        QCOMPARE(image.pixels.size(), std::size_t(2000));
        // The snapshot keyframe reforms the particles where they were at frame 0.
        maybeRender(scene, world, "image-morph-start");
        QCOMPARE(world.particles().size(), std::size_t(2000));
        const auto& start = world.particles();
        const std::vector<float> x0(start.x().begin(), start.x().end()), y0(start.y().begin(), start.y().end());
        world.advanceTo(def.grid.frameToStep(70));
        maybeRender(scene, world, "image-morph-dissolved");
        double moved = 0;
        for (std::size_t i = 0; i < x0.size(); ++i)
            moved += std::hypot(world.particles().x()[i] - x0[i], world.particles().y()[i] - y0[i]);
        QVERIFY2(moved / static_cast<double>(x0.size()) > 0.2, "the image dissolves");
        const sim::KeyframeDef& reform = def.keyframes[1];
        world.advanceTo(reform.arrival);
        maybeRender(scene, world, "image-morph-reformed");
        double err = 0, colourErr = 0;
        const auto& p = world.particles();
        for (std::size_t i = 0; i < p.size(); ++i) {
            err = std::max(err, std::hypot(double(p.x()[i] - x0[i]), double(p.y()[i] - y0[i])));
            colourErr = std::max(colourErr, std::abs(double(p.r()[i]) - image.colours[i][0]));
        }
        QVERIFY2(err < 1e-3, qPrintable(QString("reformed to %1").arg(err)));
        QVERIFY2(colourErr < 0.02, qPrintable(QString("colour off by %1").arg(colourErr)));
    }

    void missingAssetNamesFileAndPath()
    {
        Scene scene = exampleScene("image-morph");
        scene.shapes[0].asset.file = "nope.png";
        QCOMPARE(buildError(scene, exampleDir()),
                 QStringLiteral("shapes[0].image.file: nope.png: no such file (looked for :/examples/nope.png)"));
    }

    void importErrorsGetTheShapePath()
    {
        Scene scene = quickScene({.svgFile = sourceDir() + "/tests/data/broken.svg"});
        const QString err = buildError(scene, QDir());
        QVERIFY2(err.startsWith("shapes[0].svg: "), qPrintable(err));
        QVERIFY2(err.contains("broken.svg") && err.contains("broken XML"), qPrintable(err));

        scene = quickScene({.text = "Hi", .fontFamily = "No Such Font Family"});
        QVERIFY2(buildError(scene, QDir()).startsWith("shapes[0].text: "), qPrintable(buildError(scene, QDir())));
    }

    void engineErrorsMapToDocumentPaths()
    {
        Scene scene = exampleScene("howdy");
        scene.keyframes[0].hold.stiffness = 1e6;
        QVERIFY2(buildError(scene, exampleDir()).startsWith("keyframes[0].hold.stiffness: is too stiff"),
                 qPrintable(buildError(scene, exampleDir())));
        scene = exampleScene("howdy");
        scene.forces[1].def.linear = 1e5;
        QVERIFY2(buildError(scene, exampleDir()).startsWith("forces[1].linear: is too strong"),
                 qPrintable(buildError(scene, exampleDir())));
    }

    void obstaclesPlausibilityAndMorphReachTheSceneDef()
    {
        Scene scene = exampleScene("howdy");
        const std::uint32_t tri = scene.nextId();
        Shape triangle;
        triangle.id = tri;
        triangle.origin = ShapeOrigin::Drawn;
        geometry::PolygonWithHoles part;
        part.outer.points = {{0, 0}, {1, 0}, {0.5, 1}};
        triangle.paths = geometry::pathsFrom(geometry::Shape{{part}});
        triangle.placement.scale = 0.5;
        triangle.placement.offsetX = 2.0;
        triangle.placement.offsetY = -1.0;
        scene.shapes.push_back(triangle);

        Obstacle circle;
        circle.def.id = tri + 1;
        circle.def.name = "rock";
        circle.def.kind = sim::ObstacleKind::Circle;
        circle.def.center = sim::Vec3(0.25, -0.5, 0.0);
        circle.def.radius = 0.2;
        circle.def.restitution = 0.7;
        circle.def.friction = 0.05;
        scene.obstacles.push_back(circle);
        Obstacle wall;
        wall.def.id = tri + 2;
        wall.def.kind = sim::ObstacleKind::Polygon;
        wall.fromShape = tri;
        scene.obstacles.push_back(wall);

        Keyframe& k = scene.keyframes[0];
        QCOMPARE(k.target.kind, TargetKind::Shape);
        k.target.morphFrom = tri;
        k.target.morph.samples = 64;
        k.target.morph.bendWeight = 2.0;
        k.plausibility.enabled = true;
        k.plausibility.window = 12;
        k.plausibility.maxAttempts = 6;
        k.plausibility.k = 10.0;
        k.plausibility.detour = 0.1;

        const sim::SceneDef def = toSceneDef(scene, exampleDir());
        QCOMPARE(def.obstacles.size(), std::size_t(2));
        const sim::ObstacleDef& c = def.obstacles[0];
        QCOMPARE(c.id, tri + 1);
        QCOMPARE(c.name, std::string("rock"));
        QCOMPARE(c.kind, sim::ObstacleKind::Circle);
        QCOMPARE(c.center, sim::Vec3(0.25, -0.5, 0.0));
        QCOMPARE(c.radius, 0.2);
        QCOMPARE(c.restitution, 0.7);
        QCOMPARE(c.friction, 0.05);
        QVERIFY(c.shape.parts.empty());
        // The polygon obstacle is the placed triangle: scaled by 0.5, moved by (2, -1).
        const geometry::Bounds b = geometry::bounds(def.obstacles[1].shape);
        QCOMPARE(def.obstacles[1].kind, sim::ObstacleKind::Polygon);
        QCOMPARE(b.min, geometry::Point(2.0, -1.0));
        QCOMPARE(b.max, geometry::Point(2.5, -0.5));

        const sim::KeyframeDef& kd = def.keyframes[0];
        QVERIFY(kd.plausibility.enabled);
        QCOMPARE(kd.plausibility.window, std::int64_t(12)); // steps, unconverted
        QCOMPARE(kd.plausibility.maxAttempts, 6);
        QCOMPARE(kd.plausibility.detour, 0.1);
        QVERIFY(kd.target.morphSource.has_value());
        QCOMPARE(geometry::bounds(*kd.target.morphSource).min, geometry::Point(2.0, -1.0));
        QCOMPARE(geometry::bounds(*kd.target.morphSource).max, geometry::Point(2.5, -0.5));
        QCOMPARE(kd.target.morph.samples, 64);
        QCOMPARE(kd.target.morph.bendWeight, 2.0);
        // Without morphFrom there is no morph source; plausibility stays off by default.
        QVERIFY(!toSceneDef(exampleScene("howdy"), exampleDir()).keyframes[0].target.morphSource);
        QVERIFY(!toSceneDef(exampleScene("howdy"), exampleDir()).keyframes[0].plausibility.enabled);
        QVERIFY(toSceneDef(exampleScene("howdy"), exampleDir()).obstacles.empty());

        // A dangling reference built directly (not read) names the document's path.
        scene.obstacles[1].fromShape = 999;
        QCOMPARE(buildError(scene, exampleDir()), QStringLiteral("obstacles[1].fromShape: names no shape (999)"));
        scene.obstacles[1].fromShape = tri;
        scene.keyframes[0].target.morphFrom = 998;
        QCOMPARE(buildError(scene, exampleDir()), QStringLiteral("keyframes[0].target.morphFrom: names no shape (998)"));
    }

    void embeddedAssetsNeedNoFile()
    {
        Scene scene = exampleScene("image-morph");
        QFile png(":/examples/image-morph.png");
        QVERIFY(png.open(QIODevice::ReadOnly));
        scene.shapes[0].asset = Asset{{}, png.readAll()};
        const Scene reread = SceneReader::read(SceneWriter::write(scene));
        QVERIFY(reread == scene);
        QCOMPARE(toSceneDef(reread, QDir("/nonexistent")).sources[0].points.size(), std::size_t(2000));
    }

    void quickSceneIsUprightAndFitted()
    {
        // "T": the bar is at the top, so the upper half holds more area; a mirrored y would flip it.
        const Scene scene = quickScene({.text = "T", .particles = 3000});
        const sim::SceneDef def = toSceneDef(scene, QDir());
        const geometry::Shape& t = def.keyframes[0].target.shape;
        const geometry::Bounds b = geometry::bounds(t);
        const double halfWidth = 0.5 * scene.settings.viewHeight * scene.settings.width / scene.settings.height;
        QVERIFY(b.min.x() > -halfWidth && b.max.x() < halfWidth);
        QVERIFY(b.min.y() > -1.0 && b.max.y() < 1.0);
        const geometry::ShapeSampler sampler(t);
        const auto pts = sampler.sample(4000, geometry::SamplingMethod::UniformRandom, 1);
        const double midY = 0.5 * (b.min.y() + b.max.y());
        const auto upper = std::count_if(pts.begin(), pts.end(), [&](const auto& p) { return p.y() > midY; });
        QVERIFY2(upper > 2400, qPrintable(QString::number(upper)));
    }

    void quickSceneTargets()
    {
        const QString svg = sourceDir() + "/tests/data/groups_evenodd.svg";
        const Scene s = quickScene({.svgFile = svg, .particles = 2000});
        QCOMPARE(toSceneDef(s, QDir()).sources[0].count, std::uint64_t(2000));
        const Scene i = quickScene({.imageFile = sourceDir() + "/resources/examples/image-morph.png", .particles = 1500});
        const sim::SceneDef idef = toSceneDef(i, QDir());
        QCOMPARE(idef.keyframes[0].target.points.size(), std::size_t(1500));
        QCOMPARE(idef.keyframes[0].target.colors.size(), std::size_t(1500));
        QVERIFY_THROWS_EXCEPTION(DocumentError, quickScene({}));
        QVERIFY_THROWS_EXCEPTION(DocumentError, quickScene({.text = "a", .svgFile = "b.svg"}));
        QVERIFY_THROWS_EXCEPTION(DocumentError, quickScene({.text = "a", .particles = 0}));
        // A quick scene is a normal document: it saves and loads.
        QVERIFY(SceneReader::read(SceneWriter::write(s)) == s);
    }

    void svgMinOpacityLeavesOutAShadow()
    {
        // An opaque square and a 20 % shadow to its right: the target spans both (twice as wide as
        // high) by default, only the square once shapes[0].svg.minOpacity is 0.5; saved and loaded.
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString svg = dir.filePath("shadow.svg");
        {
            QFile f(svg);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 100 100\">"
                    "<rect x=\"10\" y=\"10\" width=\"40\" height=\"40\"/>"
                    "<rect x=\"50\" y=\"10\" width=\"40\" height=\"40\" fill-opacity=\"0.2\"/></svg>");
        }
        Scene s = quickScene({.svgFile = svg, .particles = 2000});
        auto aspect = [](const Scene& scene) {
            const geometry::Shape shape = toSceneDef(scene, QDir()).keyframes[0].target.shape;
            double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
            for (const auto& part : shape.parts)
                for (const auto& p : part.outer.points) {
                    x0 = std::min(x0, p.x());
                    x1 = std::max(x1, p.x());
                    y0 = std::min(y0, p.y());
                    y1 = std::max(y1, p.y());
                }
            return (x1 - x0) / (y1 - y0);
        };
        QVERIFY2(std::abs(aspect(s) - 2.0) < 0.1, qPrintable(QString::number(aspect(s))));
        s.shapes[0].svgMinOpacity = 0.5;
        QVERIFY2(std::abs(aspect(s) - 1.0) < 0.1, qPrintable(QString::number(aspect(s))));
        const Scene back = SceneReader::read(SceneWriter::write(s));
        QCOMPARE(back.shapes[0].svgMinOpacity, 0.5);
        QVERIFY(SceneWriter::write(s).contains("\"minOpacity\""));
    }
};

QTEST_MAIN(TestSceneBuilder)
#include "test_scene_builder.moc"
