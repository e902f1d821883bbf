// The .keyswarm format: round trips of the examples, every validation class with its exact path
// and message, the v0 -> v1 migration, hostile sizes, atomic saves.

#include "document/document_error.h"
#include "document/examples.h"
#include "document/limits.h"
#include "document/migrations.h"
#include "document/scene_format.h"
#include "document/scene_reader.h"
#include "document/scene_writer.h"
#include "json_edit.h"

#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

#include <csignal>
#include <sys/resource.h>
#include <unistd.h>

using namespace ks;
using namespace ks::doc;
using ks::doc::test::withValue;
using ks::doc::test::withoutKey;

namespace {

QByteArray exampleBytes(const QString& name)
{
    QFile f(examplePath(name));
    if (!f.open(QIODevice::ReadOnly))
        qFatal("cannot open example %s", qPrintable(name));
    return f.readAll();
}

/// The DocumentError message reading `json` gives ("" when it loads).
QString loadError(const QByteArray& json)
{
    try {
        SceneReader::read(json);
    } catch (const DocumentError& e) {
        return QString::fromStdString(e.what());
    }
    return {};
}

QByteArray minimal()
{
    return R"({"format": "keyswarm", "version": 1,
               "settings": {"fps": 30, "substeps": 4, "durationFrames": 100},
               "sources": [{"id": 1, "shape": "ball", "count": 10}],
               "shapes": [{"id": 2, "origin": "drawn",
                           "polygons": [{"outer": [[0, 0], [1, 0], [1, 1], [0, 1]]}]}],
               "keyframes": [{"id": 3, "kind": "position", "activation": 10, "arrival": 40,
                              "target": {"kind": "shape", "shape": 2}}]})";
}

} // namespace

class TestDocumentFormat : public QObject
{
    Q_OBJECT

private slots:
    void roundTripExamples_data()
    {
        QTest::addColumn<QString>("name");
        for (const QString& n : exampleNames())
            QTest::newRow(qPrintable(n)) << n;
    }

    void roundTripExamples()
    {
        QFETCH(QString, name);
        const Scene first = SceneReader::read(exampleBytes(name));
        const QByteArray saved = SceneWriter::write(first);
        const Scene second = SceneReader::read(saved);
        QVERIFY(first == second);
        QCOMPARE(SceneWriter::write(second), saved);
    }

    void equalityNoticesEveryEdit()
    {
        const Scene a = SceneReader::read(exampleBytes(QStringLiteral("image-morph")));
        Scene b = a;
        QVERIFY(a == b);
        b.keyframes[1].target.snapshotFrame = 1;
        QVERIFY(!(a == b));
        b = a;
        b.forces[0].def.direction.y() = -2;
        QVERIFY(!(a == b));
        b = a;
        b.shapes[0].placement.fit->max.x() += 0.5;
        QVERIFY(!(a == b));
    }

    void readsTheModel()
    {
        const Scene s = SceneReader::read(minimal());
        QCOMPARE(s.settings.durationFrames, 100);
        QCOMPARE(s.sources.size(), std::size_t(1));
        QCOMPARE(s.sources[0].def.count, std::uint64_t(10));
        QCOMPARE(s.keyframes[0].activation, 10.0);
        QCOMPARE(s.keyframes[0].target.shape, 2u);
        QCOMPARE(s.shapes[0].polygons.parts[0].outer.points.size(), std::size_t(4));
    }

