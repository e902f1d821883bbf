// Issue 13: every input costs bounded work, a cache stays in its folder, and each kind of failure
// has one answer: a bad output location, a hostile cache, a duplicated or strange key and a broken
// image each end with exit 2 and exactly one line on stderr; a full disk names its cause and leaves
// a manifest that says the export is incomplete; Ctrl-C ends a command at any moment with 130.

#include "cli_runner.h"
#include "render/export_manifest.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include <csignal>
#include <cstdlib>
#include <optional>
#include <sys/mount.h>
#include <unistd.h>

namespace {

/// Resident memory of a running process, from /proc (0 when it is gone).
double residentMB(qint64 pid)
{
    QFile statm(QStringLiteral("/proc/%1/statm").arg(pid));
    if (!statm.open(QIODevice::ReadOnly))
        return 0.0;
    const QList<QByteArray> fields = statm.readAll().split(' ');
    return fields.size() > 1 ? fields[1].toDouble() * 4096.0 / (1024.0 * 1024.0) : 0.0;
}

/// Whether process `pid` has installed a handler for `signal` (the SigCgt mask of /proc/PID/status).
bool catches(qint64 pid, int signal)
{
    QFile status(QStringLiteral("/proc/%1/status").arg(pid));
    if (!status.open(QIODevice::ReadOnly))
        return false;
    for (const QByteArray& line : status.readAll().split('\n'))
        if (line.startsWith("SigCgt:"))
            return (line.mid(7).trimmed().toULongLong(nullptr, 16) >> (signal - 1)) & 1;
    return false;
}

/// stderr as lines, without the empty tail after the last newline.
QStringList errLines(const CliResult& r)
{
    QStringList lines = r.err.split(QLatin1Char('\n'));
    if (!lines.isEmpty() && lines.back().isEmpty())
        lines.pop_back();
    return lines;
}

#define KS_EXPECT_ONE_LINE(result)                                                                           \
    QVERIFY2(errLines(result).size() == 1, qPrintable(QStringLiteral("expected one line on stderr, got: ") + \
                                                      (result).err))

std::optional<ks::render::ExportManifest> readManifest(const QString& dir)
{
    const QJsonDocument json = QJsonDocument::fromJson(readAll(QDir(dir).filePath(QStringLiteral("manifest.json"))));
    return ks::render::ExportManifest::fromJson(json.object());
}

/// A small tmpfs at `dir` (root only; false where it cannot be mounted, e.g. in an unprivileged
/// container), with `options` such as "size=64k" or "ro".
bool mountTmpfs(const QString& dir, const char* options)
{
    if (::geteuid() != 0 || !QDir().mkpath(dir))
        return false;
    return ::mount("keyswarm-test", QFile::encodeName(dir).constData(), "tmpfs", 0, options) == 0;
}

/// A self-intersecting SVG path: `segments` chords of a circle, each jumping ~1/3 of the way round,
/// so every chord crosses many others (a star polygon).
QByteArray starSvg(int segments)
{
    QByteArray d = "M";
    for (int i = 0; i < segments; ++i) {
        const double a = 2.0 * M_PI * (static_cast<double>(i) * (segments / 3 + 1) / segments);
        d += QByteArray::number(50 + 45 * std::cos(a), 'f', 4) + ' ' + QByteArray::number(50 + 45 * std::sin(a), 'f', 4) +
             (i == 0 ? " L" : " ");
    }
    return "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 100 100\"><path fill-rule=\"evenodd\" d=\"" + d +
           "Z\"/></svg>";
}

/// letter-s with its text shape replaced by `shape` (a JSON object).
QByteArray letterSWithShape(const QJsonObject& shape)
{
    QJsonObject root = QJsonDocument::fromJson(readAll(example(QStringLiteral("letter-s")))).object();
    QJsonArray shapes = root.value(QStringLiteral("shapes")).toArray();
    QJsonObject s = shape;
    s[QStringLiteral("id")] = 5;
    s[QStringLiteral("name")] = QStringLiteral("S");
    shapes[0] = s;
    root[QStringLiteral("shapes")] = shapes;
    return QJsonDocument(root).toJson(QJsonDocument::Compact);
}

} // namespace

