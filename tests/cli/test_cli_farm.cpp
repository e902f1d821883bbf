// keyswarm render on a render farm: --progress json (one object per finished frame and a summary),
// --stats (every keyframe's diagnostics as JSON), and the particle cache: frames rendered with
// --from-cache from the PLY files are byte-identical to frames rendered from the document, also
// when chunks render in parallel; a damaged cache is refused with status 2 naming the file.

#include "cli_runner.h"
#include "document/scene.h"
#include "document/scene_reader.h"
#include "render/export_manifest.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>
#include <optional>

namespace {

constexpr std::int64_t kFirst = 100; // letter-s: the "S" arrives at 105 while sprites shrink
constexpr std::int64_t kLast = 107;

bool writeAll(const QString& path, const QByteArray& bytes)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write(bytes) == bytes.size();
}

std::optional<ks::render::ExportManifest> readManifest(const QString& dir)
{
    QString error;
    auto manifest = ks::render::ExportManifest::fromJson(
        QJsonDocument::fromJson(readAll(QDir(dir).filePath(QStringLiteral("manifest.json")))).object(),
        &error);
    if (!manifest)
        qWarning("manifest: %s", qPrintable(error));
    return manifest;
}

/// Copies the files of `from` (no subfolders) into a new folder `to`.
bool copyFolder(const QString& from, const QString& to)
{
    if (!QDir().mkpath(to))
        return false;
    for (const QString& name : QDir(from).entryList(QDir::Files))
        if (!QFile::copy(QDir(from).filePath(name), QDir(to).filePath(name)))
            return false;
    return true;
}

/// The JSON objects among the lines of `text` (lines that start with '{').
QList<QJsonObject> jsonLines(const QString& text)
{
    QList<QJsonObject> objects;
    for (const QString& line : text.split(QLatin1Char('\n')))
        if (line.startsWith(QLatin1Char('{')))
            objects << QJsonDocument::fromJson(line.toUtf8()).object();
    return objects;
}

} // namespace

class TestCliFarm : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_tmp;
    QString m_cache; // letter-s kFirst-kLast at 160x90 with --ply --progress json --stats
    CliResult m_cacheRun;

    QString path(const QString& name) const { return m_tmp.filePath(name); }

    /// A copy of the cache to damage.
    QString cacheCopy(const QString& name)
    {
        const QString dir = path(name);
        return copyFolder(m_cache, dir) ? dir : QString();
    }

    void expectBadCache(const QString& cache, const QStringList& extra, const QStringList& needles,
                        bool nothingWritten = true)
    {
        const QString out = cache + QStringLiteral("-out");
        const CliResult r = runKeyswarm(QStringList{QStringLiteral("render"), QStringLiteral("--from-cache"),
                                                    cache, QStringLiteral("-o"), out} +
                                        extra);
        KS_EXPECT_EXIT(r, 2);
        for (const QString& needle : needles)
            QVERIFY2(r.err.contains(needle),
                     qPrintable(QStringLiteral("'%1' not in: %2").arg(needle, r.err)));
        if (nothingWritten)
            QVERIFY2(!QFileInfo::exists(out), "refused before anything was written");
    }

