// Issue 29: a cache is read only through regular files inside its folder, and the messages of a
// few failures say what really happened.
// * `render --from-cache` refuses, at once and in one line, a PLY or manifest that is a symbolic
//   link leading out of the folder (saying nothing of the file outside), a FIFO, a directory or a
//   device (never blocking on it), a frame entry whose "ply" is "" or not a string, and values of
//   the wrong type or range (hostile_caches.h; the Blender add-on gets the same caches in
//   test_cli_blender_refusals). A link that stays inside the folder is followed.
// * A full disk while writing a PNG says "No space left on device"; an interrupted chunk names its
//   manifest-A-B.json; a mesh over the size limit gives its real size and the limit, naming the
//   file once.

#include "cli_runner.h"
#include "hostile_caches.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include <csignal>
#include <sys/mount.h>
#include <unistd.h>

namespace {

QStringList errLines(const CliResult& r)
{
    QStringList lines = r.err.split(QLatin1Char('\n'));
    if (!lines.isEmpty() && lines.back().isEmpty())
        lines.pop_back();
    return lines;
}

/// A small tmpfs at `dir` (root only; false where it cannot be mounted).
bool mountTmpfs(const QString& dir, const char* options)
{
    if (::geteuid() != 0 || !QDir().mkpath(dir))
        return false;
    return ::mount("keyswarm-test", QFile::encodeName(dir).constData(), "tmpfs", 0, options) == 0;
}

/// letter-s with its text shape replaced by a mesh read from `file`.
QByteArray letterSWithMesh(const QString& file)
{
    QJsonObject root = QJsonDocument::fromJson(readAll(example(QStringLiteral("letter-s")))).object();
    QJsonArray shapes = root.value(QStringLiteral("shapes")).toArray();
    QJsonObject s{{"id", 5}, {"name", "S"}, {"origin", "mesh"}, {"mesh", QJsonObject{{"file", file}}}};
    shapes[0] = s;
    root[QStringLiteral("shapes")] = shapes;
    return QJsonDocument(root).toJson(QJsonDocument::Compact);
}

} // namespace

class TestCliCachePaths : public QObject
{
    Q_OBJECT

    QTemporaryDir m_tmp;
    QString m_cache;
    QStringList m_mounts;

    QString path(const QString& name) const { return m_tmp.filePath(name); }

private slots:
    void initTestCase()
    {
        QVERIFY(QFile::exists(keyswarmExe()));
        QVERIFY(m_tmp.isValid());
        m_cache = path(QStringLiteral("cache"));
        const CliResult r = runKeyswarm({QStringLiteral("render"), example(QStringLiteral("letter-s")),
                                         QStringLiteral("-o"), m_cache, QStringLiteral("--size"),
                                         QStringLiteral("64x36"), QStringLiteral("--frames"),
                                         QStringLiteral("30-31"), QStringLiteral("--ply")});
        KS_EXPECT_EXIT(r, 0);
    }

    void cleanupTestCase()
    {
        for (const QString& m : m_mounts)
            ::umount2(QFile::encodeName(m).constData(), MNT_DETACH);
    }

    void hostileCachesAreRefused_data()
    {
        QTest::addColumn<QString>("dir");
        QTest::addColumn<QStringList>("needles");
        HostileCacheMaker maker(m_cache, path(QStringLiteral("hostile")));
        QVERIFY(QDir().mkpath(path(QStringLiteral("hostile"))));
        const std::vector<HostileCache> cases = maker.all();
        QVERIFY(cases.size() >= 20);
        for (const HostileCache& c : cases)
            QTest::newRow(qPrintable(c.tag)) << c.dir << c.needles;
    }

    void hostileCachesAreRefused()
    {
        QFETCH(QString, dir);
        QFETCH(QStringList, needles);
        const QString out = dir + QStringLiteral("-out");
        // A FIFO read would block for ever: the run must end by itself, long before this.
        const CliResult r = runKeyswarm(
            {QStringLiteral("render"), QStringLiteral("--from-cache"), dir, QStringLiteral("-o"), out}, QString(), 30000);
        KS_EXPECT_EXIT(r, 2);
        QVERIFY2(errLines(r).size() == 1, qPrintable(r.err));
        for (const QString& needle : needles)
            QVERIFY2(r.err.contains(needle), qPrintable(QStringLiteral("'%1' not in: %2").arg(needle, r.err)));
        // Nothing of the file a link leads to: not its name, not its size.
        QVERIFY2(!r.err.contains(outsideSecretName()) && !r.err.contains(QLatin1String("outside-manifest")) &&
                     !r.err.contains(QLatin1String(" bytes")),
                 qPrintable(r.err));
        QVERIFY2(!QFileInfo::exists(out), "refused before anything was written");
    }

    void aLinkInsideTheFolderIsFollowed()
    {
        // A cache whose PLYs are links to files in a subfolder of it (as a tool that deduplicates
        // frames might leave it) draws the very same frames.
        HostileCacheMaker maker(m_cache, path(QStringLiteral("inside")));
        QVERIFY(QDir().mkpath(path(QStringLiteral("inside"))));
        const QString ply = maker.firstPly();
        const QString dir = maker.copy(QStringLiteral("linked"), {}, [ply](const QString& d) {
            return QDir(d).mkpath(QStringLiteral("store")) &&
                   QFile::rename(QDir(d).filePath(ply), QDir(d).filePath(QStringLiteral("store/a.bin"))) &&
                   QFile::link(QStringLiteral("store/a.bin"), QDir(d).filePath(ply));
        });
        QVERIFY(!dir.isEmpty());
        QVERIFY(QFileInfo(QDir(dir).filePath(ply)).isSymLink());
        const QString out = path(QStringLiteral("linked-out"));
        const CliResult r =
            runKeyswarm({QStringLiteral("render"), QStringLiteral("--from-cache"), dir, QStringLiteral("-o"), out});
        KS_EXPECT_EXIT(r, 0);
        const QString png = QFileInfo(ply).completeBaseName() + QStringLiteral(".png");
        QCOMPARE(readAll(QDir(out).filePath(png)), readAll(QDir(m_cache).filePath(png)));
    }