class TestCliBounds : public QObject
{
    Q_OBJECT

    QTemporaryDir m_tmp;
    QString m_cache;
    QStringList m_mounts;

    QString path(const QString& name) const { return m_tmp.filePath(name); }

    /// A copy of the cache whose manifest lists `ply` for its first frame.
    QString cacheListing(const QString& name, const QString& ply)
    {
        const QString dir = path(name);
        QDir().mkpath(dir);
        for (const QString& f : QDir(m_cache).entryList(QDir::Files))
            QFile::copy(QDir(m_cache).filePath(f), QDir(dir).filePath(f));
        QJsonObject root =
            QJsonDocument::fromJson(readAll(QDir(dir).filePath(QStringLiteral("manifest.json")))).object();
        QJsonArray frames = root.value(QStringLiteral("frames")).toArray();
        QJsonObject first = frames[0].toObject();
        first[QStringLiteral("ply")] = ply;
        frames[0] = first;
        root[QStringLiteral("frames")] = frames;
        QFile::remove(QDir(dir).filePath(QStringLiteral("manifest.json")));
        writeAll(QDir(dir).filePath(QStringLiteral("manifest.json")), QJsonDocument(root).toJson());
        return dir;
    }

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

    void docsMatchTheFrames()
    {
        // letter-s has the default opaque background: its frames are RGB (PNG colour type 2).
        const QByteArray png = readAll(QDir(m_cache).filePath(QStringLiteral("frame_0030.png")));
        QVERIFY2(png.size() > 26, "frame_0030.png is written under that name");
        QCOMPARE(static_cast<int>(png[25]), 2);
        const CliResult help = runKeyswarm({QStringLiteral("render"), QStringLiteral("--help")});
        QVERIFY2(help.out.contains(QLatin1String("PNG sequence (RGB; RGBA when the background is")),
                 qPrintable(help.out));
        // Every frame file name the README shows has the digits the renderer writes.
        const QString readme = QString::fromUtf8(readAll(sourcePath(QStringLiteral("README.md"))));
        static const QRegularExpression name(QStringLiteral("frame_([0-9]+)\\.png"));
        int names = 0;
        for (auto it = name.globalMatch(readme); it.hasNext(); ++names)
            QCOMPARE(it.next().captured(1).size(), 4);
        QVERIFY(names > 0);
    }

    void cacheEntryOutsideTheFolder_data()
    {
        QTest::addColumn<QString>("ply");
        QTest::newRow("parent") << QStringLiteral("../cache/frame_0030.ply");
        QTest::newRow("absolute") << QStringLiteral("/etc/passwd");
        QTest::newRow("subfolder") << QStringLiteral("sub/frame_0030.ply");
        QTest::newRow("dot-dot") << QStringLiteral("..");
    }

    void cacheEntryOutsideTheFolder()
    {
        QFETCH(QString, ply);
        const QString dir = cacheListing(QStringLiteral("hostile-%1").arg(QTest::currentDataTag()), ply);
        const QString out = dir + QStringLiteral("-out");
        const CliResult r = runKeyswarm({QStringLiteral("render"), QStringLiteral("--from-cache"), dir,
                                         QStringLiteral("-o"), out});
        KS_EXPECT_EXIT(r, 2);
        KS_EXPECT_ONE_LINE(r);
        QVERIFY2(r.err.contains(QLatin1String("frames[0].ply")) &&
                     r.err.contains(QLatin1String("plain file name")),
                 qPrintable(r.err));
        // Nothing about the outside file (its size says it exists) and nothing written.
        QVERIFY2(!r.err.contains(QLatin1String("bytes")), qPrintable(r.err));
        QVERIFY(!QFileInfo::exists(out));
    }