private slots:
    void initTestCase()
    {
        QVERIFY(QFile::exists(keyswarmExe()));
        QVERIFY(m_tmp.isValid());
        m_cache = path(QStringLiteral("cache"));
        m_cacheRun =
            runKeyswarm({QStringLiteral("render"), example(QStringLiteral("letter-s")), QStringLiteral("-o"),
                         m_cache, QStringLiteral("--size"), QStringLiteral("160x90"),
                         QStringLiteral("--frames"), QStringLiteral("%1-%2").arg(kFirst).arg(kLast),
                         QStringLiteral("--ply"), QStringLiteral("--threads"), QStringLiteral("2"),
                         QStringLiteral("--progress"), QStringLiteral("json"), QStringLiteral("--stats")});
        KS_EXPECT_EXIT(m_cacheRun, 0);
    }

    void progressJsonHasOneLinePerFrameAndASummary()
    {
        const QList<QJsonObject> lines = jsonLines(m_cacheRun.err);
        const std::int64_t total = kLast - kFirst + 1;
        QCOMPARE(lines.size(), qsizetype(total + 1));
        double elapsed = 0.0;
        for (std::int64_t i = 0; i < total; ++i) {
            const QJsonObject& o = lines[i];
            QCOMPARE(o.keys(), (QStringList{"done", "elapsed_s", "eta_s", "frame", "total"}));
            QCOMPARE(o["frame"].toInteger(), qint64(kFirst + i));
            QCOMPARE(o["done"].toInteger(), qint64(i + 1)); // the first report is a finished frame
            QCOMPARE(o["total"].toInteger(), qint64(total));
            QVERIFY(o["elapsed_s"].toDouble() >= elapsed);
            elapsed = o["elapsed_s"].toDouble();
            QVERIFY(o["eta_s"].toDouble() >= 0.0);
        }
        QCOMPARE(lines[total - 1]["eta_s"].toDouble(), 0.0);
        const QJsonObject& summary = lines.back();
        QCOMPARE(summary["status"].toString(), QStringLiteral("ok"));
        QCOMPARE(summary["exit_code"].toInt(-1), 0);
        QCOMPARE(summary["done"].toInteger(), qint64(total));
        QCOMPARE(summary["total"].toInteger(), qint64(total));
        QVERIFY(summary["message"].toString().contains(m_cache));
        // The keys come in a fixed order, so a line-oriented farm manager can match them too.
        QVERIFY2(
            m_cacheRun.err.contains(QStringLiteral("{\"frame\":%1,\"done\":1,\"total\":%2,\"elapsed_s\":")
                                        .arg(kFirst)
                                        .arg(total)),
            qPrintable(m_cacheRun.err));
        // Nothing but JSON on stderr.
        for (const QString& line : m_cacheRun.err.trimmed().split(QLatin1Char('\n')))
            QVERIFY2(line.startsWith(QLatin1Char('{')), qPrintable(line));
    }

    void progressNoneIsSilent()
    {
        const CliResult r =
            runKeyswarm({QStringLiteral("render"), example(QStringLiteral("letter-s")), QStringLiteral("-o"),
                         path(QStringLiteral("silent")), QStringLiteral("--size"), QStringLiteral("32x18"),
                         QStringLiteral("--frames"), QStringLiteral("0-1"), QStringLiteral("--progress"),
                         QStringLiteral("none")});
        KS_EXPECT_EXIT(r, 0);
        QVERIFY2(r.err.isEmpty(), qPrintable(r.err));
        QVERIFY(r.out.isEmpty());
    }

    void statsListEveryKeyframe()
    {
        QJsonParseError error;
        const QJsonDocument doc = QJsonDocument::fromJson(m_cacheRun.out.toUtf8(), &error);
        QVERIFY2(doc.isObject(), qPrintable(error.errorString() + QStringLiteral(": ") + m_cacheRun.out));
        const QJsonObject stats = doc.object();
        QCOMPARE(stats["scene"].toString(), QStringLiteral("letter-s.keyswarm"));
        QCOMPARE(stats["firstFrame"].toInteger(), qint64(kFirst));
        QCOMPARE(stats["lastFrame"].toInteger(), qint64(kLast));
        const ks::doc::Scene scene = ks::doc::SceneReader::readFile(example(QStringLiteral("letter-s")));
        const QJsonArray keyframes = stats["keyframes"].toArray();
        QCOMPARE(keyframes.size(), qsizetype(scene.keyframes.size()));
        const QStringList fields{
            "acceptanceRate", "candidates", "evaluations",     "maxAttemptsUsed", "meanAttempts",
            "meanG",          "minG",       "obstacleEntries", "replacements",    "velocityChangeP99",
            "velocitySamples"};
        bool sawPosition = false;
        for (qsizetype i = 0; i < keyframes.size(); ++i) {
            const QJsonObject k = keyframes[i].toObject();
            const ks::doc::Keyframe& expected = scene.keyframes[static_cast<std::size_t>(i)];
            QCOMPARE(k["id"].toInteger(), static_cast<qint64>(expected.id));
            QCOMPARE(k["name"].toString(), QString::fromStdString(expected.name));
            QCOMPARE(k["plausibility"].toBool(true), expected.plausibility.enabled);
            if (k["kind"].toString() != QLatin1String("position")) {
                QVERIFY2(k["diagnostics"].isNull() || k["diagnostics"].isObject(),
                         qPrintable(k["kind"].toString()));
                continue;
            }
            sawPosition = true;
            const QJsonObject d = k["diagnostics"].toObject();
            QStringList keys = d.keys();
            QCOMPARE(keys, fields);
            // Without plausibility nothing is evaluated, but the path smoothness is measured.
            QCOMPARE(d["evaluations"].toInteger(-1), qint64(0));
            QVERIFY(d["velocitySamples"].toInteger() > 0);
            QVERIFY(d["velocityChangeP99"].toDouble() > 0.0);
        }
        QVERIFY(sawPosition);
    }

    void fromCacheIsByteIdentical()
    {
        const auto cache = readManifest(m_cache);
        QVERIFY(cache);
        QVERIFY(cache->camera && cache->look);
        // Two chunks at the same time, as two farm machines would run them.
        const QString chunkA = path(QStringLiteral("chunk-a"));
        const QString chunkB = path(QStringLiteral("chunk-b"));
        QProcess a, b;
        for (QProcess* p : {&a, &b})
            p->setProcessEnvironment(headlessEnvironment());
        a.start(keyswarmExe(),
                {QStringLiteral("render"), QStringLiteral("--from-cache"), m_cache, QStringLiteral("-o"),
                 chunkA, QStringLiteral("--frames"), QStringLiteral("%1-%2").arg(kFirst).arg(kFirst + 3),
                 QStringLiteral("--threads"), QStringLiteral("1")});
        b.start(keyswarmExe(),
                {QStringLiteral("render"), QStringLiteral("--from-cache"), m_cache, QStringLiteral("-o"),
                 chunkB, QStringLiteral("--frames"), QStringLiteral("%1-%2").arg(kFirst + 4).arg(kLast),
                 QStringLiteral("--progress"), QStringLiteral("json")});
        for (QProcess* p : {&a, &b}) {
            QVERIFY(p->waitForFinished(240000));
            QVERIFY2(p->exitStatus() == QProcess::NormalExit && p->exitCode() == 0,
                     p->readAllStandardError().constData());
        }
        std::int64_t compared = 0;
        for (const QString& chunk : {chunkA, chunkB}) {
            const auto m = readManifest(chunk);
            QVERIFY(m);
            QVERIFY(m->complete);
            QCOMPARE(m->sceneHash, cache->sceneHash);
            QCOMPARE(m->scene, cache->scene);
            QCOMPARE(m->keyframes.size(), cache->keyframes.size());
            QCOMPARE(m->width, 160);
            for (const ks::render::ManifestFrame& f : m->frames) {
                const QByteArray drawn = readAll(QDir(chunk).filePath(f.png));
                QVERIFY(!drawn.isEmpty());
                QVERIFY2(drawn == readAll(QDir(m_cache).filePath(f.png)),
                         qPrintable(chunk + QLatin1Char('/') + f.png));
                QCOMPARE(f.particleCount,
                         cache->frames[static_cast<std::size_t>(f.frame - kFirst)].particleCount);
                ++compared;
            }
        }
        QCOMPARE(compared, kLast - kFirst + 1);

        // Without --frames the whole cache is drawn; a cache rendered again is a cache too.
        const QString again = path(QStringLiteral("again"));
        const CliResult r = runKeyswarm({QStringLiteral("render"), QStringLiteral("--from-cache"), m_cache,
                                         QStringLiteral("-o"), again, QStringLiteral("--ply")});
        KS_EXPECT_EXIT(r, 0);
        const auto m = readManifest(again);
        QVERIFY(m);
        QCOMPARE(m->frames.size(), cache->frames.size());
        for (const ks::render::ManifestFrame& f : m->frames)
            for (const QString& name : {f.png, f.ply})
                QVERIFY2(readAll(QDir(again).filePath(name)) == readAll(QDir(m_cache).filePath(name)),
                         qPrintable(name));
    }

    void missingPlyIsRefused()
    {
        const QString cache = cacheCopy(QStringLiteral("missing"));
        QVERIFY(!cache.isEmpty());
        const QString gone = QDir(cache).filePath(QStringLiteral("frame_0103.ply"));
        QVERIFY(QFile::remove(gone));
        expectBadCache(cache, {}, {gone, QStringLiteral("no such file")});
        // A chunk that does not need that frame still renders.
        const CliResult r = runKeyswarm({QStringLiteral("render"), QStringLiteral("--from-cache"), cache,
                                         QStringLiteral("-o"), path(QStringLiteral("missing-ok")),
                                         QStringLiteral("--frames"), QStringLiteral("104-105")});
        KS_EXPECT_EXIT(r, 0);
    }

    void truncatedPlyIsRefused()
    {
        const QString cache = cacheCopy(QStringLiteral("truncated"));
        QVERIFY(!cache.isEmpty());
        const QString ply = QDir(cache).filePath(QStringLiteral("frame_0106.ply"));
        const QByteArray bytes = readAll(ply);
        QVERIFY(writeAll(ply, bytes.left(bytes.size() / 2)));
        expectBadCache(cache, {}, {ply, QStringLiteral("truncated")});
    }

    void wrongCountIsRefused()
    {
        const QString cache = cacheCopy(QStringLiteral("count"));
        QVERIFY(!cache.isEmpty());
        const QString manifestPath = QDir(cache).filePath(QStringLiteral("manifest.json"));
        QJsonObject json = QJsonDocument::fromJson(readAll(manifestPath)).object();
        QJsonArray frames = json["frames"].toArray();
        QJsonObject second = frames[1].toObject();
        second["particleCount"] = second["particleCount"].toInteger() + 1;
        frames[1] = second;
        json["frames"] = frames;
        QVERIFY(writeAll(manifestPath, QJsonDocument(json).toJson()));
        expectBadCache(cache, {},
                       {QDir(cache).filePath(QStringLiteral("frame_0101.ply")), QStringLiteral("particles")});
    }

    void damagedHeaderIsRefusedWhileRendering()
    {
        // Same size, different property: only reading the file finds it, after earlier frames.
        const QString cache = cacheCopy(QStringLiteral("header"));
        QVERIFY(!cache.isEmpty());
        const QString ply = QDir(cache).filePath(QStringLiteral("frame_0102.ply"));
        QByteArray bytes = readAll(ply);
        QVERIFY(bytes.contains("property float opacity\n"));
        bytes.replace("property float opacity\n", "property float opacitx\n");
        QVERIFY(writeAll(ply, bytes));
        expectBadCache(cache, {}, {ply, QStringLiteral("not a Keyswarm particle cache")}, false);
        const auto m = readManifest(cache + QStringLiteral("-out"));
        QVERIFY(m);
        QVERIFY(!m->complete);
        QCOMPARE(m->frames.size(), std::size_t(2)); // frames 100 and 101 are whole
    }

    void framesOutsideTheCacheAreRefused()
    {
        expectBadCache(m_cache, {QStringLiteral("--frames"), QStringLiteral("95-101")},
                       {QDir(m_cache).filePath(QStringLiteral("manifest.json")), QStringLiteral("frame 95"),
                        QStringLiteral("%1-%2").arg(kFirst).arg(kLast)});
    }

    void cacheWithoutRenderSettingsIsRefused()
    {
        const QString cache = cacheCopy(QStringLiteral("old"));
        QVERIFY(!cache.isEmpty());
        const QString manifestPath = QDir(cache).filePath(QStringLiteral("manifest.json"));
        QJsonObject json = QJsonDocument::fromJson(readAll(manifestPath)).object();
        json.remove(QStringLiteral("camera"));
        QVERIFY(writeAll(manifestPath, QJsonDocument(json).toJson()));
        expectBadCache(cache, {}, {manifestPath, QStringLiteral("camera")});
        QVERIFY(writeAll(manifestPath, "{ not json"));
        expectBadCache(cache, {}, {manifestPath, QStringLiteral("not a JSON object")});
    }

    void outputIntoTheCacheIsRefused()
    {
        const CliResult r = runKeyswarm({QStringLiteral("render"), QStringLiteral("--from-cache"), m_cache,
                                         QStringLiteral("-o"), m_cache + QStringLiteral("/.")});
        KS_EXPECT_EXIT(r, 2);
        QVERIFY2(r.err.contains(QLatin1String("cache folder itself")), qPrintable(r.err));
        QVERIFY(readManifest(m_cache)->complete);
    }
};

QTEST_GUILESS_MAIN(TestCliFarm)
#include "test_cli_farm.moc"
