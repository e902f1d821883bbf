// The soundtrack on the command line (issue 28): `keyswarm audio` prints the analysis of a WAV the
// test wrote and refuses damaged files with one line; `render --video` muxes the sound, cut to the
// rendered range and starting at its time (ffprobe and ffmpeg read the video back); the manifest
// records it; a driver without a usable sound is exit 2 naming the field.

#include "cli_runner.h"
#include "sound_files.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>
#include <QTemporaryDir>

#include <sndfile.h>

#include <cmath>
#include <numbers>

namespace {

constexpr int kRate = 44'100;

/// `seconds` long: silence until `toneFrom`, then a 440 Hz tone at half amplitude; clicks (20 ms
/// of decaying noise) at `clicks`.
std::vector<float> sound(double seconds, double toneFrom, const std::vector<double>& clicks = {})
{
    std::vector<float> s(std::size_t(seconds * kRate), 0.0f);
    for (auto i = std::size_t(toneFrom * kRate); i < s.size(); ++i)
        s[i] = float(0.5 * std::sin(2.0 * std::numbers::pi * 440.0 * double(i) / kRate));
    for (double at : clicks) {
        std::uint32_t state = 99;
        for (std::size_t i = 0; i < std::size_t(0.02 * kRate); ++i) {
            state = state * 1664525u + 1013904223u;
            s[std::size_t(at * kRate) + i] +=
                float(0.9 * std::exp(-double(i) / (0.004 * kRate)) * (double(state >> 8) / double(1u << 24) * 2.0 - 1.0));
        }
    }
    return s;
}

/// A small document with a soundtrack `audio` (a settings.audio JSON object, or nothing) and a
/// turbulence of strength `strength`.
QByteArray documentJson(const QByteArray& audio, const QByteArray& strength = "1")
{
    return QByteArray(R"({"format": "keyswarm", "version": 2,
        "settings": {"durationFrames": 60, "fps": 30, "substeps": 2, "seed": 3, "width": 64, "height": 36)")
           + (audio.isEmpty() ? QByteArray() : ", \"audio\": " + audio) + R"(},
        "sources": [{"id": 1, "name": "ball", "shape": "ball", "radius": 0.5, "count": 200}],
        "forces": [{"id": 2, "kind": "turbulence", "name": "t", "strength": )" + strength + "}]}";
}

QString ffprobe()
{
    return QStandardPaths::findExecutable(QStringLiteral("ffprobe"));
}

/// `ffprobe -show_entries` of the first audio stream: {key: value}.
QMap<QString, QString> audioStream(const QString& video)
{
    QProcess p;
    p.start(ffprobe(), {"-v", "error", "-select_streams", "a:0", "-show_entries", "stream=codec_name,duration,start_time",
                        "-of", "default=noprint_wrappers=1", video});
    QMap<QString, QString> out;
    if (!p.waitForFinished(60000) || p.exitCode() != 0)
        return out;
    for (const QByteArray& line : p.readAllStandardOutput().split('\n'))
        if (const qsizetype eq = line.indexOf('='); eq > 0)
            out[QString::fromUtf8(line.left(eq))] = QString::fromUtf8(line.mid(eq + 1)).trimmed();
    return out;
}

/// The video's sound decoded to mono samples at kRate (ffmpeg), empty on failure.
std::vector<float> decodedSound(const QString& video, const QString& wav)
{
    QProcess p;
    p.start(QStandardPaths::findExecutable(QStringLiteral("ffmpeg")),
            {"-v", "error", "-y", "-i", video, "-vn", "-ac", "1", "-ar", QString::number(kRate), wav});
    if (!p.waitForFinished(60000) || p.exitCode() != 0)
        return {};
    SF_INFO info{};
    SNDFILE* f = sf_open(QFile::encodeName(wav).constData(), SFM_READ, &info);
    if (!f)
        return {};
    std::vector<float> s(std::size_t(info.frames));
    sf_readf_float(f, s.data(), info.frames);
    sf_close(f);
    return s;
}

/// Seconds until the sound first exceeds a quarter of full scale; -1 when it never does.
double firstLoud(const std::vector<float>& s)
{
    for (std::size_t i = 0; i < s.size(); ++i)
        if (std::abs(s[i]) > 0.25f)
            return double(i) / kRate;
    return -1.0;
}

} // namespace

class TestCliAudio : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;

    QString file(const QString& name) const { return m_dir.filePath(name); }