    void outputThroughASymlinkToTheCache()
    {
        const QString link = path(QStringLiteral("link-to-cache"));
        QVERIFY(QFile::link(m_cache, link));
        const QByteArray before = readAll(QDir(m_cache).filePath(QStringLiteral("manifest.json")));
        for (const QString& out : {link, link + QStringLiteral("/."), m_cache + QStringLiteral("/../cache")}) {
            const CliResult r = runKeyswarm(
                {QStringLiteral("render"), QStringLiteral("--from-cache"), m_cache, QStringLiteral("-o"), out});
            KS_EXPECT_EXIT(r, 2);
            KS_EXPECT_ONE_LINE(r);
            QVERIFY2(r.err.contains(QLatin1String("cache folder itself")), qPrintable(r.err));
        }
        QCOMPARE(readAll(QDir(m_cache).filePath(QStringLiteral("manifest.json"))), before);
    }

    void badOutputLocation_data()
    {
        QTest::addColumn<QString>("kind");
        QTest::newRow("under a file") << QStringLiteral("file");
        QTest::newRow("read-only mount") << QStringLiteral("ro");
    }

    void badOutputLocation()
    {
        QFETCH(QString, kind);
        QString out;
        if (kind == QLatin1String("file")) {
            QVERIFY(writeAll(path(QStringLiteral("plain-file")), "x"));
            out = path(QStringLiteral("plain-file/frames"));
        } else {
            out = path(QStringLiteral("ro-mount"));
            if (!mountTmpfs(out, "ro,size=64k"))
                QSKIP("cannot mount a read-only tmpfs here (needs root)");
            m_mounts << out;
        }
        const CliResult r = runKeyswarm({QStringLiteral("render"), example(QStringLiteral("letter-s")),
                                         QStringLiteral("-o"), out, QStringLiteral("--size"),
                                         QStringLiteral("64x36"), QStringLiteral("--frames"), QStringLiteral("0")});
        KS_EXPECT_EXIT(r, 2);
        KS_EXPECT_ONE_LINE(r);
        QVERIFY2(r.err.contains(QLatin1String("-o: ")), qPrintable(r.err));
    }

    void fullDiskNamesTheCause()
    {
        const QString out = path(QStringLiteral("full"));
        if (!mountTmpfs(out, "size=160k"))
            QSKIP("cannot mount a small tmpfs here (needs root)");
        m_mounts << out;
        const CliResult r = runKeyswarm({QStringLiteral("render"), example(QStringLiteral("letter-s")),
                                         QStringLiteral("-o"), out, QStringLiteral("--size"),
                                         QStringLiteral("320x180"), QStringLiteral("--frames"),
                                         QStringLiteral("100-140"), QStringLiteral("--ply")});
        KS_EXPECT_EXIT(r, 1);
        const QStringList lines = errLines(r);
        QVERIFY(!lines.isEmpty());
        const QString last = lines.back();
        QVERIFY2(last.contains(QLatin1String("No space left on device")), qPrintable(r.err));
        QVERIFY2(last.contains(out), qPrintable(r.err));
        const auto manifest = readManifest(out);
        QVERIFY2(manifest, "a manifest is left");
        QVERIFY(!manifest->complete);
    }

    void duplicateKeysAreRefused_data()
    {
        QTest::addColumn<QByteArray>("document");
        QTest::addColumn<QString>("where");
        const QByteArray s = readAll(example(QStringLiteral("letter-s")));
        QByteArray top = s;
        top.replace("\"seed\": 5,", "\"seed\": 5, \"seed\": 6,");
        QTest::newRow("settings.seed") << top << QStringLiteral("settings.seed: ");
        QByteArray nested = s;
        nested.replace("\"activation\": 24, \"arrival\": 105, \"rMin\"", "\"activation\": 24, \"arrival\": 105, "
                                                                        "\"arr\\u0069val\": 90, \"rMin\"");
        QTest::newRow("escaped twin") << nested << QStringLiteral("keyframes[0].arrival: ");
    }

    void duplicateKeysAreRefused()
    {
        QFETCH(QByteArray, document);
        QFETCH(QString, where);
        const QString file = path(QStringLiteral("dup.keyswarm"));
        QVERIFY(writeAll(file, document));
        const CliResult r = runKeyswarm({QStringLiteral("validate"), file});
        KS_EXPECT_EXIT(r, 2);
        KS_EXPECT_ONE_LINE(r);
        QVERIFY2(r.err.contains(where) && r.err.contains(QLatin1String("twice")), qPrintable(r.err));
    }

