// The File > New templates are real documents: each passes the checks reading a file makes, builds
// an engine scene, survives a save and reload unchanged, and the text template forms its word.

#include "document/document_error.h"
#include "document/fields/item_fields.h"
#include "document/scene_builder.h"
#include "document/scene_reader.h"
#include "document/scene_writer.h"
#include "document/templates.h"
#include "geometry/sampling.h"
#include "render/particle_view.h"
#include "render/splat_renderer.h"
#include "sim/world.h"

#include <QTest>

using namespace ks;
using namespace ks::doc;

Q_DECLARE_METATYPE(ks::doc::TemplateKind)

namespace {

/// With KEYSWARM_DOC_FRAMES naming a folder, writes the frame at the last keyframe's arrival (to
/// look at a template's effect).
void maybeRender(const Scene& scene, const sim::SceneDef& def, const QString& name)
{
    const QString dir = qEnvironmentVariable("KEYSWARM_DOC_FRAMES");
    if (dir.isEmpty() || def.keyframes.empty())
        return;
    sim::World world(def, {2});
    std::int64_t arrival = 0;
    for (const sim::KeyframeDef& k : def.keyframes)
        arrival = std::max(arrival, k.arrival);
    world.advanceTo(arrival);
    render::SplatRenderer renderer(renderSettingsOf(scene.settings));
    renderer.render(render::ParticleView::fromBuffer(world.particles()), cameraOf(scene.settings))
        .save(QDir(dir).filePath(name + QStringLiteral(".png")));
}

} // namespace

class TestTemplates : public QObject
{
    Q_OBJECT

private slots:
    void everyTemplateIsAValidDocument_data()
    {
        QTest::addColumn<TemplateKind>("kind");
        for (const TemplateInfo& t : templates())
            QTest::newRow(qPrintable(t.title)) << t.kind;
    }

    void everyTemplateIsAValidDocument()
    {
        QFETCH(TemplateKind, kind);
        TemplateOptions options;
        options.particles = 800;
        const Scene scene = makeTemplate(kind, options);
        checkScene(scene);
        const sim::SceneDef def = toSceneDef(scene, QDir::current());
        sim::World::validate(def);
        QCOMPARE(SceneReader::read(SceneWriter::write(scene)), scene);
        maybeRender(scene, def, QTest::currentDataTag());
        if (kind != TemplateKind::Empty) {
            QVERIFY(!scene.sources.empty());
            QVERIFY(!scene.forces.empty());
            QVERIFY(!scene.keyframes.empty());
        }
    }

    void theGalleryStartsWithTheTextTemplateAndEndsEmpty()
    {
        const std::vector<TemplateInfo> all = templates();
        QCOMPARE(all.size(), std::size_t(6));
        QCOMPARE(all.front().kind, TemplateKind::SmokeFormsText);
        QVERIFY(all.front().asksForText);
        QCOMPARE(all.back().kind, TemplateKind::Empty);
        QCOMPARE(makeTemplate(TemplateKind::Empty), Scene{});
    }

    void theTextTemplateAsksForText()
    {
        TemplateOptions options;
        options.text = QStringLiteral("  ");
        QVERIFY_THROWS_EXCEPTION(DocumentError, smokeFormsText(options));
        options.text = QStringLiteral("Hi");
        options.particles = 0;
        QVERIFY_THROWS_EXCEPTION(DocumentError, smokeFormsText(options));
    }

    void smokeAndSandAreLitVolumetrically()
    {
        // Issue 24: the first thing a new user sees is lit smoke; sand gets hard shadows.
        TemplateOptions options;
        options.particles = 400;
        const Scene smoke = smokeFormsText(options);
        QCOMPARE(smoke.settings.shading, render::Shading::Volumetric);
        QCOMPARE(smoke.settings.lights.size(), std::size_t(1));
        const Scene sand = makeTemplate(TemplateKind::SandPoursIntoShape, options);
        QCOMPARE(sand.settings.shading, render::Shading::Volumetric);
        QCOMPARE(sand.settings.lights.size(), std::size_t(1));
        QVERIFY(sand.settings.absorption > smoke.settings.absorption);
    }

    void theTextTemplateFormsItsWordInColour()
    {
        TemplateOptions options;
        options.text = QStringLiteral("Fog");
        options.particles = 400;
        const Scene scene = smokeFormsText(options);
        QCOMPARE(scene.shapes.front().text.text, QStringLiteral("Fog"));
        const std::size_t buoyancy =
            std::count_if(scene.forces.begin(), scene.forces.end(),
                          [](const Force& f) { return f.def.kind == sim::ForceKind::Buoyancy; });
        QCOMPARE(buoyancy, std::size_t(1));
        QVERIFY(std::none_of(scene.forces.begin(), scene.forces.end(),
                             [](const Force& f) { return f.def.kind == sim::ForceKind::Gravity; }));
        const Keyframe* colour = scene.findKeyframe(kTemplateColourKeyframe);
        QVERIFY(colour && colour->kind == sim::KeyframeKind::Attribute && colour->attributes.color);

        const sim::SceneDef def = toSceneDef(scene, QDir::current());
        const auto form =
            std::find_if(def.keyframes.begin(), def.keyframes.end(),
                         [](const sim::KeyframeDef& k) { return k.id == kTemplateFormKeyframe; });
        QVERIFY(form != def.keyframes.end());
        QVERIFY(form->hold.duration > 0);
        sim::World world(def, {2});
        world.advanceTo(form->arrival);
        const geometry::ShapeSampler sampler(form->target.shape);
        const sim::ParticleBuffer& p = world.particles();
        QCOMPARE(p.size(), std::size_t(400));
        std::size_t inside = 0;
        for (std::size_t i = 0; i < p.size(); ++i) {
            inside += sampler.contains({p.x()[i], p.y()[i]}) ? 1 : 0;
            QVERIFY(std::abs(p.r()[i] - (*colour->attributes.color)[0]) < 1e-4);
            QVERIFY(std::abs(p.g()[i] - (*colour->attributes.color)[1]) < 1e-4);
        }
        QCOMPARE(inside, p.size());
    }
};

QTEST_MAIN(TestTemplates)
#include "test_templates.moc"
