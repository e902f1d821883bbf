// Animated fields through the document and the engine (issue 25): a keyed turbulence strength is
// what the engine applies at every step, deterministically, and documents without animations read
// and write the same bytes as before.
#include "document/animation_json.h"
#include "document/commands/animation_commands.h"
#include "document/commands/set_field_command.h"
#include "document/document.h"
#include "document/export_request.h"
#include "document/fields/settings_fields.h"
#include "render/export_job.h"
#include "document/fields/item_fields.h"
#include "document/document_error.h"
#include "document/fields/force_fields.h"
#include "document/scene_builder.h"
#include "document/scene_reader.h"
#include "document/scene_writer.h"
#include "sim/world.h"

#include <QDir>
#include <QFile>
#include <QTest>

#include <cmath>

using namespace ks;
using namespace ks::doc;

namespace {

QString sourceDir()
{
    return qEnvironmentVariable("KEYSWARM_SOURCE_DIR");
}

// 3000 particles in a ball, one turbulence force whose strength is `strength` (JSON), nothing else:
// every particle's velocity change over a step is h * strength(k) * u(x, k).
QByteArray turbulenceScene(const char* strength, const char* extraForce = "")
{
    return QByteArray(R"({"format": "keyswarm", "version": 2,
        "settings": {"durationFrames": 90, "fps": 30, "substeps": 4, "seed": 7},
        "sources": [{"id": 1, "name": "ball", "shape": "ball", "radius": 1, "count": 3000}],
        "forces": [{"id": 2, "kind": "turbulence", "name": "t", "frequency": 1.5, "strength": )")
           + strength + "}" + extraForce + "]}";
}

constexpr const char* kRamp = R"({"keys": [{"frame": 0, "value": 0}, {"frame": 60, "value": 3}]})";

sim::World worldOf(const QByteArray& json, int threads = 1)
{
    sim::WorldOptions options;
    options.threads = threads;
    try {
        return sim::World(toSceneDef(SceneReader::read(json), QDir::current()), options);
    } catch (const std::exception& e) {
        qWarning("%s", e.what()); // what the failing test refused
        throw;
    }
}

// Mean |v(k+1) - v(k)| over the particles for one step of `world`.
double meanVelocityChange(sim::World& world)
{
    const auto& p = world.particles();
    const std::vector<float> vx(p.vx().begin(), p.vx().end()), vy(p.vy().begin(), p.vy().end()), vz(p.vz().begin(), p.vz().end());
    world.step();
    double sum = 0.0;
    for (std::size_t i = 0; i < vx.size(); ++i)
        sum += std::hypot(double(p.vx()[i]) - vx[i], double(p.vy()[i]) - vy[i], double(p.vz()[i]) - vz[i]);
    return sum / static_cast<double>(vx.size());
}

QString errorOf(const QByteArray& json)
{
    try {
        toSceneDef(SceneReader::read(json), QDir::current());
    } catch (const DocumentError& e) {
        return QString::fromUtf8(e.what());
    }
    return {};
}

} // namespace

class TestAnimatedFields : public QObject
{
    Q_OBJECT

private slots:
    // Strength keyed 0 at frame 0 -> 3 at frame 60 (linear). At each frame (and at a substep inside
    // it) the animated world's step is compared with a strength-1 world restored to the same state:
    // the ratio of their mean turbulence accelerations is the strength the engine applied.
    void turbulenceStrengthFollowsTheLine()
    {
        sim::World animated = worldOf(turbulenceScene(kRamp));
        sim::World unit = worldOf(turbulenceScene("1"));
        const double substeps = 4.0;
        for (int frame = 1; frame <= 75; frame += 2) {
            for (const int sub : {0, 3}) {
                const std::int64_t k = static_cast<std::int64_t>(frame * substeps) + sub;
                animated.advanceTo(k);
                unit.restoreState(animated.saveState());
                const double a = meanVelocityChange(animated);
                const double one = meanVelocityChange(unit);
                const double t = static_cast<double>(k) / substeps; // the step's time in frames
                const double expected = std::min(3.0 * t / 60.0, 3.0);
                QVERIFY2(std::abs(a / one - expected) <= 0.02 * expected,
                         qPrintable(QStringLiteral("frame %1 step %2: %3 vs %4").arg(frame).arg(k).arg(a / one).arg(expected)));
            }
        }
    }

    void animatedScenesAreTheSameForAnyThreadCount()
    {
        // Direction and strength animated (a Bézier wind turning), beside the ramped turbulence.
        const QByteArray json = turbulenceScene(kRamp, R"(, {"id": 3, "kind": "wind", "name": "w",
            "strength": {"keys": [{"frame": 0, "value": 0.2, "interpolation": "bezier", "out": [10, 0]},
                                  {"frame": 40, "value": 1, "in": [-10, 0]}]},
            "direction": {"keys": [{"frame": 0, "value": [1, 0, 0]}, {"frame": 80, "value": [0, 1, 0]}]}})");
        std::uint64_t hash1 = 0;
        for (const int threads : {1, 2, 5}) {
            sim::World w = worldOf(json, threads);
            w.advanceTo(200);
            if (threads == 1)
                hash1 = w.stateHash();
            QCOMPARE(w.stateHash(), hash1);
        }
        // Save -> load gives the same document, the same bytes and the same simulation.
        const Scene scene = SceneReader::read(json);
        const QByteArray saved = SceneWriter::write(scene);
        const Scene loaded = SceneReader::read(saved);
        QCOMPARE(loaded, scene);
        QCOMPARE(SceneWriter::write(loaded), saved);
        QVERIFY(saved.contains("\"keys\""));
        sim::World again = worldOf(saved, 2);
        again.advanceTo(200);
        QCOMPARE(again.stateHash(), hash1);
        // Restoring a checkpoint mid-ramp continues the same way.
        sim::World first = worldOf(json);
        first.advanceTo(100);
        const sim::WorldState state = first.saveState();
        sim::World second = worldOf(json);
        second.restoreState(state);
        second.advanceTo(200);
        QCOMPARE(second.stateHash(), hash1);
        // And the animation changes the result (it is not ignored).
        sim::World plain = worldOf(turbulenceScene("1.5"));
        plain.advanceTo(200);
        QVERIFY(plain.stateHash() != hash1);
    }

    void aSingleKeyIsTheConstantValue()
    {
        sim::World keyed = worldOf(turbulenceScene(R"({"keys": [{"frame": 12, "value": 2}]})"));
        sim::World plain = worldOf(turbulenceScene("2"));
        keyed.advanceTo(40);
        plain.advanceTo(40);
        QCOMPARE(keyed.stateHash(), plain.stateHash());
    }

    void theModelHoldsTheAnimation()
    {
        const Scene scene = SceneReader::read(turbulenceScene(kRamp));
        const Force& f = scene.forces.at(0);
        QCOMPARE(f.animations.size(), std::size_t(1));
        const sim::Animation& a = f.animations.at(force_fields::strength.info.key);
        QCOMPARE(a.keys.size(), std::size_t(2));
        QCOMPARE(a.evaluate1(30), 1.5);
        QCOMPARE(f.def.strength, 0.0); // the plain value keeps the first key's
    }

    void refusalsNameTheKey()
    {
        QCOMPARE(errorOf(turbulenceScene(R"({"keys": [{"frame": 0, "value": 0}, {"frame": 60, "value": 3}, {"frame": 60, "value": 1}]})")),
                 QStringLiteral("forces[0].strength.keys[2].frame: must be after the previous key's frame (60)"));
        // A field that cannot be animated refuses an animation as it refuses any non-number.
        QVERIFY(errorOf(turbulenceScene("1", R"(, {"id": 3, "kind": "drag", "name": "d", "linear": {"keys": [{"frame": 0, "value": 1}]}})"))
                    .startsWith(QStringLiteral("forces[1].linear: must be a number")));
        // The engine's own rules hold for every key (drag strength >= 0).
        QCOMPARE(errorOf(turbulenceScene("1", R"(, {"id": 3, "kind": "drag", "name": "d", "strength": {"keys": [{"frame": 0, "value": 1}, {"frame": 9, "value": -1}]}})")),
                 QStringLiteral("forces[1].strength.keys[1].value: must be >= 0 for drag"));
        QCOMPARE(errorOf(turbulenceScene("1", R"(, {"id": 3, "kind": "attractor", "name": "a", "falloff": {"keys": [{"frame": 0, "value": 1}, {"frame": 9, "value": 0}]}})")),
                 QStringLiteral("forces[1].falloff.keys[1].value: must be in [1e-09, 1000000] (is 0)"));
    }

    // The editor's commands: key a plain field, add, move and remove keys, each one undo step.
    void commandsKeyMoveAndRemoveUndoably()
    {
        Document doc(SceneReader::read(turbulenceScene("1.5")));
        QUndoStack* undo = doc.undoStack();
        const FieldInfo& strength = force_fields::strength.info;
        const std::uint32_t id = 2;
        QVERIFY(canAnimate(ItemKind::Force, strength));
        QVERIFY(!canAnimate(ItemKind::Force, *findField(ItemKind::Force, QStringLiteral("octaves"))));
        QVERIFY(!isAnimated(doc.scene(), ItemKind::Force, id, strength));
        const Scene plain = doc.scene();

        sim::AnimationKey k0;
        k0.time = 0;
        k0.value = {0, 0, 0, 0};
        undo->push(SetFieldAnimation::setKey(&doc, ItemKind::Force, id, strength, k0));
        QVERIFY(isAnimated(doc.scene(), ItemKind::Force, id, strength));
        sim::AnimationKey k1 = k0;
        k1.time = 60;
        k1.value = {3, 0, 0, 0};
        undo->push(SetFieldAnimation::setKey(&doc, ItemKind::Force, id, strength, k1));
        QCOMPARE(std::get<double>(*fieldValueAt(doc.scene(), ItemKind::Force, id, strength, 30)), 1.5);
        const Scene ramp = doc.scene();
        QCOMPARE(ramp, SceneReader::read(turbulenceScene(kRamp)));

        // Moving a key: one step, merged over one gesture.
        undo->push(SetFieldAnimation::moveKey(&doc, ItemKind::Force, id, strength, 1, 40, {2, 0, 0, 0}, 7));
        undo->push(SetFieldAnimation::moveKey(&doc, ItemKind::Force, id, strength, 1, 30, {3, 0, 0, 0}, 7));
        QCOMPARE(undo->count(), 3);
        QCOMPARE(fieldAnimation(doc.scene(), ItemKind::Force, id, strength)->keys[1].time, 30.0);
        // Refused edits push nothing: a key onto another's frame, a value out of range, a field that
        // cannot be animated.
        QVERIFY_THROWS_EXCEPTION(DocumentError, SetFieldAnimation::moveKey(&doc, ItemKind::Force, id, strength, 1, 0, {1, 0, 0, 0}));
        sim::AnimationKey huge = k0;
        huge.time = 5;
        huge.value = {1e9, 0, 0, 0};
        QVERIFY_THROWS_EXCEPTION(DocumentError, SetFieldAnimation::setKey(&doc, ItemKind::Force, id, strength, huge));
        QVERIFY_THROWS_EXCEPTION(DocumentError, SetFieldAnimation::setKey(&doc, ItemKind::Force, id,
                                                                          *findField(ItemKind::Force, QStringLiteral("octaves")), k0));
        QCOMPARE(undo->count(), 3);

        undo->push(SetFieldAnimation::removeKey(&doc, ItemKind::Force, id, strength, 0));
        undo->push(SetFieldAnimation::removeKey(&doc, ItemKind::Force, id, strength, 0));
        QVERIFY(!isAnimated(doc.scene(), ItemKind::Force, id, strength));
        QCOMPARE(std::get<double>(*fieldValue(doc.scene(), ItemKind::Force, id, strength)), 3.0);

        undo->undo();
        undo->undo();
        undo->undo();
        QCOMPARE(doc.scene(), ramp);
        undo->undo();
        undo->undo();
        QCOMPARE(doc.scene(), plain);
        undo->redo();
        undo->redo();
        QCOMPARE(doc.scene(), ramp);
        // Replacing and clearing the whole animation.
        undo->push(new SetFieldAnimation(&doc, ItemKind::Force, id, strength, std::nullopt));
        QVERIFY(!isAnimated(doc.scene(), ItemKind::Force, id, strength));
        undo->undo();
        QCOMPARE(doc.scene(), ramp);
    }

    // Sources: a keyed rate emits its integral; velocity, colour and size are keyed at birth.
    void sourcesFollowTheirKeysAtBirth()
    {
        // 30 fps, 4 substeps: rate 0 at frame 0 -> 600/s at frame 30, then 0 at frame 60 (a pulse).
        const QByteArray json(R"({"format": "keyswarm", "version": 2,
            "settings": {"durationFrames": 90, "fps": 30, "substeps": 4, "seed": 7},
            "sources": [{"id": 1, "name": "pulse", "shape": "ball", "radius": 0.1, "count": 100000,
                         "emission": "rate",
                         "rate": {"keys": [{"frame": 0, "value": 0}, {"frame": 30, "value": 600}, {"frame": 60, "value": 0}]},
                         "velocity": {"keys": [{"frame": 0, "value": [1, 0, 0]}, {"frame": 60, "value": [0, 2, 0]}]},
                         "size": {"keys": [{"frame": 0, "value": 0.01, "interpolation": "constant"}, {"frame": 30, "value": 0.05}]},
                         "color": {"keys": [{"frame": 0, "value": [1, 0, 0, 1]}, {"frame": 60, "value": [0, 0, 1, 1]}]}}]})");
        const Scene scene = SceneReader::read(json);
        QCOMPARE(scene.sources.at(0).animations.size(), std::size_t(4));
        QCOMPARE(SceneReader::read(SceneWriter::write(scene)), scene);
        sim::World w = worldOf(json);
        const double h = w.stepSeconds();
        for (const int frame : {10, 30, 45, 60, 80}) {
            w.advanceTo(frame * 4);
            // Particles that exist after step k - 1: floor of the rate's integral over [0, k) seconds.
            const double t = frame / 30.0;
            const double area = t <= 1.0 ? 300.0 * t * t : t <= 2.0 ? 600.0 - 300.0 * (2.0 - t) * (2.0 - t) : 600.0;
            const double count = static_cast<double>(w.particles().size());
            QVERIFY2(std::abs(count - area) <= 600.0 * h + 1.0,
                     qPrintable(QStringLiteral("frame %1: %2 particles, the rate's integral %3").arg(frame).arg(count).arg(area)));
        }
        // A particle born at step k starts with the keyed velocity, colour and size of step k.
        const auto& p = w.particles();
        bool sawEarly = false, sawLate = false;
        for (std::size_t i = 0; i < p.size(); ++i) {
            if (p.sizes[i] == 0.01f)
                sawEarly = true;
            if (p.sizes[i] == 0.05f)
                sawLate = true;
        }
        QVERIFY(sawEarly);
        QVERIFY(sawLate);
        // The first particles were born red, the last ones blue.
        QVERIFY(p.r()[0] > 0.9f && p.b()[0] < 0.1f);
        const std::size_t last = p.size() - 1;
        QVERIFY(p.b()[last] > 0.9f && p.r()[last] < 0.1f);
        // Keyed rates refuse a handle that takes them below 0, naming the keys.
        QByteArray below = json;
        below.replace(R"({"frame": 30, "value": 600}, {"frame": 60, "value": 0}]})",
                      R"({"frame": 30, "value": 600, "interpolation": "bezier", "out": [10, -900]}, {"frame": 60, "value": 0}]})");
        QCOMPARE(errorOf(below), QStringLiteral("sources[0].rate.keys[1].out: the curve to the next key (frame 60) leaves "
                                                "[0, 1000000000] (reaches -48): shorten or flatten the handles"));
        // Deterministic for any thread count.
        sim::World w1 = worldOf(json, 1), w5 = worldOf(json, 5);
        w1.advanceTo(200);
        w5.advanceTo(200);
        QCOMPARE(w1.stateHash(), w5.stateHash());
    }

