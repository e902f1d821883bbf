// Audio drivers (issue 28): an animated number that follows the soundtrack's analysis. The
// document reads and writes `{ "audio": ..., "min", "max", "attack", "release" }`, refuses bad
// drivers with the JSON path, and the scene builder bakes the driver to keys from the decoded sound,
// so the engine's turbulence strength follows the envelope; baking gives the driver's frames.

#include "audio/audio_analysis.h"
#include "audio/audio_decoder.h"
#include "document/document_error.h"
#include "document/scene_builder.h"
#include "document/scene_reader.h"
#include "document/scene_writer.h"
#include "document/soundtrack.h"
#include "sim/audio_driver.h"
#include "sim/world.h"
#include "sound_files.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <numbers>

using namespace ks;
using namespace ks::doc;

namespace {

constexpr int kRate = 22'050;

/// 3 s: silence, a 440 Hz tone from 0.5 s to 1.5 s swelling from quiet to loud, silence.
std::vector<float> swell()
{
    std::vector<float> s(std::size_t(3 * kRate), 0.0f);
    for (auto i = std::size_t(0.5 * kRate); i < std::size_t(1.5 * kRate); ++i) {
        const double t = double(i) / kRate;
        s[i] = float((0.1 + 0.8 * (t - 0.5)) * std::sin(2.0 * std::numbers::pi * 440.0 * t));
    }
    return s;
}

/// 3000 particles in a ball and one turbulence force whose strength is `strength` (JSON), with the
/// soundtrack `audio` (a settings.audio object, or nothing).
QByteArray turbulenceScene(const QByteArray& strength, const QByteArray& audio)
{
    return QByteArray(R"({"format": "keyswarm", "version": 2,
        "settings": {"durationFrames": 90, "fps": 30, "substeps": 4, "seed": 7)")
           + (audio.isEmpty() ? QByteArray() : ", \"audio\": " + audio) + R"(},
        "sources": [{"id": 1, "name": "ball", "shape": "ball", "radius": 1, "count": 3000}],
        "forces": [{"id": 2, "kind": "turbulence", "name": "t", "frequency": 1.5, "strength": )"
           + strength + "}]}";
}

const QByteArray kEnvelope = R"({"audio": "envelope", "min": 0, "max": 2})";

sim::World worldOf(const QByteArray& json)
{
    sim::WorldOptions options;
    options.threads = 1;
    return sim::World(toSceneDef(SceneReader::read(json), QDir::current()), options);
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

QString buildError(const QByteArray& json)
{
    try {
        toSceneDef(SceneReader::read(json), QDir::current());
    } catch (const DocumentError& e) {
        return QString::fromUtf8(e.what());
    }
    return {};
}

QString readError(const QByteArray& json)
{
    try {
        SceneReader::read(json);
    } catch (const DocumentError& e) {
        return QString::fromUtf8(e.what());
    }
    return {};
}

} // namespace

class TestAudioDrivers : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_wav;

    QByteArray audioJson(const QString& file, int offset = 0) const
    {
        return QStringLiteral(R"({"file": "%1", "offsetFrames": %2})").arg(file).arg(offset).toUtf8();
    }

private slots:
    void initTestCase()
    {
        m_wav = m_dir.filePath(QStringLiteral("swell.wav"));
        ks::testing::writeSound(m_wav, swell(), kRate);
    }

    void aDriverReadsAndWritesBack()
    {
        const QByteArray json = turbulenceScene(R"({"audio": "low", "min": 0.5, "max": 3, "attack": 0.02, "release": 0.3})",
                                                audioJson(m_wav));
        const Scene scene = SceneReader::read(json);
        const sim::Animation& a = scene.forces.front().animations.at("strength");
        QVERIFY(a.audio);
        QCOMPARE(a.audio->signal, std::string("low"));
        QCOMPARE(a.audio->min[0], 0.5);
        QCOMPARE(a.audio->max[0], 3.0);
        QCOMPARE(a.audio->attack, 0.02);
        QCOMPARE(a.audio->release, 0.3);
        QCOMPARE(a.keys.size(), std::size_t(1)); // what shows without a sound: min
        QCOMPARE(a.evaluate1(40.0), 0.5);
        QCOMPARE(SceneReader::read(SceneWriter::write(scene)), scene);
    }

    void badDriversNameTheirPath()
    {
        QCOMPARE(readError(turbulenceScene(R"({"audio": "bass"})", {})),
                 QStringLiteral("forces[0].strength.audio: unknown signal 'bass' (expected envelope, low, mid, high, onsets, beats)"));
        QCOMPARE(readError(turbulenceScene(R"({"audio": "low", "max": 1, "gain": 2})", {})),
                 QStringLiteral("forces[0].strength.gain: unknown field"));
        QVERIFY(readError(turbulenceScene(R"({"audio": "low", "release": -1})", {}))
                    .startsWith(QStringLiteral("forces[0].strength.release: must be in [0, 60] seconds")));
        QVERIFY(readError(turbulenceScene(R"({"audio": 3})", {})).startsWith(QStringLiteral("forces[0].strength.audio: must be a signal name")));
    }

    void aDriverNeedsASoundThatDecodes()
    {
        // The document reads (the editor opens it); building the scene is what needs the sound.
        const QByteArray none = turbulenceScene(kEnvelope, {});
        SceneReader::read(none);
        QCOMPARE(buildError(none), QStringLiteral("forces[0].strength: follows the soundtrack, but the document has none (settings.audio.file)"));

        const QString missing = m_dir.filePath(QStringLiteral("missing.wav"));
        QCOMPARE(buildError(turbulenceScene(kEnvelope, audioJson(missing))),
                 QStringLiteral("forces[0].strength: follows the soundtrack: %1: no such file").arg(missing));

        const QString text = m_dir.filePath(QStringLiteral("notes.wav"));
        QFile f(text);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(QByteArray(300, 'x'));
        f.close();
        const QString damaged = buildError(turbulenceScene(kEnvelope, audioJson(text)));
        QVERIFY2(damaged.startsWith(QStringLiteral("forces[0].strength: follows the soundtrack: %1: cannot be decoded").arg(text)),
                 qPrintable(damaged));
        QVERIFY(!damaged.contains(QLatin1Char('\n')));
    }

    // The strength the engine applies at a step is the ratio of the driven world's mean
    // turbulence acceleration to a strength-1 world's from the same state; it follows the baked
    // envelope (min 0, max 2) at every frame and between frames, and is 0 in the silence.
    void aDrivenTurbulenceFollowsTheEnvelope()
    {
        const QByteArray json = turbulenceScene(kEnvelope, audioJson(m_wav, 6));
        const Scene scene = SceneReader::read(json);
        const audio::AudioAnalysis analysis =
            audio::analyseAudio(audio::decodeAudio(m_wav), soundtrackAnalysisSettings(scene.settings));
        const sim::AudioDriver driver = *scene.forces.front().animations.at("strength").audio;
        const sim::Animation baked = sim::bakeAudioDriver(driver, analysis.signal(audio::AudioSignal::Envelope), 30.0);

        sim::World driven = worldOf(json);
        sim::World unit = worldOf(turbulenceScene("1", audioJson(m_wav, 6)));
        int loud = 0;
        for (int frame = 1; frame <= 85; frame += 2) {
            for (const int sub : {0, 2}) {
                const std::int64_t k = frame * 4 + sub;
                driven.advanceTo(k);
                unit.restoreState(driven.saveState());
                const double a = meanVelocityChange(driven);
                const double one = meanVelocityChange(unit);
                const double expected = baked.evaluate1(static_cast<double>(k) / 4.0);
                if (expected == 0.0) {
                    QCOMPARE(a, 0.0);
                    continue;
                }
                QVERIFY2(std::abs(a / one - expected) <= 0.02 * expected + 1e-6,
                         qPrintable(QStringLiteral("frame %1 step %2: %3 vs %4").arg(frame).arg(k).arg(a / one).arg(expected)));
                loud += expected > 1.0;
            }
        }
        QVERIFY2(loud >= 10, qPrintable(QString::number(loud))); // the swell was heard
        // Silence before the sound (offset 6 frames, then 0.5 s) and after it.
        QCOMPARE(baked.evaluate1(10.0), 0.0);
        QVERIFY(baked.evaluate1(80.0) < 0.01);
        QVERIFY(baked.evaluate1(50.0) > 1.5); // near the swell's loud end (frame 6 + 45)
    }

    void bakingGivesTheDriversFrames()
    {
        const audio::AudioAnalysis a = audio::analyseAudio(audio::decodeAudio(m_wav), {.fps = 24});
        for (const auto& [attack, release] : {std::pair{0.0, 0.0}, std::pair{0.05, 0.4}}) {
            sim::AudioDriver d{"envelope", {1.0}, {-2.0}, attack, release};
            const std::vector<float>& signal = a.signal(audio::AudioSignal::Envelope);
            const std::vector<sim::DriverValue> live = sim::audioDriverFrames(d, signal, 24.0);
            const sim::Animation exact = sim::bakeAudioDriver(d, signal, 24.0);
            QVERIFY(!exact.audio);
            QVERIFY(!exact.validate(-1e9, 1e9));
            QVERIFY(exact.keys.size() < live.size()); // the silences are one segment each
            const sim::Animation loose = sim::bakeAudioDriver(d, signal, 24.0, 0.01);
            QVERIFY(loose.keys.size() < exact.keys.size());
            for (std::size_t f = 0; f < live.size(); ++f) {
                QVERIFY2(std::abs(exact.evaluate1(double(f)) - live[f][0]) <= 1e-12,
                         qPrintable(QStringLiteral("frame %1: %2 vs %3").arg(f).arg(exact.evaluate1(double(f))).arg(live[f][0])));
                QVERIFY(std::abs(loose.evaluate1(double(f)) - live[f][0]) <= 0.01 + 1e-12);
                if (f + 1 < live.size()) // linear between frames
                    QVERIFY(std::abs(exact.evaluate1(f + 0.25) - (0.75 * live[f][0] + 0.25 * live[f + 1][0])) <= 1e-12);
            }
            // The scene builder's curve (steps, 4 substeps) is the same keys.
            const QByteArray json = turbulenceScene(
                QStringLiteral(R"({"audio": "envelope", "min": 0, "max": 2, "attack": %1, "release": %2})").arg(attack).arg(release).toUtf8(),
                audioJson(m_wav));
            const Scene scene = SceneReader::read(json);
            const sim::SceneDef def = toSceneDef(scene, QDir::current());
            const sim::Animation& curve = def.forces.front().animations.front().curve;
            const audio::AudioAnalysis at30 =
                audio::analyseAudio(audio::decodeAudio(m_wav), soundtrackAnalysisSettings(scene.settings));
            const std::vector<sim::DriverValue> frames = sim::audioDriverFrames({"envelope", {0}, {2}, attack, release},
                                                                      at30.signal(audio::AudioSignal::Envelope), 30.0);
            QCOMPARE(frames.size(), std::size_t(91));
            for (std::size_t f = 0; f < frames.size(); ++f)
                QVERIFY(std::abs(curve.evaluate1(4.0 * double(f)) - frames[f][0]) <= 1e-12);
        }
        // Smoothing: a release holds the level after the sound stops.
        const std::vector<float> pulse{0, 1, 0, 0, 0};
        const auto held = sim::audioDriverLevels({"onsets", {0}, {1}, 0.0, 0.1}, pulse, 30.0);
        QCOMPARE(held[1], 1.0);
        QVERIFY(std::abs(held[2] - std::exp(-1.0 / 3.0)) < 1e-12);
        QCOMPARE(sim::audioDriverLevels({"onsets", {0}, {1}, 0.0, 0.0}, pulse, 30.0)[2], 0.0);
        QCOMPARE(sim::bakeAudioDriver({}, {}, 30.0).keys.size(), std::size_t(1));
    }
};

QTEST_GUILESS_MAIN(TestAudioDrivers)
#include "test_audio_drivers.moc"