    void controlCharactersInKeysStayOnOneLine_data()
    {
        QTest::addColumn<QByteArray>("key");
        QTest::newRow("NUL") << QByteArray("se\\u0000ed");
        QTest::newRow("newline") << QByteArray("se\\ned");
        QTest::newRow("line separator") << QByteArray("se\\u2028ed");
    }

    void controlCharactersInKeysStayOnOneLine()
    {
        QFETCH(QByteArray, key);
        QByteArray doc = readAll(example(QStringLiteral("letter-s")));
        doc.replace("\"seed\": 5,", "\"seed\": 5, \"" + key + "\": 1,");
        const QString file = path(QStringLiteral("key.keyswarm"));
        QVERIFY(writeAll(file, doc));
        const CliResult r = runKeyswarm({QStringLiteral("validate"), file});
        KS_EXPECT_EXIT(r, 2);
        KS_EXPECT_ONE_LINE(r);
        // The message runs to its end (a NUL would cut it short).
        QVERIFY2(r.err.contains(QLatin1String("ed")) && r.err.contains(QLatin1String("unknown")),
                 qPrintable(r.err));
    }

    void brokenImageGivesOneLine()
    {
        // A PNG cut off inside its first IDAT: libpng complains through Qt before Qt gives up.
        const QByteArray png = readAll(sourcePath(QStringLiteral("resources/examples/image-morph.png")));
        QVERIFY(png.size() > 200);
        const QString file = path(QStringLiteral("cut.png"));
        QVERIFY(writeAll(file, png.left(png.indexOf("IDAT") + 60)));
        const CliResult r = runKeyswarm({QStringLiteral("quick"), QStringLiteral("--image"), file,
                                         QStringLiteral("-o"), path(QStringLiteral("cut-out"))});
        KS_EXPECT_EXIT(r, 2);
        KS_EXPECT_ONE_LINE(r);
        QVERIFY2(r.err.contains(file), qPrintable(r.err));
    }

    void selfIntersectingSvgIsBounded_data()
    {
        QTest::addColumn<int>("segments");
        QTest::newRow("3000") << 3000;
        QTest::newRow("10000") << 10000;
    }

    void selfIntersectingSvgIsBounded()
    {
        QFETCH(int, segments);
        const QString svg = path(QStringLiteral("star-%1.svg").arg(segments));
        QVERIFY(writeAll(svg, starSvg(segments)));
        QJsonObject shape{{QStringLiteral("origin"), QStringLiteral("svg")},
                          {QStringLiteral("svg"), QJsonObject{{QStringLiteral("file"), svg}}}};
        const QString file = path(QStringLiteral("star-%1.keyswarm").arg(segments));
        QVERIFY(writeAll(file, letterSWithShape(shape)));
        QElapsedTimer timer;
        timer.start();
        const CliResult r = runKeyswarm({QStringLiteral("validate"), file}, QString(), 60000);
        QVERIFY2(!r.crashed, qPrintable(r.err));
        qInfo("%d segments: exit %d in %lld ms: %s", segments, r.exitCode, static_cast<long long>(timer.elapsed()),
              qPrintable(r.err.trimmed()));
        // Refused as too complex with one line, or accepted: either way quickly.
        QVERIFY2(r.exitCode == 0 || (r.exitCode == 2 && errLines(r).size() == 1), qPrintable(r.err));
        QVERIFY2(timer.elapsed() < 20000, "bounded time");
    }