    // The look: an export evaluates the keyed exposure and size multiplier at each frame.
    void exportsEvaluateTheAnimatedLookPerFrame()
    {
        QByteArray json = turbulenceScene("1");
        json.replace(R"("seed": 7},)", R"("seed": 7, "look": {
            "exposure": {"keys": [{"frame": 0, "value": 1}, {"frame": 80, "value": 0}]},
            "sizeMultiplier": {"keys": [{"frame": 10, "value": 1, "interpolation": "constant"}, {"frame": 20, "value": 2}]}}},)");
        const Scene scene = SceneReader::read(json);
        QCOMPARE(scene.settings.animations.size(), std::size_t(2));
        QCOMPARE(SceneReader::read(SceneWriter::write(scene)), scene);
        ExportRequest request;
        request.outputDir = QDir::tempPath();
        const render::ExportDef def = exportDefOf(scene, request);
        QCOMPARE(def.renderAt(0).exposure, 1.0f);
        QCOMPARE(def.renderAt(40).exposure, 0.5f);
        QCOMPARE(def.renderAt(89).exposure, 0.0f);
        QCOMPARE(def.renderAt(15).sizeMultiplier, 1.0f);
        QCOMPARE(def.renderAt(20).sizeMultiplier, 2.0f);
        // Not animated: the plain look.
        const render::ExportDef plain = exportDefOf(SceneReader::read(turbulenceScene("1")), request);
        QCOMPARE(plain.renderAt(40).exposure, plain.render.exposure);
    }

    // Documents written before animations existed (by the build of main on 2026-12-25: the examples
    // and the templates, tests/data/pre_animation, format version 2) read and write the same bytes
    // but for the version number, which the Bézier paths (issue 26) raised to 3. Those with drawn
    // polygons are rewritten as paths by that migration (test_drawn_paths checks their targets);
    // here their rewrite must be stable: written again, the same bytes.
    void oldDocumentsReadAndWriteTheSameBytes()
    {
        const QDir dir(sourceDir() + QStringLiteral("/tests/data/pre_animation"));
        const QStringList files = dir.entryList({QStringLiteral("*.keyswarm")}, QDir::Files);
        QVERIFY(files.size() >= 10);
        int unchanged = 0;
        for (const QString& name : files) {
            QFile file(dir.filePath(name));
            QVERIFY(file.open(QIODevice::ReadOnly));
            const QByteArray before = file.readAll();
            const QByteArray after = SceneWriter::write(SceneReader::read(before));
            if (before.contains("\"polygons\"")) {
                QCOMPARE(SceneWriter::write(SceneReader::read(after)), after);
                continue;
            }
            QByteArray expected = before;
            expected.replace("\"version\": 2\n", "\"version\": 3\n");
            QVERIFY2(expected != before, qPrintable(name));
            QCOMPARE(after, expected);
            ++unchanged;
        }
        QVERIFY(unchanged >= 6);
    }
};

QTEST_GUILESS_MAIN(TestAnimatedFields)
#include "test_animated_fields.moc"
