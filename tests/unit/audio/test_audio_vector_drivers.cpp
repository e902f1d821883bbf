// Audio drivers on vector and colour fields (issue 28): `{ "audio": ..., "min": [..], "max": [..] }`
// drives all of a field's components together. The document reads and writes it, refuses a bad
// component with its JSON path, and the engine's source colour and gravity direction follow the
// envelope; baking to keys gives the same simulation, for any thread count.

#include "audio/audio_analysis.h"
#include "audio/audio_decoder.h"
#include "document/animation_json.h"
#include "document/document_error.h"
#include "document/scene_builder.h"
#include "document/scene_reader.h"
#include "document/scene_writer.h"
#include "document/soundtrack.h"
#include "sim/audio_driver.h"
#include "sim/world.h"
#include "sound_files.h"

#include <QDir>
#include <QJsonDocument>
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

const QByteArray kColour = R"({"audio": "envelope", "min": [1, 0, 0, 1], "max": [0, 0.5, 1, 1]})";
const QByteArray kDirection = R"({"audio": "envelope", "min": [0, -1, 0], "max": [3, 1, 0], "release": 0.2})";

/// A stream of particles whose colour is `colour` and a gravity whose direction is `direction`
/// (JSON), with the soundtrack `wav`.
QByteArray drivenScene(const QString& wav, const QByteArray& colour = kColour,
                       const QByteArray& direction = kDirection)
{
    return QByteArray(R"({"format": "keyswarm", "version": 2,
        "settings": {"durationFrames": 90, "fps": 30, "substeps": 4, "seed": 7, "audio": {"file": ")") +
           wav.toUtf8() + R"(", "offsetFrames": 3}},
        "sources": [{"id": 1, "name": "stream", "shape": "ball", "radius": 1, "count": 100000,
                     "emission": "rate", "rate": 3000, "color": )" +
           colour + R"(}],
        "forces": [{"id": 2, "kind": "gravity", "name": "g", "strength": 1, "direction": )" +
           direction + "}]}";
}

sim::World worldOf(const Scene& scene, int threads = 1)
{
    sim::WorldOptions options;
    options.threads = threads;
    return sim::World(toSceneDef(scene, QDir::current()), options);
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

class TestAudioVectorDrivers : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_wav;

    /// The driver of `animation` baked to keys (frames) from the scene's soundtrack.
    sim::Animation baked(const Scene& scene, const sim::Animation& animation) const
    {
        const audio::AudioAnalysis a =
            audio::analyseAudio(audio::decodeAudio(m_wav), soundtrackAnalysisSettings(scene.settings));
        return sim::bakeAudioDriver(*animation.audio, a.signal(audio::AudioSignal::Envelope), a.fps, 0.0,
                                    animation.components);
    }

private slots:
    void initTestCase()
    {
        m_wav = m_dir.filePath(QStringLiteral("swell.wav"));
        ks::testing::writeSound(m_wav, swell(), kRate);
    }

    void aVectorDriverReadsAndWritesBack()
    {
        const Scene scene = SceneReader::read(drivenScene(m_wav));
        const sim::Animation& colour = scene.sources.front().animations.at("color");
        QVERIFY(colour.audio);
        QCOMPARE(colour.components, 4);
        QCOMPARE(colour.audio->min, (sim::DriverValue{1, 0, 0, 1}));
        QCOMPARE(colour.audio->max, (sim::DriverValue{0, 0.5, 1, 1}));
        QCOMPARE(colour.keys.size(), std::size_t(1)); // what shows without a sound: min
        QCOMPARE(colour.evaluate(40.0), (sim::AnimationValue{1, 0, 0, 1}));
        const sim::Animation& direction = scene.forces.front().animations.at("direction");
        QCOMPARE(direction.components, 3);
        QCOMPARE(direction.audio->max,
                 (sim::DriverValue{3, 1, 0, 1})); // the unused component keeps its default
        QCOMPARE(direction.audio->release, 0.2);
        // Written as the field's arrays; read back the same.
        const QJsonObject written = writeAnimation(direction);
        QCOMPARE(QJsonDocument(written).toJson(QJsonDocument::Compact),
                 QByteArray(R"({"audio":"envelope","max":[3,1,0],"min":[0,-1,0],"release":0.2})"));
        QCOMPARE(SceneReader::read(SceneWriter::write(scene)), scene);
    }

    void badComponentsNameTheirPath()
    {
        const auto colourError = [&](const QByteArray& colour) {
            return readError(drivenScene(m_wav, colour));
        };
        QCOMPARE(colourError(R"({"audio": "low", "min": [1, 2, 0, 1], "max": [0, 0, 1, 1]})"),
                 QStringLiteral("sources[0].color.min[1]: must be in [0, 1] (is 2)"));
        QCOMPARE(colourError(R"({"audio": "low", "min": [1, 0, 0, 1], "max": [0, 0, 1]})"),
                 QStringLiteral("sources[0].color.max: must have 4 components (got 3)"));
        QCOMPARE(colourError(R"({"audio": "low", "min": [1, 0, "red", 1], "max": [0, 0, 1, 1]})"),
                 QStringLiteral("sources[0].color.min[2]: must be a number, not a string"));
        QCOMPARE(colourError(R"({"audio": "low", "min": 0.5, "max": [0, 0, 1, 1]})"),
                 QStringLiteral("sources[0].color.min: must be an array of 4 numbers, not a number"));
        QCOMPARE(
            colourError(R"({"audio": "low", "max": [0, 0, 1, 1]})"),
            QStringLiteral("sources[0].color.min: is missing (a driver of 4 components needs min and max)"));
        QCOMPARE(
            readError(
                drivenScene(m_wav, kColour, R"({"audio": "high", "min": [0, 0, 0], "max": [0, 1e9, 0]})")),
            QStringLiteral("forces[0].direction.max[1]: must be in [-1000000, 1000000] (is 1000000000)"));
    }

    // A particle born at step k has the driven colour of step k; the gravity's acceleration over
    // step k is the driven direction at k: both follow the envelope (red and down in the silence).
    void drivenColourAndDirectionFollowTheEnvelope()
    {
        const Scene scene = SceneReader::read(drivenScene(m_wav));
        const sim::Animation colour = baked(scene, scene.sources.front().animations.at("color"));
        const sim::Animation direction = baked(scene, scene.forces.front().animations.at("direction"));
        QCOMPARE(colour.components, 4);
        QCOMPARE(direction.components, 3);
        sim::World w = worldOf(scene);
        const double h = w.stepSeconds();
        int loud = 0;
        for (std::int64_t k = 0; k < 80 * 4; ++k) {
            const auto& p = w.particles();
            const std::size_t before = p.size();
            const float vy = before > 0 ? p.vy()[0] : 0.0f, vx = before > 0 ? p.vx()[0] : 0.0f;
            w.step();
            // The gravity of step k.
            const sim::AnimationValue d = direction.evaluate(static_cast<double>(k) / 4.0);
            if (before > 0) {
                QVERIFY2(std::abs((p.vx()[0] - vx) / h - d[0]) <= 1e-3 &&
                             std::abs((p.vy()[0] - vy) / h - d[1]) <= 1e-3,
                         qPrintable(QStringLiteral("step %1: dv/h (%2, %3), direction (%4, %5)")
                                        .arg(k)
                                        .arg((p.vx()[0] - vx) / h)
                                        .arg((p.vy()[0] - vy) / h)
                                        .arg(d[0])
                                        .arg(d[1])));
            }
            // The particles born at the end of step k, at step k + 1.
            const sim::AnimationValue c = colour.evaluate(static_cast<double>(k + 1) / 4.0);
            for (std::size_t i = before; i < p.size(); ++i)
                QVERIFY2(std::abs(p.r()[i] - c[0]) <= 1e-6 && std::abs(p.g()[i] - c[1]) <= 1e-6 &&
                             std::abs(p.b()[i] - c[2]) <= 1e-6,
                         qPrintable(QStringLiteral("step %1: (%2, %3, %4) vs (%5, %6, %7)")
                                        .arg(k + 1)
                                        .arg(p.r()[i])
                                        .arg(p.g()[i])
                                        .arg(p.b()[i])
                                        .arg(c[0])
                                        .arg(c[1])
                                        .arg(c[2])));
            loud += c[2] > 0.5;
        }
        QVERIFY2(loud >= 40, qPrintable(QString::number(loud))); // the swell turned the stream blue
        QCOMPARE(colour.evaluate(10.0), (sim::AnimationValue{1, 0, 0, 1})); // silence: min
        QCOMPARE(direction.evaluate(10.0), (sim::AnimationValue{0, -1, 0, 0}));
        QVERIFY(direction.evaluate(50.0)[0] > 2.0);
    }

    // Baked to keys in the document (what "Bake to keys" writes), the simulation is the same to
    // the bit as the live driver's; and it is the same on 1, 2 and 5 threads.
    void bakedKeysAndThreadsGiveTheSameSimulation()
    {
        const Scene live = SceneReader::read(drivenScene(m_wav));
        Scene keyed = live;
        for (auto& [key, a] : keyed.sources.front().animations)
            a = baked(live, a);
        for (auto& [key, a] : keyed.forces.front().animations)
            a = baked(live, a);
        keyed = SceneReader::read(SceneWriter::write(keyed)); // saved and opened again
        QVERIFY(!keyed.sources.front().animations.at("color").audio);
        QVERIFY(keyed.forces.front().animations.at("direction").keys.size() > 10);

        sim::World w1 = worldOf(live, 1), w2 = worldOf(live, 2), w5 = worldOf(live, 5),
                   k1 = worldOf(keyed, 1);
        for (const std::int64_t k : {40, 130, 250, 360}) {
            w1.advanceTo(k);
            w2.advanceTo(k);
            w5.advanceTo(k);
            k1.advanceTo(k);
            QCOMPARE(w2.stateHash(), w1.stateHash());
            QCOMPARE(w5.stateHash(), w1.stateHash());
            QCOMPARE(k1.stateHash(), w1.stateHash());
        }
    }
};

QTEST_GUILESS_MAIN(TestAudioVectorDrivers)
#include "test_audio_vector_drivers.moc"