private slots:
    void analysisOfAWavTheTestWrote()
    {
        ks::testing::writeSound(file("clicks.wav"), sound(3.0, 2.0, {0.5, 1.0, 1.5}), kRate);
        const CliResult r = runKeyswarm({"audio", file("clicks.wav"), "--fps", "30", "--json"});
        KS_EXPECT_EXIT(r, 0);
        const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QCOMPARE(o.value("frames").toInt(), 90);
        QCOMPARE(o.value("fps").toDouble(), 30.0);
        const QJsonArray onsets = o.value("onsets").toArray();
        for (int expected : {15, 30, 45, 60}) {
            bool near = false;
            for (const QJsonValue& f : onsets)
                near |= std::abs(f.toInt() - expected) <= 1;
            QVERIFY2(near, qPrintable(QStringLiteral("no onset near %1: %2").arg(expected).arg(r.out.left(300))));
        }
        for (const char* band : {"envelope", "low", "mid", "high"})
            QCOMPARE(o.value(QLatin1String(band)).toArray().size(), 90);
        QVERIFY(o.value("envelope").toArray()[75].toDouble() > 0.5);  // the tone
        QCOMPARE(o.value("envelope").toArray()[5].toDouble(), 0.0);   // the silence before the click

        const CliResult text = runKeyswarm({"audio", file("clicks.wav"), "--fps", "30", "--offset", "10"});
        KS_EXPECT_EXIT(text, 0);
        const QStringList lines = text.out.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        QVERIFY(lines.size() == 6 + 100);
        QVERIFY2(lines[3].startsWith(QStringLiteral("onsets: ")), qPrintable(lines[3]));
        QCOMPARE(lines[5], QStringLiteral("frame envelope low mid high"));
        QCOMPARE(lines[6], QStringLiteral("0 0.0000 0.0000 0.0000 0.0000"));
    }

    // A steady tone has no beat: aubio's tracker ticks on it with no confidence, so no beats and
    // no tempo; the confidence is printed.
    void aSteadyToneHasNoBeats()
    {
        ks::testing::writeSound(file("tone.wav"), sound(6.0, 0.0), kRate);
        const CliResult r = runKeyswarm({"audio", file("tone.wav"), "--json"});
        KS_EXPECT_EXIT(r, 0);
        const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QVERIFY(o.contains("tempoConfidence"));
        QVERIFY2(o.value("tempoConfidence").toDouble() < 0.1, qPrintable(r.out.left(300)));
        QCOMPARE(o.value("beats").toArray().size(), 0);
        QCOMPARE(o.value("tempo").toDouble(), 0.0);
        const CliResult text = runKeyswarm({"audio", file("tone.wav")});
        KS_EXPECT_EXIT(text, 0);
        QVERIFY2(text.out.contains(QStringLiteral("\ntempo: 0.00 bpm (confidence 0.0")), qPrintable(text.out.left(300)));
        QVERIFY(text.out.contains(QStringLiteral("\nbeats: none\n")));
    }

    void damagedFilesAreOneLineAndExitTwo()
    {
        ks::testing::writeSound(file("good.wav"), sound(1.0, 0.0), kRate);
        QFile::copy(file("good.wav"), file("cut.wav"));
        QFile(file("cut.wav")).resize(44 + 1000); // truncated: the samples it has
        writeAll(file("empty.wav"), {});
        writeAll(file("text.wav"), QByteArray(400, 'a'));
        QFile::copy(file("good.wav"), file("sound.flac")); // a WAV named .flac: the bytes decide
        // 10 h at 192 kHz, as a header says (a sparse file): refused before a sample is read.
        ks::testing::writeSound(file("long.wav"), std::vector<float>(1000), 192'000);
        {
            QFile f(file("long.wav"));
            QVERIFY(f.open(QIODevice::ReadWrite));
            const qint64 data = qint64(10) * 3600 * 192'000 * 2;
            QVERIFY(f.resize(44 + data));
            QVERIFY(f.seek(40));
            const quint32 size = 0xFFFFFFF0u;
            const char bytes[4] = {char(size & 0xff), char((size >> 8) & 0xff), char((size >> 16) & 0xff), char(size >> 24)};
            f.write(bytes, 4);
        }
        KS_EXPECT_EXIT(runKeyswarm({"audio", file("cut.wav")}), 0);
        KS_EXPECT_EXIT(runKeyswarm({"audio", file("sound.flac"), "--json"}), 0);
        for (const char* name : {"empty.wav", "text.wav", "long.wav", "missing.wav"}) {
            const CliResult r = runKeyswarm({"audio", file(QLatin1String(name))});
            KS_EXPECT_EXIT(r, 2);
            QVERIFY2(r.err.trimmed().count(QLatin1Char('\n')) == 0 && r.err.startsWith(QStringLiteral("keyswarm: ") + file(QLatin1String(name))),
                     qPrintable(r.err));
            QVERIFY(r.out.isEmpty());
        }
        const CliResult badFps = runKeyswarm({"audio", file("good.wav"), "--fps", "0"});
        KS_EXPECT_EXIT(badFps, 2);
        QVERIFY2(badFps.err.startsWith(QStringLiteral("keyswarm: --fps: ")), qPrintable(badFps.err));
        KS_EXPECT_EXIT(runKeyswarm({"audio"}), 2);
    }

    void theVideoCarriesTheSoundOfItsRange_data()
    {
        QTest::addColumn<QString>("frames");
        QTest::addColumn<int>("offset");
        QTest::addColumn<double>("toneAt"); // seconds into the video
        // The tone starts 0.5 s into the file; each video is 30 frames (1 s).
        QTest::newRow("from frame 0") << QStringLiteral("0-29") << 0 << 0.5;
        QTest::newRow("from frame 12") << QStringLiteral("12-41") << 0 << 0.1;
        QTest::newRow("sound from frame 9") << QStringLiteral("0-29") << 9 << 0.8;
    }

    void theVideoCarriesTheSoundOfItsRange()
    {
        if (ffprobe().isEmpty())
            QSKIP("ffprobe is not installed");
        QFETCH(QString, frames);
        QFETCH(int, offset);
        QFETCH(double, toneAt);
        ks::testing::writeSound(file("song.wav"), sound(4.0, 0.5), kRate);
        const QString doc = file(QStringLiteral("song%1.keyswarm").arg(QTest::currentDataTag()).remove(QLatin1Char(' ')));
        writeAll(doc, documentJson(QStringLiteral(R"({"file": "song.wav", "offsetFrames": %1})").arg(offset).toUtf8()));
        const QString out = file(QStringLiteral("out-%1").arg(QString(QTest::currentDataTag()).replace(QLatin1Char(' '), QLatin1Char('-'))));
        const QString video = QDir(out).filePath("v.mp4");
        const CliResult r = runKeyswarm({"render", doc, "-o", out, "--frames", frames, "--no-png", "--video", video, "--progress", "none"});
        KS_EXPECT_EXIT(r, 0);

        const QMap<QString, QString> stream = audioStream(video);
        QCOMPARE(stream.value("codec_name"), QStringLiteral("aac"));
        const double duration = stream.value("duration").toDouble();
        QVERIFY2(std::abs(duration - 1.0) <= 0.05, qPrintable(stream.value("duration"))); // 30 frames
        const double heard = firstLoud(decodedSound(video, QDir(out).filePath("back.wav")));
        QVERIFY2(std::abs(heard - toneAt) <= 1.0 / 30.0, qPrintable(QStringLiteral("tone at %1 s, expected %2").arg(heard).arg(toneAt)));

        const QJsonObject manifest = QJsonDocument::fromJson(readAll(QDir(out).filePath("manifest.json"))).object();
        const QJsonObject audio = manifest.value("audio").toObject();
        QCOMPARE(QFileInfo(audio.value("file").toString()).fileName(), QStringLiteral("song.wav"));
        QCOMPARE(audio.value("offsetFrames").toInt(), offset);
        QCOMPARE(audio.value("gain").toDouble(), 1.0);
    }

    // A PLY cache records the soundtrack (no video needed); a video drawn from it carries the same
    // sound as one rendered from the document, starting at the same time for the same range. A
    // sound gone by then is exit 2 naming it.
    void aVideoFromTheCacheCarriesTheSameSound()
    {
        if (ffprobe().isEmpty())
            QSKIP("ffprobe is not installed");
        QVERIFY(QDir(m_dir.path()).mkpath("shot"));
        const QString wav = file("shot/song.wav");
        ks::testing::writeSound(wav, sound(4.0, 0.5), kRate);
        const QString doc = file("shot/song.keyswarm");
        writeAll(doc, documentJson(R"({"file": "song.wav", "offsetFrames": 9, "gain": 0.5})"));
        const QString cache = file("shot-cache");
        KS_EXPECT_EXIT(runKeyswarm({"render", doc, "-o", cache, "--ply", "--no-png", "--progress", "none"}), 0);
        const QJsonObject manifest = QJsonDocument::fromJson(readAll(QDir(cache).filePath("manifest.json"))).object();
        QCOMPARE(manifest.value("audio").toObject().value("offsetFrames").toInt(), 9);

        const QString fromDoc = file("shot-doc/v.mp4"), fromCache = file("shot-drawn/v.mp4");
        KS_EXPECT_EXIT(runKeyswarm({"render", doc, "-o", file("shot-doc"), "--frames", "12-41", "--no-png", "--video",
                                    fromDoc, "--progress", "none"}),
                       0);
        const CliResult drawn = runKeyswarm({"render", "--from-cache", cache, "-o", file("shot-drawn"), "--frames", "12-41",
                                             "--no-png", "--video", fromCache, "--progress", "none"});
        KS_EXPECT_EXIT(drawn, 0);
        for (const QString& video : {fromDoc, fromCache}) {
            const QMap<QString, QString> stream = audioStream(video);
            QCOMPARE(stream.value("codec_name"), QStringLiteral("aac"));
            QVERIFY2(std::abs(stream.value("duration").toDouble() - 1.0) <= 0.05, qPrintable(stream.value("duration")));
        }
        // The tone starts at scene frame 9 + 15 = 24: 12 frames into both videos.
        const std::vector<float> a = decodedSound(fromDoc, file("shot-doc/back.wav"));
        const std::vector<float> b = decodedSound(fromCache, file("shot-drawn/back.wav"));
        // At gain 0.5 the tone's peak is 0.25: the first sample above a tenth.
        auto firstHeard = [](const std::vector<float>& s) {
            for (std::size_t i = 0; i < s.size(); ++i)
                if (std::abs(s[i]) > 0.1f)
                    return double(i) / kRate;
            return -1.0;
        };
        QVERIFY2(std::abs(firstHeard(a) - 0.4) <= 1.0 / 30.0, qPrintable(QString::number(firstHeard(a))));
        QVERIFY2(std::abs(firstHeard(b) - firstHeard(a)) <= 0.002, qPrintable(QString::number(firstHeard(b))));
        const QJsonObject again = QJsonDocument::fromJson(readAll(file("shot-drawn/manifest.json"))).object();
        QCOMPARE(again.value("audio").toObject(), manifest.value("audio").toObject());

        QVERIFY(QFile::remove(wav));
        const CliResult gone = runKeyswarm({"render", "--from-cache", cache, "-o", file("shot-gone"), "--frames", "12-20",
                                            "--no-png", "--video", file("shot-gone/v.mp4"), "--progress", "none"});
        KS_EXPECT_EXIT(gone, 2);
        QVERIFY2(gone.err.contains(wav + QStringLiteral(": no such file")) && gone.err.trimmed().count(QLatin1Char('\n')) == 0,
                 qPrintable(gone.err));
        QVERIFY(!QFileInfo::exists(file("shot-gone/v.mp4")));
        // Without a video the sound is not needed.
        KS_EXPECT_EXIT(runKeyswarm({"render", "--from-cache", cache, "-o", file("shot-silent"), "--frames", "12-13",
                                    "--progress", "none"}),
                       0);
    }

    void aMissingSoundIsTheDocumentsError()
    {
        const QString doc = file("missing.keyswarm");
        writeAll(doc, documentJson(R"({"file": "nowhere.wav"})"));
        const CliResult video = runKeyswarm({"render", doc, "-o", file("out-missing"), "--frames", "0-1", "--video", file("out-missing/v.mp4")});
        KS_EXPECT_EXIT(video, 2);
        QVERIFY2(video.err.contains(QStringLiteral("settings.audio.file: ")) && video.err.contains(QStringLiteral("no such file")),
                 qPrintable(video.err));
        // Without a driver or a video the sound is not needed.
        KS_EXPECT_EXIT(runKeyswarm({"render", doc, "-o", file("out-silent"), "--frames", "0-1", "--progress", "none"}), 0);

        const QString driven = file("driven.keyswarm");
        writeAll(driven, documentJson({}, R"({"audio": "low", "max": 2})"));
        const CliResult r = runKeyswarm({"validate", driven});
        KS_EXPECT_EXIT(r, 2);
        QVERIFY2(r.err.contains(QStringLiteral("forces[0].strength: follows the soundtrack, but the document has none")), qPrintable(r.err));
        QCOMPARE(r.err.trimmed().count(QLatin1Char('\n')), 0);
    }
};

QTEST_GUILESS_MAIN(TestCliAudio)
#include "test_cli_audio.moc"
