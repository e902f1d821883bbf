// A source nobody has tuned (doc::applyBareSourceLook, what Add > Source and the canvas's ball and
// box tools make) renders as soft smoke in the scene's additive blending: frame 1 through the CPU
// renderer stays well below white inside the region, for small and large balls, disks and boxes.
#include "document/bare_source.h"
#include "document/scene_builder.h"
#include "render/particle_view.h"
#include "render/splat_renderer.h"
#include "sim/world.h"

#include <QTest>
#include <cmath>

using namespace ks;

class TestBareSource : public QObject
{
    Q_OBJECT

private slots:
    void staysBelowWhite_data()
    {
        QTest::addColumn<int>("shape");
        QTest::addColumn<double>("size");
        QTest::newRow("small ball") << int(sim::SourceShape::Ball) << 0.15;
        QTest::newRow("ball") << int(sim::SourceShape::Ball) << 0.4;
        QTest::newRow("big ball") << int(sim::SourceShape::Ball) << 0.9;
        QTest::newRow("disk") << int(sim::SourceShape::Disk) << 0.4;
        QTest::newRow("box") << int(sim::SourceShape::Rectangle) << 0.4;
    }

    void staysBelowWhite()
    {
        QFETCH(int, shape);
        QFETCH(double, size);
        doc::Scene scene;
        doc::Source s;
        s.def.id = 1;
        s.def.name = "bare";
        s.def.shape = static_cast<sim::SourceShape>(shape);
        s.def.radius = size;
        s.def.halfExtents = sim::Vec3(size, 0.6 * size, 0.0);
        doc::applyBareSourceLook(s);
        QCOMPARE(s.def.count, doc::kBareSourceCount);
        QCOMPARE(s.def.color.w(), doc::kBareSourceOpacity);
        scene.sources.push_back(s);

        sim::World world(doc::toSceneDef(scene, QDir::current()), {2});
        world.advanceTo(scene.settings.substeps); // frame 1
        render::SplatRenderer renderer(doc::renderSettingsOf(scene.settings));
        const render::Camera camera = doc::cameraOf(scene.settings);
        QVERIFY(!renderer.render(render::ParticleView::fromBuffer(world.particles()), camera).isNull());
        const std::vector<float> linear = renderer.linearFrame();
        // The inner 80% of the region seen from the front.
        const double ppu = camera.pixelsPerUnit();
        const bool round = s.def.shape != sim::SourceShape::Rectangle;
        double sum = 0.0;
        std::size_t inside = 0, white = 0;
        for (int y = 0; y < camera.height; ++y)
            for (int x = 0; x < camera.width; ++x) {
                const double dx = (x + 0.5 - camera.toPixelX(0.0)) / ppu;
                const double dy = (camera.toPixelY(0.0) - (y + 0.5)) / ppu;
                const bool in = round ? std::hypot(dx, dy) < 0.8 * size
                                      : std::abs(dx) < 0.8 * size && std::abs(dy) < 0.8 * 0.6 * size;
                if (!in)
                    continue;
                const float* px = &linear[(static_cast<std::size_t>(y) * camera.width + x) * 4];
                sum += (px[0] + px[1] + px[2]) / 3.0;
                ++inside;
                white += std::min({px[0], px[1], px[2]}) >= 1.0f ? 1 : 0;
            }
        QVERIFY(inside > 100);
        const double mean = sum / static_cast<double>(inside);
        const double whiteShare = static_cast<double>(white) / static_cast<double>(inside);
        qInfo("size %.2f: particle size %.4f, mean %.3f, %.4f at white", size, s.def.size, mean, whiteShare);
        QVERIFY2(mean < 0.6 && mean > 0.1, qPrintable(QString::number(mean)));
        QVERIFY2(whiteShare < 0.01, qPrintable(QString::number(whiteShare)));
    }

    void aFilledShapeGetsItsAreasLook()
    {
        doc::Source s;
        s.def.shape = sim::SourceShape::Points;
        s.fromShape = 1;
        doc::applyBareSourceLook(s, 1.5);
        // Four spacings of 6,000 particles over 1.5 square units.
        QVERIFY(std::abs(s.def.size - 4.0 * std::sqrt(1.5 / 6000.0)) < 1e-12);
        doc::applyBareSourceLook(s); // unknown: one square unit
        QVERIFY(std::abs(s.def.size - 4.0 * std::sqrt(1.0 / 6000.0)) < 1e-12);
    }
};

QTEST_GUILESS_MAIN(TestBareSource)
#include "test_bare_source.moc"
