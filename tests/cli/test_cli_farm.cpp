// keyswarm render on a render farm: --progress json (one object per finished frame and a summary),
// --stats (every keyframe's diagnostics as JSON), and the particle cache: frames rendered with
// --from-cache from the PLY files are byte-identical to frames rendered from the document, also
// when chunks render in parallel; a damaged cache is refused with status 2 naming the file.
// `keyswarm farm slurm` writes the Slurm job scripts of a shot; here they run under bash as Slurm
// would run them (the array's tasks at the same time), and `farm finish` must merge the chunks
// into the manifest a single render writes, or name what is missing. test_farm_slurm.sh submits
// them to a real Slurm cluster.

#include "cli_runner.h"
#include "document/scene.h"
#include "document/scene_reader.h"
#include "render/export_manifest.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>
#include <functional>
#include <memory>
#include <optional>
#include <sys/stat.h>
#include <vector>

namespace {

constexpr std::int64_t kFirst = 100; // letter-s: the "S" arrives at 105 while sprites shrink
constexpr std::int64_t kLast = 107;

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

/// Runs `script` with bash and `environment` added; the result as runKeyswarm gives it.
CliResult runScript(const QString& script, const QMap<QString, QString>& environment = {})
{
    QProcess process;
    QProcessEnvironment env = headlessEnvironment();
    for (auto it = environment.begin(); it != environment.end(); ++it)
        env.insert(it.key(), it.value());
    process.setProcessEnvironment(env);
    process.start(QStringLiteral("bash"), {script});
    CliResult result;
    result.crashed = !process.waitForFinished(240000) || process.exitStatus() != QProcess::NormalExit;
    result.exitCode = process.exitCode();
    result.out = QString::fromLocal8Bit(process.readAllStandardOutput());
    result.err = QString::fromLocal8Bit(process.readAllStandardError());
    return result;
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

    /// Runs the array's `count` tasks of `script` at the same time, as Slurm would.
    void runArrayTasks(const QString& script, int count)
    {
        std::vector<std::unique_ptr<QProcess>> tasks;
        for (int task = 0; task < count; ++task) {
            auto& p = tasks.emplace_back(std::make_unique<QProcess>());
            QProcessEnvironment env = headlessEnvironment();
            env.insert(QStringLiteral("SLURM_ARRAY_TASK_ID"), QString::number(task));
            p->setProcessEnvironment(env);
            p->start(QStringLiteral("bash"), {script});
        }
        for (auto& p : tasks) {
            QVERIFY(p->waitForFinished(240000));
            QVERIFY2(p->exitStatus() == QProcess::NormalExit && p->exitCode() == 0,
                     p->readAllStandardError().constData());
        }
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

    void aCameraMoveIsDrawnAgainFromTheCache()
    {
        // letter-s through a perspective camera that moves over the cached frames: the manifest
        // records each frame's camera, and the frames drawn from the cache are the same bytes.
        QJsonObject doc = QJsonDocument::fromJson(readAll(example(QStringLiteral("letter-s")))).object();
        QJsonObject settings = doc.value("settings").toObject();
        settings["camera"] = QJsonObject{
            {"position", QJsonArray{0.0, 0.0, 3.0}},
            {"keys", QJsonArray{QJsonObject{{"frame", static_cast<qint64>(kFirst)}, {"position", QJsonArray{-1.0, 0.5, 2.8}},
                                            {"target", QJsonArray{0.0, 0.0, 0.0}}},
                                QJsonObject{{"frame", static_cast<qint64>(kLast)}, {"position", QJsonArray{1.0, 0.2, 2.5}},
                                            {"target", QJsonArray{0.1, 0.0, 0.0}}, {"fov", 30.0}}}}};
        doc["settings"] = settings;
        const QString scene = path(QStringLiteral("camera-move.keyswarm"));
        QVERIFY(writeAll(scene, QJsonDocument(doc).toJson()));
        const QString cache = path(QStringLiteral("camera-move-cache"));
        const CliResult rendered =
            runKeyswarm({QStringLiteral("render"), scene, QStringLiteral("-o"), cache, QStringLiteral("--size"),
                         QStringLiteral("160x90"), QStringLiteral("--frames"),
                         QStringLiteral("%1-%2").arg(kFirst).arg(kLast), QStringLiteral("--ply")});
        KS_EXPECT_EXIT(rendered, 0);
        const auto m = readManifest(cache);
        QVERIFY(m);
        QCOMPARE(m->frames.size(), static_cast<std::size_t>(kLast - kFirst + 1));
        for (const ks::render::ManifestFrame& f : m->frames)
            QVERIFY(f.view3d);
        QVERIFY(m->frames.front().view3d->position != m->frames.back().view3d->position);
        const QString again = path(QStringLiteral("camera-move-again"));
        const CliResult drawn =
            runKeyswarm({QStringLiteral("render"), QStringLiteral("--from-cache"), cache, QStringLiteral("-o"), again});
        KS_EXPECT_EXIT(drawn, 0);
        for (const ks::render::ManifestFrame& f : m->frames)
            QVERIFY2(readAll(QDir(again).filePath(f.png)) == readAll(QDir(cache).filePath(f.png)), qPrintable(f.png));
        QVERIFY(readAll(QDir(cache).filePath(m->frames.front().png)) !=
                readAll(QDir(m_cache).filePath(m->frames.front().png)));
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

    void farmSlurmDryRunPrintsTheScripts()
    {
        const QString dir = path(QStringLiteral("dry"));
        const CliResult r =
            runKeyswarm({QStringLiteral("farm"), QStringLiteral("slurm"), example(QStringLiteral("letter-s")),
                         QStringLiteral("-o"), dir, QStringLiteral("--chunk"), QStringLiteral("3"),
                         QStringLiteral("--frames"), QStringLiteral("%1-%2").arg(kFirst).arg(kLast),
                         QStringLiteral("--size"), QStringLiteral("160x90"), QStringLiteral("--threads"),
                         QStringLiteral("2"), QStringLiteral("--partition"), QStringLiteral("render.gpu"),
                         QStringLiteral("--dry-run")});
        KS_EXPECT_EXIT(r, 0);
        QVERIFY2(!QFileInfo::exists(dir), "a dry run writes nothing");
        const QString exe = QFileInfo(keyswarmExe()).canonicalFilePath();
        const QString slurm = dir + QStringLiteral("/slurm/");
        QStringList scripts = r.out.split(QStringLiteral("==> "), Qt::SkipEmptyParts);
        QCOMPARE(scripts.size(), qsizetype(3));
        const QStringList names{QStringLiteral("simulate"), QStringLiteral("render"),
                                QStringLiteral("finish")};
        for (qsizetype i = 0; i < 3; ++i) {
            const QString& text = scripts[i];
            QVERIFY2(text.startsWith(slurm + names[i] + QStringLiteral(".sh <==\n#!/bin/bash\n")),
                     qPrintable(text));
            for (const QString& line :
                 {QStringLiteral("#SBATCH --job-name=keyswarm-%1-letter-s\n").arg(names[i]),
                  QStringLiteral("#SBATCH --partition=render.gpu\n"),
                  QStringLiteral("#SBATCH --cpus-per-task=%1\n").arg(i == 2 ? 1 : 2),
                  QStringLiteral("#SBATCH --chdir=%1\n").arg(dir),
                  QStringLiteral("#SBATCH --output=%1logs/%2-%3.log\n")
                      .arg(slurm, names[i], i == 1 ? QStringLiteral("%A_%a") : QStringLiteral("%j")),
                  QStringLiteral("\nset -euo pipefail\n"), QStringLiteral("\nexec '%1' ").arg(exe)})
                QVERIFY2(text.contains(line), qPrintable(line + QStringLiteral(" not in:\n") + text));
            // Every #SBATCH line comes before the first command, or sbatch ignores it.
            QVERIFY(text.lastIndexOf(QStringLiteral("#SBATCH")) < text.indexOf(QStringLiteral("set -euo")));
            QCOMPARE(text.contains(QStringLiteral("#SBATCH --kill-on-invalid-dep=yes\n")), i > 0);
        }
        QVERIFY2(scripts[0].contains(
                     QStringLiteral(" render '%1' -o '%2/cache' --ply --no-png --frames 100-107 "
                                    "--size 160x90 --threads 2\n")
                         .arg(QFileInfo(example(QStringLiteral("letter-s"))).absoluteFilePath(), dir)),
                 qPrintable(scripts[0]));
        QVERIFY2(scripts[1].contains(QStringLiteral("#SBATCH --array=0-2\n")), qPrintable(scripts[1]));
        QVERIFY2(scripts[1].contains(QStringLiteral("chunks=(100-102 103-105 106-107)\n")),
                 qPrintable(scripts[1]));
        QVERIFY2(scripts[1].contains(QStringLiteral(" render --from-cache '%1/cache' -o '%1/frames' --frames "
                                                    "\"$frames\" --chunk-manifest --threads 2\n")
                                         .arg(dir)),
                 qPrintable(scripts[1]));
        QVERIFY2(scripts[2].contains(QStringLiteral(" farm finish '%1'\n").arg(dir)), qPrintable(scripts[2]));

        // Without --partition there is no partition line; the default is one thread.
        const CliResult plain =
            runKeyswarm({QStringLiteral("farm"), QStringLiteral("slurm"), example(QStringLiteral("letter-s")),
                         QStringLiteral("-o"), dir, QStringLiteral("--chunk"), QStringLiteral("50"),
                         QStringLiteral("--dry-run")});
        KS_EXPECT_EXIT(plain, 0);
        QVERIFY(!plain.out.contains(QStringLiteral("--partition")));
        QVERIFY(plain.out.contains(QStringLiteral("#SBATCH --cpus-per-task=1\n")));
        // The whole scene (letter-s: frames 0-209) in chunks of 50.
        QVERIFY2(plain.out.contains(QStringLiteral("--ply --no-png --frames 0-209 --threads 1\n")),
                 qPrintable(plain.out));
        QVERIFY(plain.out.contains(QStringLiteral("#SBATCH --array=0-4\n")));
        QVERIFY(plain.out.contains(QStringLiteral("chunks=(0-49 50-99 100-149 150-199 200-209)\n")));
    }

    void farmScriptsRenderTheShot()
    {
        const QString dir = path(QStringLiteral("farm"));
        const CliResult r =
            runKeyswarm({QStringLiteral("farm"), QStringLiteral("slurm"), example(QStringLiteral("letter-s")),
                         QStringLiteral("-o"), dir, QStringLiteral("--chunk"), QStringLiteral("3"),
                         QStringLiteral("--frames"), QStringLiteral("%1-%2").arg(kFirst).arg(kLast),
                         QStringLiteral("--size"), QStringLiteral("160x90")});
        KS_EXPECT_EXIT(r, 0);
        const QString slurm = dir + QStringLiteral("/slurm/");
        QVERIFY2(r.out.contains(QStringLiteral("sbatch --parsable '%1simulate.sh'").arg(slurm)),
                 qPrintable(r.out));
        QVERIFY(
            r.out.contains(QStringLiteral("--dependency=afterok:${simulate%%;*} '%1render.sh'").arg(slurm)));
        QVERIFY(
            r.out.contains(QStringLiteral("--dependency=afterok:${render%%;*} '%1finish.sh'").arg(slurm)));
        for (const QString& name :
             {QStringLiteral("simulate.sh"), QStringLiteral("render.sh"), QStringLiteral("finish.sh")})
            QVERIFY(QFileInfo(slurm + name).isExecutable());
        QVERIFY(QFileInfo(slurm + QStringLiteral("logs")).isDir());

        // As Slurm runs them: the simulation, then the array's three tasks at once, then the finish.
        const CliResult simulated = runScript(slurm + QStringLiteral("simulate.sh"));
        KS_EXPECT_EXIT(simulated, 0);
        QVERIFY2(
            QDir(dir + QStringLiteral("/cache")).entryList({QStringLiteral("*.png")}, QDir::Files).isEmpty(),
            "--no-png: the cache holds no frames");
        QCOMPARE(
            QDir(dir + QStringLiteral("/cache")).entryList({QStringLiteral("*.ply")}, QDir::Files).size(),
            qsizetype(kLast - kFirst + 1));
        runArrayTasks(slurm + QStringLiteral("render.sh"), 3);
        if (QTest::currentTestFailed())
            return;
        const QString frames = dir + QStringLiteral("/frames");
        QCOMPARE(
            QDir(frames).entryList({QStringLiteral("manifest-*.json")}, QDir::Files),
            (QStringList{"manifest-0100-0102.json", "manifest-0103-0105.json", "manifest-0106-0107.json"}));
        QVERIFY(!QFileInfo::exists(frames + QStringLiteral("/manifest.json")));
        const CliResult finished = runScript(slurm + QStringLiteral("finish.sh"));
        KS_EXPECT_EXIT(finished, 0);
        QVERIFY2(finished.out.contains(QStringLiteral("frames 100-107 are whole")), qPrintable(finished.out));

        // The same bytes as one render of the whole shot from the cache: frames and manifest.
        const QString local = path(QStringLiteral("farm-local"));
        const CliResult whole =
            runKeyswarm({QStringLiteral("render"), QStringLiteral("--from-cache"), m_cache,
                         QStringLiteral("-o"), local, QStringLiteral("--progress"), QStringLiteral("none")});
        KS_EXPECT_EXIT(whole, 0);
        const QStringList drawn = QDir(local).entryList(QDir::Files);
        QCOMPARE(drawn.size(), qsizetype(kLast - kFirst + 2));
        for (const QString& name : drawn)
            QVERIFY2(readAll(QDir(frames).filePath(name)) == readAll(QDir(local).filePath(name)),
                     qPrintable(name));

        // A re-run into the same folder is refused: its old chunks would mix with the new ones.
        const CliResult again =
            runKeyswarm({QStringLiteral("farm"), QStringLiteral("slurm"), example(QStringLiteral("letter-s")),
                         QStringLiteral("-o"), dir, QStringLiteral("--chunk"), QStringLiteral("3")});
        KS_EXPECT_EXIT(again, 2);
        QVERIFY2(again.err.contains(QStringLiteral("already exists")), qPrintable(again.err));

        // farm finish names the first thing that is wrong, and writes no manifest then.
        const auto damaged = [&](const QString& name, const std::function<bool(const QString&)>& damage,
                                 const QStringList& needles) {
            const QString copy = path(name);
            QVERIFY(copyFolder(dir + QStringLiteral("/cache"), copy + QStringLiteral("/cache")));
            QVERIFY(copyFolder(frames, copy + QStringLiteral("/frames")));
            QVERIFY(QFile::remove(copy + QStringLiteral("/frames/manifest.json")));
            QVERIFY(damage(copy));
            const CliResult bad = runKeyswarm({QStringLiteral("farm"), QStringLiteral("finish"), copy});
            KS_EXPECT_EXIT(bad, 2);
            QCOMPARE(bad.err.count(QLatin1Char('\n')), qsizetype(1));
            for (const QString& needle : needles)
                QVERIFY2(bad.err.contains(needle),
                         qPrintable(QStringLiteral("'%1' not in: %2").arg(needle, bad.err)));
            QVERIFY(!QFileInfo::exists(copy + QStringLiteral("/frames/manifest.json")));
        };
        damaged(QStringLiteral("no-png"),
                [](const QString& d) { return QFile::remove(d + "/frames/frame_0104.png"); },
                {QStringLiteral("/frames/frame_0104.png: no such file"),
                 QStringLiteral("manifest-0103-0105.json")});
        damaged(QStringLiteral("cut-png"),
                [](const QString& d) {
                    const QString png = d + "/frames/frame_0106.png";
                    return writeAll(png, readAll(png).left(300));
                },
                {QStringLiteral("/frames/frame_0106.png: not a whole PNG")});
        damaged(QStringLiteral("no-chunk"),
                [](const QString& d) { return QFile::remove(d + "/frames/manifest-0100-0102.json"); },
                {QStringLiteral("frame 100 is missing")});
        damaged(
            QStringLiteral("cut-chunk"),
            [](const QString& d) {
                const QString m = d + "/frames/manifest-0103-0105.json";
                QJsonObject json = QJsonDocument::fromJson(readAll(m)).object();
                json["complete"] = false;
                json["stoppedAtFrame"] = 104;
                json["stopReason"] = QStringLiteral("cancelled");
                return writeAll(m, QJsonDocument(json).toJson());
            },
            {QStringLiteral("manifest-0103-0105.json: the chunk stopped early at frame 104 (cancelled)")});
        damaged(QStringLiteral("other-cache"),
                [](const QString& d) {
                    const QString m = d + "/frames/manifest-0106-0107.json";
                    QJsonObject json = QJsonDocument::fromJson(readAll(m)).object();
                    json["sceneHash"] = QStringLiteral("sha256:00");
                    return writeAll(m, QJsonDocument(json).toJson());
                },
                {QStringLiteral("manifest-0106-0107.json: drawn from another cache")});
        // Issue 29: only regular files inside the folder; a FIFO must not hold the finish job.
        damaged(QStringLiteral("fifo-cache"),
                [](const QString& d) {
                    const QString m = d + "/cache/manifest.json";
                    return QFile::remove(m) && ::mkfifo(QFile::encodeName(m).constData(), 0644) == 0;
                },
                {QStringLiteral("/cache/manifest.json: cannot read: not a regular file (a FIFO)")});
        damaged(QStringLiteral("linked-chunk"),
                [this](const QString& d) {
                    const QString m = d + "/frames/manifest-0103-0105.json";
                    const QString outside = path(QStringLiteral("outside-chunk.json"));
                    return QFile::copy(m, outside) && QFile::remove(m) && QFile::link(outside, m);
                },
                {QStringLiteral("manifest-0103-0105.json: cannot read (leads outside the cache folder")});
        const CliResult noFarm =
            runKeyswarm({QStringLiteral("farm"), QStringLiteral("finish"), path(QStringLiteral("nowhere"))});
        KS_EXPECT_EXIT(noFarm, 2);
        QVERIFY2(noFarm.err.contains(QStringLiteral("nowhere/cache/manifest.json: cannot read")),
                 qPrintable(noFarm.err));
    }

    void farmFramesArePaddedLikeTheWholeShot()
    {
        // Chunks on both sides of frame 10000 name their frames with the shot's five digits.
        const QString doc = path(QStringLiteral("long.keyswarm"));
        QVERIFY(writeAll(doc, R"({"format": "keyswarm", "version": 1,
            "settings": {"fps": 30, "substeps": 1, "durationFrames": 10010, "seed": 3, "width": 64, "height": 36},
            "sources": [{"id": 1, "name": "puff", "shape": "ball", "center": [0, 0, 0], "radius": 0.3,
                         "count": 40, "color": [0.9, 0.8, 0.7, 0.5], "size": 0.05}],
            "forces": [{"id": 2, "name": "drag", "kind": "drag", "linear": 1}],
            "shapes": [], "keyframes": []})"));
        const QString dir = path(QStringLiteral("long-farm"));
        const CliResult r =
            runKeyswarm({QStringLiteral("farm"), QStringLiteral("slurm"), doc, QStringLiteral("-o"), dir,
                         QStringLiteral("--chunk"), QStringLiteral("3"), QStringLiteral("--frames"),
                         QStringLiteral("9996-10003")});
        KS_EXPECT_EXIT(r, 0);
        const QString slurm = dir + QStringLiteral("/slurm/");
        const CliResult simulated = runScript(slurm + QStringLiteral("simulate.sh"));
        KS_EXPECT_EXIT(simulated, 0);
        runArrayTasks(slurm + QStringLiteral("render.sh"), 3);
        if (QTest::currentTestFailed())
            return;
        const CliResult finished = runScript(slurm + QStringLiteral("finish.sh"));
        KS_EXPECT_EXIT(finished, 0);
        const QString local = path(QStringLiteral("long-local"));
        const CliResult whole = runKeyswarm({QStringLiteral("render"), doc, QStringLiteral("-o"), local,
                                             QStringLiteral("--frames"), QStringLiteral("9996-10003")});
        KS_EXPECT_EXIT(whole, 0);
        const QString frames = dir + QStringLiteral("/frames");
        QCOMPARE(QDir(frames).entryList({QStringLiteral("*.png")}, QDir::Files),
                 QDir(local).entryList({QStringLiteral("*.png")}, QDir::Files));
        QVERIFY(QFileInfo::exists(frames + QStringLiteral("/frame_09996.png")));
        for (const QString& name : QDir(local).entryList(QDir::Files))
            QVERIFY2(readAll(QDir(frames).filePath(name)) == readAll(QDir(local).filePath(name)),
                     qPrintable(name));
    }

    void farmSubmitNeedsSbatch()
    {
        // A PATH with bash but without sbatch.
        const QString bin = path(QStringLiteral("no-slurm-bin"));
        QVERIFY(QDir().mkpath(bin));
        QVERIFY(QFile::link(QStandardPaths::findExecutable(QStringLiteral("bash")),
                            bin + QStringLiteral("/bash")));
        QProcessEnvironment env = headlessEnvironment();
        env.insert(QStringLiteral("PATH"), bin);
        const QString dir = path(QStringLiteral("no-sbatch"));
        const CliResult r =
            runKeyswarm({QStringLiteral("farm"), QStringLiteral("slurm"), example(QStringLiteral("letter-s")),
                         QStringLiteral("-o"), dir, QStringLiteral("--chunk"), QStringLiteral("20"),
                         QStringLiteral("--submit")},
                        QString(), 240000, env);
        KS_EXPECT_EXIT(r, 2);
        QVERIFY2(r.err == QStringLiteral(
                              "keyswarm: farm slurm: --submit: sbatch is not on PATH (is Slurm installed "
                              "here?); without --submit the scripts are written for you to submit where "
                              "it is\n"),
                 qPrintable(r.err));
        QVERIFY(!QFileInfo::exists(dir));
    }

    void farmBadInputIsRefused_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message");
        const QString doc = example(QStringLiteral("letter-s"));
        const QString dir = m_tmp.filePath(QStringLiteral("refused"));
        const QStringList slurm{QStringLiteral("farm"), QStringLiteral("slurm"), doc, QStringLiteral("-o"),
                                dir};
        QTest::newRow("no action") << QStringList{"farm"} << "farm: missing what to do: slurm or finish";
        QTest::newRow("unknown action") << QStringList{"farm", "pbs"} << "farm: unknown action 'pbs'";
        QTest::newRow("no file") << QStringList{"farm", "slurm", "-o", dir, "--chunk", "2"}
                                 << "farm slurm: missing the .keyswarm FILE";
        QTest::newRow("no -o") << QStringList{"farm", "slurm", doc, "--chunk", "2"}
                               << "farm slurm: missing -o DIR";
        QTest::newRow("no chunk") << slurm << "farm slurm: missing --chunk N";
        QTest::newRow("chunk 0") << slurm + QStringList{"--chunk", "0"}
                                 << "--chunk: must be at least 1, got 0";
        QTest::newRow("chunk word") << slurm + QStringList{"--chunk", "ten"}
                                    << "--chunk: expected a whole number, got 'ten'";
        QTest::newRow("threads 0") << slurm + QStringList{"--chunk", "2", "--threads", "0"}
                                   << "--threads: must be at least 1";
        QTest::newRow("partition") << slurm + QStringList{"--chunk", "2", "--partition", "a b"}
                                   << "--partition: expected a Slurm partition name";
        QTest::newRow("both modes") << slurm + QStringList{"--chunk", "2", "--submit", "--dry-run"}
                                    << "farm slurm: --submit and --dry-run exclude each other";
        QTest::newRow("progress") << slurm + QStringList{"--chunk", "2", "--progress", "bar"}
                                  << "--progress: expected auto or json, got 'bar'";
        QTest::newRow("json without submit") << slurm + QStringList{"--chunk", "2", "--progress", "json"}
                                             << "--progress json: only with --submit";
        QTest::newRow("unknown option")
            << slurm + QStringList{"--chunk", "2", "--nodes", "4"} << "farm slurm: unknown option '--nodes'";
        QTest::newRow("beyond the scene") << slurm + QStringList{"--chunk", "2", "--frames", "200-300"}
                                          << "--frames: 200-300 goes beyond the scene (frames 0-209)";
        QTest::newRow("no document") << QStringList{"farm",    "slurm", dir + "/none.keyswarm", "-o", dir,
                                                    "--chunk", "2"}
                                     << "none.keyswarm: no such file";
        const QString huge = m_tmp.filePath(QStringLiteral("huge.keyswarm"));
        QVERIFY(writeAll(huge, R"({"format": "keyswarm", "version": 1,
            "settings": {"fps": 30, "substeps": 1, "durationFrames": 10, "seed": 1, "width": 9000, "height": 9000},
            "sources": [{"id": 1, "name": "puff", "shape": "ball", "center": [0, 0, 0], "radius": 0.3,
                         "count": 40, "color": [0.9, 0.8, 0.7, 0.5], "size": 0.05}],
            "forces": [], "shapes": [], "keyframes": []})"));
        QTest::newRow("frame too large") << QStringList{"farm", "slurm", huge, "-o", dir, "--chunk", "2"}
                                         << "huge.keyswarm: settings: a 9000x9000 frame is too large";
        QTest::newRow("space in -o") << QStringList{"farm", "slurm", doc, "-o", dir + "/a b", "--chunk", "2"}
                                     << "#SBATCH lines cannot hold a path with a space";
        // Issue 29: sbatch cut "#SBATCH --output=DIR/notes.txt#v2/..." at '#', so every job's log
        // overwrote DIR/notes.txt; quotes and '\' broke the jobs. Each is refused, naming it.
        QTest::newRow("hash in -o") << QStringList{"farm", "slurm", doc, "-o", dir + "/notes.txt#v2", "--chunk", "2"}
                                    << "-o: " + dir + "/notes.txt#v2: Slurm's #SBATCH lines cannot hold a path with '#'";
        QTest::newRow("double quote in -o") << QStringList{"farm", "slurm", doc, "-o", dir + "/a\"b", "--chunk", "2"}
                                            << "cannot hold a path with '\"'";
        QTest::newRow("backslash in -o") << QStringList{"farm", "slurm", doc, "-o", dir + "/a\\b", "--chunk", "2"}
                                         << "cannot hold a path with '\\'";
        QTest::newRow("quote in -o") << QStringList{"farm", "slurm", doc, "-o", dir + "/it's", "--chunk", "2"}
                                     << "cannot hold a path with '''";
        QTest::newRow("newline in -o") << QStringList{"farm", "slurm", doc, "-o", dir + "/a\nb", "--chunk", "2"}
                                       << "cannot hold a path with a newline";
        QTest::newRow("newline after the partition")
            << slurm + QStringList{"--chunk", "2", "--partition", "shots\n"}
            << "--partition: expected a Slurm partition name (letters, digits, _ . - ,), got a value with a newline";
        QTest::newRow("a line after the partition")
            << slurm + QStringList{"--chunk", "2", "--partition", "shots\n#SBATCH --output=/tmp/x"}
            << "--partition: expected a Slurm partition name";
        QTest::newRow("finish without dir")
            << QStringList{"farm", "finish"} << "farm finish: missing the farm folder";
        QTest::newRow("chunk manifest without cache")
            << QStringList{"render", doc, "-o", dir, "--chunk-manifest"}
            << "--chunk-manifest: only with --from-cache";
        QTest::newRow("no png, nothing else")
            << QStringList{"render", doc, "-o", dir, "--no-png"} << "nothing to write";
    }

    void farmBadInputIsRefused()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, message);
        const CliResult r = runKeyswarm(args);
        KS_EXPECT_EXIT(r, 2);
        QVERIFY2(r.err.startsWith(QStringLiteral("keyswarm: ")) && r.err.count(QLatin1Char('\n')) == 1,
                 qPrintable(r.err));
        QVERIFY2(r.err.contains(message), qPrintable(QStringLiteral("'%1' not in: %2").arg(message, r.err)));
        QVERIFY2(!QFileInfo::exists(m_tmp.filePath(QStringLiteral("refused"))), "nothing is written");
    }

    void farmHelp()
    {
        const CliResult overview = runKeyswarm({QStringLiteral("--help")});
        QVERIFY(overview.out.contains(QStringLiteral("keyswarm farm slurm FILE -o DIR --chunk N")));
        for (const QStringList& args : {QStringList{"farm", "--help"}, QStringList{"farm", "slurm", "--help"},
                                        QStringList{"farm", "finish", "-h"}, QStringList{"help", "farm"}}) {
            const CliResult r = runKeyswarm(args);
            KS_EXPECT_EXIT(r, 0);
            QVERIFY2(r.out.startsWith(
                         QStringLiteral("Usage: keyswarm farm slurm FILE -o DIR --chunk N [options]\n")),
                     qPrintable(args.join(QLatin1Char(' '))));
        }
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