    void fullDiskWhileWritingAPngSaysSo()
    {
        // PNG frames only (no PLY): a 96 KB disk fills with the first few 320x180 frames.
        const QString out = path(QStringLiteral("full"));
        if (!mountTmpfs(out, "size=96k"))
            QSKIP("cannot mount a small tmpfs here (needs root)");
        m_mounts << out;
        const CliResult r = runKeyswarm({QStringLiteral("render"), example(QStringLiteral("letter-s")),
                                         QStringLiteral("-o"), out, QStringLiteral("--size"),
                                         QStringLiteral("320x180"), QStringLiteral("--frames"),
                                         QStringLiteral("100-160"), QStringLiteral("--progress"),
                                         QStringLiteral("none")});
        KS_EXPECT_EXIT(r, 1);
        const QStringList lines = errLines(r);
        QVERIFY(!lines.isEmpty());
        QVERIFY2(lines.back().contains(QLatin1String(".png': No space left on device")), qPrintable(r.err));
        QVERIFY2(!r.err.contains(QLatin1String("Unknown error")), qPrintable(r.err));
    }

    void anInterruptedChunkNamesItsManifest()
    {
        // A cache of many big frames, so its chunk takes long enough to be interrupted after its
        // first frame (the signal follows the first progress line, not a fixed wait).
        const QString cache = path(QStringLiteral("big-cache"));
        const CliResult made = runKeyswarm({QStringLiteral("render"), example(QStringLiteral("letter-s")),
                                            QStringLiteral("-o"), cache, QStringLiteral("--size"),
                                            QStringLiteral("1920x1080"), QStringLiteral("--frames"),
                                            QStringLiteral("0-209"), QStringLiteral("--ply"),
                                            QStringLiteral("--no-png"), QStringLiteral("--progress"),
                                            QStringLiteral("none")});
        KS_EXPECT_EXIT(made, 0);
        const QString out = path(QStringLiteral("chunk-out"));
        QProcess process;
        process.setProcessEnvironment(headlessEnvironment());
        process.start(keyswarmExe(), {QStringLiteral("render"), QStringLiteral("--from-cache"), cache,
                                      QStringLiteral("-o"), out, QStringLiteral("--frames"),
                                      QStringLiteral("20-209"), QStringLiteral("--chunk-manifest"),
                                      QStringLiteral("--threads"), QStringLiteral("1"),
                                      QStringLiteral("--progress"), QStringLiteral("json")});
        QVERIFY(process.waitForStarted());
        process.setReadChannel(QProcess::StandardError);
        QByteArray err;
        QElapsedTimer waited;
        waited.start();
        while (!err.contains("\"frame\"") && process.state() == QProcess::Running && waited.elapsed() < 120000) {
            process.waitForReadyRead(1000);
            err += process.readAllStandardError();
        }
        QVERIFY2(process.state() == QProcess::Running, "the chunk ended before it could be interrupted");
        ::kill(static_cast<pid_t>(process.processId()), SIGINT);
        QVERIFY(process.waitForFinished(60000));
        err += process.readAllStandardError();
        QCOMPARE(process.exitCode(), 130);
        const QString text = QString::fromLocal8Bit(err);
        // Padded as the chunk pads its frame numbers (the cache ends at 209: four digits).
        const QString manifest = QDir(out).filePath(QStringLiteral("manifest-0020-0209.json"));
        QVERIFY2(text.contains(manifest + QStringLiteral(" says where it stopped")), qPrintable(text));
        QVERIFY(QFileInfo::exists(manifest));
        QVERIFY(!QFileInfo::exists(QDir(out).filePath(QStringLiteral("manifest.json"))));
    }

    void aMeshOverTheLimitGivesItsSizeOnce()
    {
        // A sparse file one byte over the 256 MB limit (no disk space used).
        const QString mesh = path(QStringLiteral("huge.obj"));
        QFile f(mesh);
        QVERIFY(f.open(QIODevice::WriteOnly) && f.resize((qint64{256} << 20) + 1));
        f.close();
        const QString doc = path(QStringLiteral("huge-mesh.keyswarm"));
        QVERIFY(writeAll(doc, letterSWithMesh(mesh)));
        const QString expected =
            QStringLiteral("mesh file is 268435457 bytes, more than the limit of 268435456 bytes (256 MB)");
        for (const QStringList& args :
             {QStringList{QStringLiteral("validate"), doc},
              QStringList{QStringLiteral("quick"), QStringLiteral("--mesh"), mesh, QStringLiteral("-o"),
                          path(QStringLiteral("huge-out"))}}) {
            const CliResult r = runKeyswarm(args);
            KS_EXPECT_EXIT(r, 2);
            QVERIFY2(errLines(r).size() == 1, qPrintable(r.err));
            QVERIFY2(r.err.contains(expected), qPrintable(r.err));
            QVERIFY2(r.err.count(QLatin1String("huge.obj")) == 1, qPrintable(r.err));
        }
    }
};

QTEST_GUILESS_MAIN(TestCliCachePaths)
#include "test_cli_cache_paths.moc"