    void curvesOfAHugeViewBoxAreBounded()
    {
        // Curves are flattened to 0.05 viewBox units: in a viewBox 1e9 wide each of these 2,000
        // curves would become some 40,000 segments, 80M in all, before the union could count them.
        // The flattening budget refuses the file as soon as it has made 100k.
        QString d = QStringLiteral("M0 5e8");
        for (int i = 0; i < 2000; ++i)
            d += QStringLiteral(" C%1 4e8 %2 6e8 %3 5e8").arg((i + 0.25) * 5e5).arg((i + 0.75) * 5e5).arg((i + 1) * 5e5);
        const QString svg = path(QStringLiteral("huge-viewbox.svg"));
        QVERIFY(writeAll(svg, (QStringLiteral("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 1e9 1e9\">"
                                              "<path d=\"") + d + QStringLiteral(" L1e9 1e9 L0 1e9 Z\"/></svg>")).toUtf8()));
        QJsonObject shape{{QStringLiteral("origin"), QStringLiteral("svg")},
                          {QStringLiteral("svg"), QJsonObject{{QStringLiteral("file"), svg}}}};
        const QString file = path(QStringLiteral("huge-viewbox.keyswarm"));
        QVERIFY(writeAll(file, letterSWithShape(shape)));
        const CliResult r = runKeyswarm({QStringLiteral("validate"), file}, QString(), 60000);
        QVERIFY2(!r.crashed, qPrintable(r.err));
        QCOMPARE(r.exitCode, 2);
        KS_EXPECT_ONE_LINE(r);
        QVERIFY2(r.err.contains(QLatin1String("segments once their curves are flattened")), qPrintable(r.err));
    }

    void interruptBeforeFramesExitsAt128PlusSignal_data()
    {
        QTest::addColumn<int>("signal");
        QTest::addColumn<QString>("message");
        QTest::newRow("Ctrl-C") << int{SIGINT} << QStringLiteral("keyswarm: interrupted");
        QTest::newRow("SIGTERM") << int{SIGTERM} << QStringLiteral("keyswarm: terminated");
    }
    void interruptBeforeFramesExitsAt128PlusSignal()
    {
        QFETCH(int, signal);
        QFETCH(QString, message);
        // A big document (within the limits) takes a while to read, parse and sample: the signal
        // must end it there too.
        QJsonArray ring;
        constexpr int kVertices = 900'000;
        for (int i = 0; i < kVertices; ++i) {
            const double a = 2.0 * M_PI * i / kVertices;
            ring.append(QJsonArray{0.5 * std::cos(a), 0.5 * std::sin(a)});
        }
        QJsonObject shape{{QStringLiteral("origin"), QStringLiteral("drawn")},
                          {QStringLiteral("polygons"), QJsonArray{QJsonObject{{QStringLiteral("outer"), ring}}}}};
        const QString file = path(QStringLiteral("big.keyswarm"));
        QVERIFY(writeAll(file, letterSWithShape(shape)));
        const QString out = path(QStringLiteral("interrupted-early-%1").arg(signal));
        QProcess process;
        process.setProcessEnvironment(headlessEnvironment());
        process.start(keyswarmExe(), {QStringLiteral("render"), file, QStringLiteral("-o"), out,
                                      QStringLiteral("--size"), QStringLiteral("64x36")});
        QVERIFY(process.waitForStarted());
        // Signal it while it is reading the document: once its handler is installed, its resident
        // memory grows by 40 MB only while the JSON of the big ring is parsed (a fixed wait, or a
        // fixed size, would race the process's start-up on a loaded machine, before any handler
        // exists: the libraries alone are more than 60 MB resident).
        QElapsedTimer reading;
        reading.start();
        while (process.state() != QProcess::NotRunning && !catches(process.processId(), signal) &&
               reading.elapsed() < 60000)
            QTest::qWait(2);
        const double started = residentMB(process.processId());
        while (process.state() != QProcess::NotRunning && residentMB(process.processId()) < started + 40.0 &&
               reading.elapsed() < 60000)
            QTest::qWait(5);
        if (process.state() == QProcess::NotRunning)
            QFAIL(qPrintable(QStringLiteral("the command ended (status %1) before it could be interrupted: %2")
                                 .arg(process.exitCode()).arg(QString::fromLocal8Bit(process.readAllStandardError()))));
        ::kill(static_cast<pid_t>(process.processId()), signal);
        QVERIFY(process.waitForFinished(20000));
        QCOMPARE(process.exitStatus(), QProcess::NormalExit);
        QCOMPARE(process.exitCode(), 128 + signal);
        const QString err = QString::fromLocal8Bit(process.readAllStandardError());
        QVERIFY2(err.trimmed() == message, qPrintable(err));
        QVERIFY2(!QFileInfo::exists(out), "nothing written");
    }
};

QTEST_GUILESS_MAIN(TestCliBounds)
#include "test_cli_bounds.moc"