    void validationReportsPathAndMessage_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("expected");
        const QByteArray m = minimal();
        QTest::newRow("arrival before activation") << withValue(m, "keyframes[0].arrival", 5)
                                                   << "keyframes[0].arrival: must be after activation";
        QTest::newRow("wrong type") << withValue(m, "settings.fps", "30")
                                    << "settings.fps: must be an integer, not a string";
        QTest::newRow("not an integer") << withValue(m, "settings.substeps", 2.5)
                                        << "settings.substeps: must be an integer (got 2.5)";
        QTest::newRow("missing field") << withoutKey(m, "keyframes[0].arrival") << "keyframes[0].arrival: is missing";
        QTest::newRow("missing id") << withoutKey(m, "sources[0].id") << "sources[0].id: is missing";
        QTest::newRow("unknown enum") << withValue(m, "sources[0].shape", "cube")
                                      << "sources[0].shape: unknown value \"cube\" (expected one of \"ball\", "
                                         "\"disk\", \"rectangle\", \"points\")";
        QTest::newRow("unknown field") << withValue(m, "keyframes[0].arival", 40) << "keyframes[0].arival: unknown field";
        QTest::newRow("negative time") << withValue(m, "keyframes[0].activation", -5)
                                       << "keyframes[0].activation: must be >= 0 (got -5)";
        QTest::newRow("off grid") << withValue(m, "keyframes[0].activation", 10.3)
                                  << "keyframes[0].activation: frame 10.3 is off the step grid (4 substeps per frame)";
        QTest::newRow("on grid quarter") << withValue(m, "keyframes[0].activation", 10.25) << "";
        QTest::newRow("dangling shape") << withValue(m, "keyframes[0].target.shape", 99)
                                        << "keyframes[0].target.shape: names no shape (99)";
        QTest::newRow("duplicate id") << withValue(m, "shapes[0].id", 1)
                                      << "shapes[0].id: 1 is used twice (ids are unique across sources, forces, "
                                         "shapes and keyframes)";
        QTest::newRow("colour range") << withValue(m, "sources[0].color", QJsonArray{1, 1, 1, 2})
                                      << "sources[0].color[3]: must be in [0, 1] (got 2)";
        QTest::newRow("short vector") << withValue(m, "sources[0].center", QJsonArray{1, 1})
                                      << "sources[0].center: must have 3 components (got 2)";
        QTest::newRow("polygon too small") << withValue(m, "shapes[0].polygons[0].outer", QJsonArray{QJsonArray{0, 0}})
                                           << "shapes[0].polygons[0].outer: needs at least 3 points (got 1)";
        QTest::newRow("wrong format") << withValue(m, "format", "blender") << "format: must be \"keyswarm\"";
        QTest::newRow("newer version")
            << withValue(m, "version", 7) << "version: 7 is newer than this Keyswarm understands (1); update Keyswarm";
        QTest::newRow("version type") << withValue(m, "version", "1") << "version: must be an integer";
        QTest::newRow("not json") << QByteArray("{\"format\": ") << "not valid JSON at offset 11: unterminated object";
        QTest::newRow("not an object") << QByteArray("[1, 2]")
                                       << "not a keyswarm document (the top level must be a JSON object)";
        QTest::newRow("overflowing number")
            << QByteArray(minimal()).replace("\"count\": 10", "\"count\": 1e999")
            << "not valid JSON at offset 183: illegal number";
        QTest::newRow("snapshot after activation")
            << withValue(withValue(m, "keyframes[0].target", QJsonObject{{"kind", "snapshot"}}),
                         "keyframes[0].target.snapshotFrame", 20)
            << "keyframes[0].target.snapshotFrame: must be at or before activation";
        QTest::newRow("group names no source") << withValue(m, "keyframes[0].selection",
                                                            QJsonObject{{"mode", "group"}, {"group", 8}})
                                               << "keyframes[0].selection.group: names no source (8)";
        QTest::newRow("leftover field") << withValue(withValue(m, "shapes[0].origin", "svg"), "shapes[0].svg",
                                                     QJsonObject{{"file", "a.svg"}})
                                        << "shapes[0].polygons: unknown field";
        QTest::newRow("bad base64") << withValue(withoutKey(withValue(m, "shapes[0].origin", "svg"), "shapes[0].polygons"),
                                                 "shapes[0].svg", QJsonObject{{"data", "%%%"}})
                                    << "shapes[0].svg.data: is not valid base64";
        QTest::newRow("svg without file") << withValue(withoutKey(withValue(m, "shapes[0].origin", "svg"),
                                                                  "shapes[0].polygons"),
                                                       "shapes[0].svg", QJsonObject{})
                                          << "shapes[0].svg.file: is missing (give a file or embedded data)";
        QTest::newRow("export range") << withValue(m, "export", QJsonObject{{"lastFrame", 100}})
                                      << "export.lastFrame: is beyond the end of the scene (settings.durationFrames)";
    }

    void validationReportsPathAndMessage()
    {
        QFETCH(QByteArray, json);
        QFETCH(QString, expected);
        QCOMPARE(loadError(json), expected);
    }

    void documentErrorCarriesThePath()
    {
        try {
            SceneReader::read(withValue(minimal(), "keyframes[0].arrival", 5));
            QFAIL("loaded a bad document");
        } catch (const DocumentError& e) {
            QCOMPARE(e.path(), QStringLiteral("keyframes[0].arrival"));
            QCOMPARE(e.message(), QStringLiteral("must be after activation"));
        }
    }

    void hostileSizesAreRefused_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("expected");
        const QByteArray m = minimal();
        QTest::newRow("1e12 particles") << withValue(m, "sources[0].count", 1e12)
                                        << "sources[0].count: must be in [0, 20000000] (got 1e+12)";
        QTest::newRow("many sources over the limit")
            << withValue(withValue(m, "sources[0].count", 15'000'000), "sources[1]",
                         QJsonObject{{"id", 9}, {"shape", "ball"}, {"count", 15'000'000}})
            << "sources[1].count: brings the scene over 20000000 particles";
        QTest::newRow("1e6 frames") << withValue(m, "settings.durationFrames", 1e6)
                                    << "settings.durationFrames: must be in [1, 100000] (got 1000000)";
        QTest::newRow("time 1e6 frames") << withValue(m, "keyframes[0].arrival", 1e6)
                                         << "keyframes[0].arrival: is beyond the limit of 100000 frames (got 1000000)";
        QTest::newRow("1e308 coordinate") << withValue(m, "sources[0].center", QJsonArray{1e308, 0, 0})
                                          << "sources[0].center[0]: must be in [-1000000, 1000000] (got 1e+308)";
        QTest::newRow("1e308 vertex")
            << withValue(m, "shapes[0].polygons[0].outer[1]", QJsonArray{1e308, 0})
            << "shapes[0].polygons[0].outer[1][0]: must be in [-1000000, 1000000] (got 1e+308)";
        QTest::newRow("huge frame size") << withValue(m, "settings.width", 1e9)
                                         << "settings.width: must be in [1, 16384] (got 1000000000)";
        QJsonArray curve;
        for (int i = 0; i < 5000; ++i)
            curve.append(0.5);
        QTest::newRow("huge array") << withValue(m, "keyframes[0].weight", QJsonObject{{"curve", curve}})
                                    << "keyframes[0].weight.curve: has too many elements (5000 > 4096)";
        QTest::newRow("100 MB string")
            << withValue(m, "sources[0].name", QString(100 * 1024 * 1024 / 2, QLatin1Char('x')))
            << "sources[0].name: is too long (52428800 characters > 1048576)";
        QByteArray deep(100000, '[');
        QTest::newRow("deep nesting") << QByteArray("{\"format\": \"keyswarm\", \"version\": 1, \"x\": " + deep)
                                      << "not valid JSON at offset 1066: too deeply nested document";
    }

    void hostileSizesAreRefused()
    {
        QFETCH(QByteArray, json);
        QFETCH(QString, expected);
        QCOMPARE(loadError(json), expected);
    }

    void tooLargeFileIsNotParsed()
    {
        const QByteArray huge(kMaxFileBytes + 1, ' ');
        QCOMPARE(loadError(huge), QStringLiteral("document is too large (268435457 bytes > 268435456)"));
    }

    void migratesV0ToV1()
    {
        const QByteArray v0 = R"({"format": "keyswarm", "version": 0,
            "settings": {"fps": 24, "substeps": 2, "durationSeconds": 5, "viewCenter": [0.5, -0.25], "viewHeight": 3},
            "sources": [{"id": 1, "shape": "ball", "count": 100, "startSeconds": 0.5}],
            "forces": [{"id": 2, "kind": "wind", "startSeconds": 1, "endSeconds": 2.01}],
            "keyframes": [{"id": 3, "kind": "position", "activationSeconds": 1, "arrivalSeconds": 3.5,
                           "hold": {"durationSeconds": 1.5},
                           "target": {"kind": "snapshot", "snapshotSeconds": 0.25}}]})";
        const Scene s = SceneReader::read(v0);
        QCOMPARE(s.settings.durationFrames, 120);
        QCOMPARE(s.settings.viewCenterX, 0.5);
        QCOMPARE(s.settings.viewCenterY, -0.25);
        QCOMPARE(s.settings.viewHeight, 3.0);
        QCOMPARE(s.sources[0].startFrame, 12.0);
        QCOMPARE(s.forces[0].startFrame, 24.0);
        // 2.01 s * 24 fps = 48.24 frames: rounded to the nearest step (half a frame).
        QCOMPARE(*s.forces[0].endFrame, 48.0);
        QCOMPARE(s.keyframes[0].activation, 24.0);
        QCOMPARE(s.keyframes[0].arrival, 84.0);
        QCOMPARE(s.keyframes[0].hold.durationFrames, 36.0);
        QCOMPARE(s.keyframes[0].target.snapshotFrame, 6.0);

        // Saved again it is a v1 document that reads back the same.
        const QByteArray v1 = SceneWriter::write(s);
        QVERIFY(v1.contains("\"version\": 1"));
        QVERIFY(SceneReader::read(v1) == s);
    }

    void migrationErrorsUseTheNewPaths()
    {
        const QByteArray v0 = R"({"format": "keyswarm", "version": 0,
            "settings": {"fps": 30, "substeps": 4, "durationSeconds": 5},
            "keyframes": [{"id": 3, "kind": "attribute", "activationSeconds": 2, "arrivalSeconds": 1,
                           "attributes": {"size": 1}}]})";
        QCOMPARE(loadError(v0), QStringLiteral("keyframes[0].arrival: must be after activation"));
        QCOMPARE(migrateToCurrent(QJsonObject{{"version", 0}}).value("version").toInt(), kCurrentVersion);
        QCOMPARE(loadError(withValue(minimal(), "version", -1)), QStringLiteral("version: must be >= 0 (got -1)"));
    }

    void saveIsAtomic()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("scene.keyswarm");
        const Scene howdy = exampleScene("howdy");
        SceneWriter::writeFile(howdy, path);
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray before = f.readAll();
        f.close();
        QVERIFY(SceneReader::readFile(path) == howdy);

        // A write that fails half way (here: the file size limit, which holds even for root) must
        // leave the old file as it was.
        Scene bigger = exampleScene("image-morph");
        std::signal(SIGXFSZ, SIG_IGN);
        rlimit old{};
        getrlimit(RLIMIT_FSIZE, &old);
        rlimit tiny = old;
        tiny.rlim_cur = 0;
        QVERIFY(setrlimit(RLIMIT_FSIZE, &tiny) == 0);
        bool threw = false;
        try {
            SceneWriter::writeFile(bigger, path);
        } catch (const DocumentError& e) {
            threw = QString::fromStdString(e.what()).startsWith(path + ": ");
        }
        setrlimit(RLIMIT_FSIZE, &old);
        QVERIFY(threw);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), before);
        f.close();
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList{"scene.keyswarm"});

        // An unwritable folder (only meaningful when not root).
        if (geteuid() != 0) {
            QFile::setPermissions(dir.path(), QFileDevice::ReadOwner | QFileDevice::ExeOwner);
            QVERIFY_THROWS_EXCEPTION(DocumentError, SceneWriter::writeFile(bigger, path));
            QFile::setPermissions(dir.path(), QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
            QVERIFY(SceneReader::readFile(path) == howdy);
        }
    }

    void missingFileNamesIt()
    {
        try {
            SceneReader::readFile("/nonexistent/dir/x.keyswarm");
            QFAIL("read a missing file");
        } catch (const DocumentError& e) {
            QVERIFY(QString::fromStdString(e.what()).startsWith("/nonexistent/dir/x.keyswarm: cannot open"));
        }
    }
};

QTEST_GUILESS_MAIN(TestDocumentFormat)
#include "test_document_format.moc"
