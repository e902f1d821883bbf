// The rest of issue 25's animatable fields through the document and the engine: a turbulence's
// frequency and evolution speed (its phase follows the speed's integral, so keying the speed never
// makes the field jump), a force's region, a source's jitters; and the validation between keys
// (a Bézier overshoot out of a field's range is refused with the key's path) and of a keyframe's
// curve weight given without samples.
#include "document/document_error.h"
#include "document/scene_builder.h"
#include "document/scene_reader.h"
#include "document/scene_writer.h"
#include "sim/world.h"

#include <QDir>
#include <QTest>

#include <cmath>

using namespace ks;
using namespace ks::doc;

namespace {

// 3000 still particles in a ball, one force given by `force` (the JSON object's inside): a step's
// velocity change is h times the force at the particles.
QByteArray forceScene(const QByteArray& force)
{
    return QByteArray(R"({"format": "keyswarm", "version": 3,
        "settings": {"durationFrames": 120, "fps": 30, "substeps": 4, "seed": 7},
        "sources": [{"id": 1, "name": "ball", "shape": "ball", "radius": 1, "count": 3000}],
        "forces": [{"id": 2, "name": "f", )")
           + force + "}]}";
}

QByteArray turbulence(const QByteArray& frequency, const QByteArray& speed)
{
    return forceScene(R"("kind": "turbulence", "strength": 2, "frequency": )" + frequency + R"(, "speed": )" + speed);
}

sim::World worldOf(const QByteArray& json, int threads = 1)
{
    sim::WorldOptions options;
    options.threads = threads;
    try {
        return sim::World(toSceneDef(SceneReader::read(json), QDir::current()), options);
    } catch (const std::exception& e) {
        qWarning("%s", e.what());
        throw;
    }
}

// Each particle's velocity change over one step of `world`.
std::vector<double> velocityChanges(sim::World& world)
{
    const auto& p = world.particles();
    const std::vector<float> vx(p.vx().begin(), p.vx().end()), vy(p.vy().begin(), p.vy().end()), vz(p.vz().begin(), p.vz().end());
    world.step();
    std::vector<double> dv;
    for (std::size_t i = 0; i < vx.size(); ++i) {
        dv.push_back(double(p.vx()[i]) - vx[i]);
        dv.push_back(double(p.vy()[i]) - vy[i]);
        dv.push_back(double(p.vz()[i]) - vz[i]);
    }
    return dv;
}

// sum |a - b| / sum |b|: 0 when the two steps applied the same force.
double relativeDifference(const std::vector<double>& a, const std::vector<double>& b)
{
    double diff = 0.0, size = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        diff += std::abs(a[i] - b[i]);
        size += std::abs(b[i]);
    }
    return size > 0.0 ? diff / size : diff;
}

// Steps the animated world from step k and a plain world (restored to the same state) once each:
// how far apart the forces they applied are.
double differenceAt(sim::World& animated, const QByteArray& plainJson, std::int64_t k)
{
    animated.advanceTo(k);
    sim::World plain = worldOf(plainJson);
    plain.restoreState(animated.saveState());
    const std::vector<double> a = velocityChanges(animated);
    return relativeDifference(a, velocityChanges(plain));
}

QByteArray num(double v)
{
    return QByteArray::number(v, 'g', 17);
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

class TestAnimatedForceFields : public QObject
{
    Q_OBJECT

private slots:
    // Frequency keyed 1 at frame 0 -> 3 at frame 60 (linear): at every sampled step the animated
    // turbulence is a plain one of the keyed frequency.
    void turbulenceFrequencyFollowsItsKeys()
    {
        sim::World animated = worldOf(turbulence(R"({"keys": [{"frame": 0, "value": 1}, {"frame": 60, "value": 3}]})", "1"));
        for (const std::int64_t k : {4, 41, 120, 203, 240, 300}) {
            const double frame = static_cast<double>(k) / 4.0;
            const double f = 1.0 + 2.0 * std::min(frame, 60.0) / 60.0;
            const double d = differenceAt(animated, turbulence(num(f), "1"), k);
            QVERIFY2(d < 1e-5, qPrintable(QStringLiteral("step %1: %2").arg(k).arg(d)));
        }
        // And it is not the plain frequency.
        sim::World again = worldOf(turbulence(R"({"keys": [{"frame": 0, "value": 1}, {"frame": 60, "value": 3}]})", "1"));
        QVERIFY(differenceAt(again, turbulence("1", "1"), 200) > 0.1);
    }

    // Speed keyed 0 until frame 30, then 5 (a constant key: a jump). The noise phase is the speed's
    // integral, so at step k the field is a plain turbulence whose speed is the mean speed so far
    // (integral / time): continuous across the jump. A phase of speed(t) * t would leap.
    void turbulenceSpeedDrivesThePhaseByItsIntegral()
    {
        const QByteArray keys = R"({"keys": [{"frame": 0, "value": 0, "interpolation": "constant"}, {"frame": 30, "value": 5, "interpolation": "constant"}]})";
        sim::World animated = worldOf(turbulence("1.5", keys));
        const double substeps = 4.0;
        for (const std::int64_t k : {40, 119, 120, 121, 124, 160, 300}) {
            const double t = static_cast<double>(k) / substeps;             // frames
            const double integral = 5.0 * std::max(t - 30.0, 0.0);          // speed x frames
            const double mean = k > 0 ? integral / t : 0.0;                 // the plain speed of the same phase
            const double d = differenceAt(animated, turbulence("1.5", num(mean)), k);
            QVERIFY2(d < 1e-3, qPrintable(QStringLiteral("step %1 (mean speed %2): %3").arg(k).arg(mean).arg(d)));
        }
        // Just after the jump the field is close to the still field of before it, far from a speed-5
        // field's phase at that time.
        sim::World jump = worldOf(turbulence("1.5", keys));
        const double still = differenceAt(jump, turbulence("1.5", "0"), 121);
        sim::World jump2 = worldOf(turbulence("1.5", keys));
        const double leap = differenceAt(jump2, turbulence("1.5", "5"), 121);
        QVERIFY2(still < 0.25 * leap, qPrintable(QStringLiteral("%1 vs %2").arg(still).arg(leap)));
    }

    // A linear speed ramp 0 -> 2 over frames 0-60: the phase is the ramp's integral t^2 / 60.
    void aSpeedRampIntegrates()
    {
        sim::World animated = worldOf(turbulence("1", R"({"keys": [{"frame": 0, "value": 0}, {"frame": 60, "value": 2}]})"));
        for (const std::int64_t k : {60, 180, 240, 320}) {
            const double t = static_cast<double>(k) / 4.0;
            const double integral = t <= 60.0 ? t * t / 60.0 : 60.0 + 2.0 * (t - 60.0);
            const double d = differenceAt(animated, turbulence("1", num(integral / t)), k);
            QVERIFY2(d < 1e-3, qPrintable(QStringLiteral("step %1: %2").arg(k).arg(d)));
        }
    }

    // A wind inside a sphere whose radius is keyed 0.3 -> 1 over frames 0-40: at each step it pushes
    // exactly the particles inside the keyed radius, as a plain region of that radius does.
    void aForceRegionFollowsItsKeys()
    {
        const auto wind = [](const QByteArray& radius) {
            return forceScene(R"("kind": "wind", "strength": 3, "direction": [1, 0, 0],
                                 "region": {"kind": "sphere", "center": [0, 0, 0], "radius": )" + radius + "}");
        };
        sim::World animated = worldOf(wind(R"({"keys": [{"frame": 0, "value": 0.3}, {"frame": 40, "value": 1}]})"));
        double lastShare = 0.0;
        for (const std::int64_t k : {0, 40, 80, 120, 160}) {
            animated.advanceTo(k);
            const double r = 0.3 + 0.7 * std::min(static_cast<double>(k) / 4.0, 40.0) / 40.0;
            sim::World plain = worldOf(wind(num(r)));
            plain.restoreState(animated.saveState());
            // The particles inside the keyed radius, before the step.
            const auto& p = animated.particles();
            std::size_t inside = 0;
            for (std::size_t i = 0; i < p.size(); ++i)
                inside += std::hypot(double(p.x()[i]), double(p.y()[i]), double(p.z()[i])) < r - 1e-4 ? 1 : 0;
            const std::vector<double> a = velocityChanges(animated);
            QCOMPARE(a, velocityChanges(plain));
            std::size_t pushed = 0;
            for (std::size_t i = 0; i < a.size(); i += 3)
                pushed += a[i] > 0.0 ? 1 : 0;
            QVERIFY2(pushed >= inside && pushed <= inside + 10,
                     qPrintable(QStringLiteral("step %1: %2 pushed, %3 inside r = %4").arg(k).arg(pushed).arg(inside).arg(r)));
            const double share = static_cast<double>(pushed) / static_cast<double>(a.size() / 3);
            QVERIFY(share > lastShare);
            lastShare = share;
        }
    }

    // A rate source whose velocity jitter is keyed 0 -> 2 over frames 0-60: each particle's random
    // speed stays inside the jitter of its birth step, and the late ones use the whole of it.
    void sourceJittersAreKeyedAtBirth()
    {
        const QByteArray json(R"({"format": "keyswarm", "version": 3,
            "settings": {"durationFrames": 90, "fps": 30, "substeps": 4, "seed": 7},
            "sources": [{"id": 1, "name": "s", "shape": "ball", "radius": 0.1, "count": 100000,
                         "emission": "rate", "rate": 3000,
                         "velocityJitter": {"keys": [{"frame": 0, "value": 0}, {"frame": 60, "value": 2}]},
                         "sizeJitter": {"keys": [{"frame": 0, "value": 0}, {"frame": 60, "value": 0.5}]}}]})");
        const Scene scene = SceneReader::read(json);
        QCOMPARE(scene.sources.at(0).animations.size(), std::size_t(2));
        QCOMPARE(SceneReader::read(SceneWriter::write(scene)), scene);
        sim::World w = worldOf(json);
        w.advanceTo(240);
        const auto& p = w.particles();
        const double now = w.stepSeconds() * 240.0;
        QVERIFY(p.size() > 5000);
        double lateMax = 0.0, sizeLateMax = 0.0;
        for (std::size_t i = 0; i < p.size(); ++i) {
            const double birthFrame = (now - p.age[i]) * 30.0;
            const double jitter = 2.0 * std::clamp(birthFrame, 0.0, 60.0) / 60.0;
            const double v = std::max({std::abs(p.vx()[i]), std::abs(p.vy()[i]), std::abs(p.vz()[i])});
            QVERIFY2(v <= jitter + 0.02, qPrintable(QStringLiteral("born at frame %1: %2 > %3").arg(birthFrame).arg(v).arg(jitter)));
            const double s = std::abs(p.sizes[i] - 1.0);
            QVERIFY(s <= 0.5 * std::clamp(birthFrame, 0.0, 60.0) / 60.0 + 0.01);
            if (birthFrame > 55.0) {
                lateMax = std::max(lateMax, v);
                sizeLateMax = std::max(sizeLateMax, s);
            }
        }
        QVERIFY(lateMax > 1.7);
        QVERIFY(sizeLateMax > 0.4);
        sim::World w5 = worldOf(json, 5);
        w5.advanceTo(240);
        QCOMPARE(w5.stateHash(), w.stateHash());
    }

    // Animated frequency, speed and region are the same for any thread count and after save -> load.
    void theNewFieldsAreDeterministic()
    {
        const QByteArray json = forceScene(R"("kind": "turbulence", "strength": 2,
            "frequency": {"keys": [{"frame": 0, "value": 1, "interpolation": "bezier", "out": [10, 0]}, {"frame": 40, "value": 2, "in": [-10, 0]}]},
            "speed": {"keys": [{"frame": 0, "value": 0}, {"frame": 30, "value": 3}]},
            "region": {"kind": "box", "center": {"keys": [{"frame": 0, "value": [0, 0, 0]}, {"frame": 60, "value": [1, 0, 0]}]},
                       "halfExtents": [0.8, 0.8, 0.8]})");
        std::uint64_t hash1 = 0;
        for (const int threads : {1, 2, 5}) {
            sim::World w = worldOf(json, threads);
            w.advanceTo(200);
            if (threads == 1)
                hash1 = w.stateHash();
            QCOMPARE(w.stateHash(), hash1);
        }
        const QByteArray saved = SceneWriter::write(SceneReader::read(json));
        QCOMPARE(SceneWriter::write(SceneReader::read(saved)), saved);
        sim::World again = worldOf(saved, 2);
        again.advanceTo(200);
        QCOMPARE(again.stateHash(), hash1);
        sim::World first = worldOf(json);
        first.advanceTo(90);
        sim::World second = worldOf(json);
        second.restoreState(first.saveState());
        second.advanceTo(200);
        QCOMPARE(second.stateHash(), hash1);
    }

    // Validation between keys: a Bézier whose handle takes the value out of the field's range is
    // refused, naming the key whose handle leaves it (not clamped by the engine).
    void anOvershootOutOfTheRangeIsRefused()
    {
        // Speed >= 0; the out handle takes the curve to -0.52 (the cubic's minimum, at u = 0.263).
        QCOMPARE(errorOf(turbulence("1", R"({"keys": [{"frame": 0, "value": 0.2, "interpolation": "bezier", "out": [20, -2]}, {"frame": 60, "value": 1}]})")),
                 QStringLiteral("forces[0].speed.keys[0].out: the curve to the next key (frame 60) leaves [0, 1000000] "
                                "(reaches -0.520222): shorten or flatten the handles"));
        // The same handle, flat enough, stays inside: accepted.
        QCOMPARE(errorOf(turbulence("1", R"({"keys": [{"frame": 0, "value": 0.2, "interpolation": "bezier", "out": [20, -0.2]}, {"frame": 60, "value": 1}]})")),
                 QString());
        // A colour component above 1 between its keys.
        const QByteArray colour(R"({"format": "keyswarm", "version": 3,
            "settings": {"durationFrames": 90, "fps": 30, "substeps": 4},
            "sources": [{"id": 1, "shape": "ball", "count": 10,
                         "color": {"keys": [{"frame": 0, "value": [1, 0, 0, 1], "interpolation": "bezier", "out": [10, 0, 0, 1.5, 0]},
                                            {"frame": 30, "value": [0, 0, 1, 1]}]}}]})");
        QVERIFY2(errorOf(colour).startsWith(QStringLiteral("sources[0].color.keys[0].out: the curve to the next key (frame 30) leaves [0, 1]")),
                 qPrintable(errorOf(colour)));
        QVERIFY(errorOf(colour).contains(QStringLiteral("in component 2")));
        // The engine's own rule between keys: a drag's strength never below 0.
        QCOMPARE(errorOf(forceScene(R"("kind": "drag", "linear": 0.5,
            "strength": {"keys": [{"frame": 0, "value": 0.1, "interpolation": "bezier", "out": [20, -3]}, {"frame": 60, "value": 1}]})")),
                 QStringLiteral("forces[0].strength.keys[0].out: the curve to the next key goes below 0 (must be >= 0 for drag)"));
    }

    // A file saying "function": "curve" without samples is refused, not read with made-up ones.
    void aCurveWeightWithoutSamplesIsRefused()
    {
        const auto keyframe = [](const QByteArray& weight) {
            return QByteArray(R"({"format": "keyswarm", "version": 3,
                "settings": {"fps": 30, "substeps": 4, "durationFrames": 100},
                "sources": [{"id": 1, "shape": "ball", "count": 10}],
                "keyframes": [{"id": 3, "kind": "position", "activation": 10, "arrival": 40,
                               "target": {"kind": "points", "points": [[0, 0, 0]]}, "weight": )")
                   + weight + "}]}";
        };
        try {
            SceneReader::read(keyframe(R"({"function": "curve"})"));
            QFAIL("read a curve weight without samples");
        } catch (const DocumentError& e) {
            QCOMPARE(QString::fromUtf8(e.what()),
                     QStringLiteral("keyframes[0].weight.curve: is missing (a curve weight needs at least 2 samples)"));
        }
        try {
            SceneReader::read(keyframe(R"({"function": "curve", "curve": [1]})"));
            QFAIL("read a curve weight of one sample");
        } catch (const DocumentError& e) {
            QCOMPARE(QString::fromUtf8(e.what()), QStringLiteral("keyframes[0].weight.curve: needs at least 2 samples"));
        }
        const Scene ok = SceneReader::read(keyframe(R"({"function": "curve", "curve": [1, 0.5, 0]})"));
        QCOMPARE(ok.keyframes.at(0).weight.curve.size(), std::size_t(3));
    }
};

QTEST_GUILESS_MAIN(TestAnimatedForceFields)
#include "test_animated_force_fields.moc"
