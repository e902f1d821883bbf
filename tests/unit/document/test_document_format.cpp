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

/// minimal() plus every issue-6 field: a circle and a polygon obstacle, a morph target with its own
/// morph settings, a plausibility block with every value away from its default.
QByteArray withIssue6Fields()
{
    return R"({"format": "keyswarm", "version": 2,
               "settings": {"fps": 30, "substeps": 4, "durationFrames": 100},
               "sources": [{"id": 1, "shape": "ball", "count": 10}],
               "shapes": [{"id": 2, "origin": "drawn",
                           "polygons": [{"outer": [[0, 0], [1, 0], [1, 1], [0, 1]]}]},
                          {"id": 4, "origin": "drawn",
                           "polygons": [{"outer": [[0, 0], [1, 0], [0.5, 1]]}]}],
               "keyframes": [{"id": 3, "kind": "position", "activation": 10, "arrival": 40,
                              "target": {"kind": "shape", "shape": 2, "morphFrom": 4,
                                         "morph": {"samples": 128, "stretchWeight": 2, "bendWeight": 0.5}},
                              "plausibility": {"enabled": true, "window": 16, "cadence": 3, "maxAttempts": 16,
                                               "threshold": 1.5, "level": 0.75, "sigmaD": 0.2, "k": 12,
                                               "c": 0.5, "viability": false, "detour": 0.25}}],
               "obstacles": [{"id": 5, "name": "rock", "kind": "circle", "center": [0.5, -0.25], "radius": 0.2,
                              "restitution": 0.6, "friction": 0.4},
                             {"id": 6, "kind": "polygon", "fromShape": 4, "enabled": false}]})";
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

    void readsIssue6Fields()
    {
        const Scene s = SceneReader::read(withIssue6Fields());
        const Keyframe& k = s.keyframes[0];
        QCOMPARE(k.target.morphFrom, std::optional<std::uint32_t>(4));
        QCOMPARE(k.target.morph.samples, 128);
        QCOMPARE(k.target.morph.stretchWeight, 2.0);
        QCOMPARE(k.target.morph.bendWeight, 0.5);
        const sim::PlausibilityDef& p = k.plausibility;
        QVERIFY(p.enabled);
        QCOMPARE(p.window, std::int64_t(16));
        QCOMPARE(p.cadence, std::int64_t(3));
        QCOMPARE(p.maxAttempts, 16);
        QCOMPARE(p.threshold, 1.5);
        QCOMPARE(p.level, 0.75);
        QCOMPARE(p.sigmaD, 0.2);
        QCOMPARE(p.k, 12.0);
        QCOMPARE(p.c, 0.5);
        QVERIFY(!p.viability);
        QCOMPARE(p.detour, 0.25);
        QCOMPARE(s.obstacles.size(), std::size_t(2));
        const sim::ObstacleDef& c = s.obstacles[0].def;
        QCOMPARE(c.id, 5u);
        QCOMPARE(c.name, std::string("rock"));
        QCOMPARE(c.kind, sim::ObstacleKind::Circle);
        QCOMPARE(c.center, sim::Vec3(0.5, -0.25, 0.0));
        QCOMPARE(c.radius, 0.2);
        QCOMPARE(c.restitution, 0.6);
        QCOMPARE(c.friction, 0.4);
        QVERIFY(!s.obstacles[0].fromShape);
        QCOMPARE(s.obstacles[1].def.kind, sim::ObstacleKind::Polygon);
        QCOMPARE(s.obstacles[1].fromShape, std::optional<std::uint32_t>(4));
        QVERIFY(!s.obstacles[1].def.enabled);
        QVERIFY(s.findObstacle(6) == &s.obstacles[1]);
        QCOMPARE(s.nextId(), 7u);
    }

    void issue6FieldsRoundTrip()
    {
        const Scene first = SceneReader::read(withIssue6Fields());
        const QByteArray saved = SceneWriter::write(first);
        const Scene second = SceneReader::read(saved);
        QVERIFY(first == second);
        QCOMPARE(SceneWriter::write(second), saved);
        // Equality sees every new field.
        auto changed = [&](auto edit) {
            Scene s = first;
            edit(s);
            return !(s == first);
        };
        QVERIFY(changed([](Scene& s) { s.keyframes[0].plausibility.detour = 0.5; }));
        QVERIFY(changed([](Scene& s) { s.keyframes[0].plausibility.window = 0; }));
        QVERIFY(changed([](Scene& s) { s.keyframes[0].target.morphFrom.reset(); }));
        QVERIFY(changed([](Scene& s) { s.keyframes[0].target.morph.bendWeight = 1.0; }));
        QVERIFY(changed([](Scene& s) { s.obstacles[0].def.friction = 0.0; }));
        QVERIFY(changed([](Scene& s) { s.obstacles[1].fromShape = 2; }));
        QVERIFY(changed([](Scene& s) { s.obstacles.pop_back(); }));
        // Defaults are not written: a v1-style scene saves without the new keys.
        const QByteArray plain = SceneWriter::write(SceneReader::read(minimal()));
        QVERIFY(!plain.contains("plausibility"));
        QVERIFY(!plain.contains("morph"));
        QVERIFY(!plain.contains("obstacles"));
    }

    void issue6ValidationNamesThePath_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("expected");
        const QByteArray m = withIssue6Fields();
        const QString pl = QStringLiteral("keyframes[0].plausibility.");
        const QString ob = QStringLiteral("obstacles[0].");
        auto row = [&](const char* name, const QString& path, const QJsonValue& v, const char* message) {
            QTest::newRow(name) << withValue(m, path, v) << path + QStringLiteral(": ") + QLatin1String(message);
        };
        row("window negative", pl + "window", -1, "must be in [0, 100000] (got -1)");
        row("window huge", pl + "window", 1e6, "must be in [0, 100000] (got 1000000)");
        row("window fraction", pl + "window", 2.5, "must be an integer (got 2.5)");
        row("cadence zero", pl + "cadence", 0, "must be in [1, 100000000] (got 0)");
        row("maxAttempts zero", pl + "maxAttempts", 0, "must be in [1, 64] (got 0)");
        row("maxAttempts huge", pl + "maxAttempts", 1e9, "must be in [1, 64] (got 1000000000)");
        row("threshold zero", pl + "threshold", 0, "must be in (0, 1000000] (got 0)");
        row("threshold negative", pl + "threshold", -1, "must be in (0, 1000000] (got -1)");
        row("level zero", pl + "level", 0, "must be in (0, 1] (got 0)");
        row("level above one", pl + "level", 1.5, "must be in (0, 1] (got 1.5)");
        row("sigmaD zero", pl + "sigmaD", 0, "must be in (0, 1000000] (got 0)");
        row("k negative", pl + "k", -1, "must be in [0, 1000000] (got -1)");
        row("c negative", pl + "c", -0.5, "must be in [0, 1000000] (got -0.5)");
        row("detour negative", pl + "detour", -1, "must be in [0, 1000000] (got -1)");
        row("enabled type", pl + "enabled", "yes", "must be true or false, not a string");
        row("plausibility typo", pl + "windw", 8, "unknown field");
        row("plausibility type", QStringLiteral("keyframes[0].plausibility"), 3, "must be an object, not a number");
        row("samples small", QStringLiteral("keyframes[0].target.morph.samples"), 4, "must be in [8, 4096] (got 4)");
        row("samples huge", QStringLiteral("keyframes[0].target.morph.samples"), 1e6,
            "must be in [8, 4096] (got 1000000)");
        row("stretch negative", QStringLiteral("keyframes[0].target.morph.stretchWeight"), -1,
            "must be in [0, 1000000] (got -1)");
        row("bend negative", QStringLiteral("keyframes[0].target.morph.bendWeight"), -0.1,
            "must be in [0, 1000000] (got -0.1)");
        row("morph typo", QStringLiteral("keyframes[0].target.morph.sample"), 8, "unknown field");
        row("morphFrom dangling", QStringLiteral("keyframes[0].target.morphFrom"), 99, "names no shape (99)");
        row("morphFrom type", QStringLiteral("keyframes[0].target.morphFrom"), "square",
            "must be an integer, not a string");
        row("radius negative", ob + "radius", -0.1, "must be in (0, 1000000] (got -0.1)");
        row("radius zero", ob + "radius", 0, "must be in (0, 1000000] (got 0)");
        row("radius huge", ob + "radius", 1e308, "must be in (0, 1000000] (got 1e+308)");
        row("restitution above one", ob + "restitution", 1.5, "must be in [0, 1] (got 1.5)");
        row("friction negative", ob + "friction", -0.5, "must be in [0, 1] (got -0.5)");
        row("center short", ob + "center", QJsonArray{1}, "must have 2 components (got 1)");
        QTest::newRow("center huge") << withValue(m, ob + "center", QJsonArray{1e308, 0})
                                     << "obstacles[0].center[0]: must be in [-1000000, 1000000] (got 1e+308)";
        row("kind unknown", ob + "kind", "cone",
            "unknown value \"cone\" (expected one of \"circle\", \"polygon\", \"sphere\", \"box\", \"mesh\")");
        row("obstacle typo", ob + "radious", 1, "unknown field");
        row("fromShape dangling", QStringLiteral("obstacles[1].fromShape"), 42, "names no shape (42)");
        row("duplicate obstacle id", QStringLiteral("obstacles[1].id"), 5,
            "5 is used twice (ids are unique across sources, forces, shapes, keyframes and obstacles)");
        row("obstacle id clash with a shape", QStringLiteral("obstacles[0].id"), 2,
            "2 is used twice (ids are unique across sources, forces, shapes, keyframes and obstacles)");
        row("obstacles type", QStringLiteral("obstacles"), QJsonObject{}, "must be an array, not an object");
        QTest::newRow("polygon without shape") << withoutKey(m, "obstacles[1].fromShape")
                                               << "obstacles[1].fromShape: is missing";
        QTest::newRow("obstacle without kind") << withoutKey(m, "obstacles[0].kind") << "obstacles[0].kind: is missing";
        QTest::newRow("morphFrom on a points target")
            << withValue(withValue(m, "keyframes[0].target.kind", "points"), "keyframes[0].target.points",
                         QJsonArray{QJsonArray{0, 0, 0}})
            << "keyframes[0].target.morphFrom: needs a target of kind \"shape\"";
    }

    void issue6ValidationNamesThePath()
    {
        QFETCH(QByteArray, json);
        QFETCH(QString, expected);
        QCOMPARE(loadError(json), expected);
    }

    void nonFiniteValuesAreRefusedAtTheirPath()
    {
        // JSON text cannot hold NaN or infinity, but the editor's SetValue hands QJsonValues over
        // directly: the item readers must refuse them too.
        const Scene s = SceneReader::read(withIssue6Fields());
        const Settings& st = s.settings;
        auto keyframeError = [&](const char* key, double v) {
            QJsonObject k = SceneWriter::keyframeJson(s.keyframes[0]);
            QJsonObject p = k.value("plausibility").toObject();
            p.insert(QLatin1String(key), v);
            k.insert("plausibility", p);
            try {
                SceneReader::readKeyframe(k, "keyframes[0]", st);
            } catch (const DocumentError& e) {
                return QString::fromStdString(e.what());
            }
            return QString();
        };
        const double nan = std::numeric_limits<double>::quiet_NaN();
        const double inf = std::numeric_limits<double>::infinity();
        QCOMPARE(keyframeError("sigmaD", nan), QStringLiteral("keyframes[0].plausibility.sigmaD: must be a finite number"));
        QCOMPARE(keyframeError("k", inf), QStringLiteral("keyframes[0].plausibility.k: must be a finite number"));
        QCOMPARE(keyframeError("window", nan), QStringLiteral("keyframes[0].plausibility.window: must be a finite number"));
        QCOMPARE(keyframeError("maxAttempts", inf),
                 QStringLiteral("keyframes[0].plausibility.maxAttempts: must be a finite number"));
        auto obstacleError = [&](const char* key, const QJsonValue& v) {
            QJsonObject o = SceneWriter::obstacleJson(s.obstacles[0]);
            o.insert(QLatin1String(key), v);
            try {
                SceneReader::readObstacle(o, "obstacles[0]");
            } catch (const DocumentError& e) {
                return QString::fromStdString(e.what());
            }
            return QString();
        };
        QCOMPARE(obstacleError("radius", nan), QStringLiteral("obstacles[0].radius: must be a finite number"));
        QCOMPARE(obstacleError("restitution", -inf), QStringLiteral("obstacles[0].restitution: must be a finite number"));
        QCOMPARE(obstacleError("center", QJsonArray{nan, 0.0}), QStringLiteral("obstacles[0].center[0]: must be a finite number"));
        QCOMPARE(obstacleError("radius", 0.5), QString());
    }

    void readsTheModel()
    {
        const Scene s = SceneReader::read(minimal());
        QCOMPARE(s.settings.durationFrames, 100);
        QCOMPARE(s.sources.size(), std::size_t(1));
        QCOMPARE(s.sources[0].def.count, std::uint64_t(10));
        QCOMPARE(s.keyframes[0].activation, 10.0);
        QCOMPARE(s.keyframes[0].target.shape, 2u);
        QCOMPARE(s.shapes[0].paths.paths[0].nodes.size(), std::size_t(4));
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
                                         "shapes, keyframes and obstacles)";
        QTest::newRow("colour range") << withValue(m, "sources[0].color", QJsonArray{1, 1, 1, 2})
                                      << "sources[0].color[3]: must be in [0, 1] (got 2)";
        QTest::newRow("short vector") << withValue(m, "sources[0].center", QJsonArray{1, 1})
                                      << "sources[0].center: must have 3 components (got 2)";
        QTest::newRow("polygon too small") << withValue(m, "shapes[0].polygons[0].outer", QJsonArray{QJsonArray{0, 0}})
                                           << "shapes[0].polygons[0].outer: needs at least 3 points (got 1)";
        QTest::newRow("wrong format") << withValue(m, "format", "blender") << "format: must be \"keyswarm\"";
        QTest::newRow("newer version")
            << withValue(m, "version", 7) << "version: 7 is newer than this Keyswarm understands (3); update Keyswarm";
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
                                        << "shapes[0].polygons: unknown field"; // only drawn shapes' polygons migrate to paths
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
                                        << "sources[0].count: must be in [0, 10000000] (got 1e+12)";
        QTest::newRow("many sources over the limit")
            << withValue(withValue(m, "sources[0].count", 6'000'000), "sources[1]",
                         QJsonObject{{"id", 9}, {"shape", "ball"}, {"count", 6'000'000}})
            << "sources[1].count: brings the scene over 10000000 particles";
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
        QTest::newRow("huge array") << withValue(m, "keyframes[0].weight", QJsonObject{{"function", "curve"}, {"curve", curve}})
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

        // Saved again it is a current-version document that reads back the same.
        const QByteArray saved = SceneWriter::write(s);
        QVERIFY(saved.contains("\"version\": 3"));
        QVERIFY(SceneReader::read(saved) == s);
    }

    void migratesV1ToV2()
    {
        // A v1 document (before obstacles, plausibility and morphs): identity plus defaults.
        QJsonObject v1 = QJsonDocument::fromJson(minimal()).object();
        QCOMPARE(v1.value("version").toInt(), 1);
        const QJsonObject v2 = migrateV1ToV2(v1);
        QCOMPARE(v2.value("version").toInt(), 2);
        QJsonObject rest = v2;
        rest.insert("version", 1);
        QCOMPARE(rest, v1);
        QCOMPARE(migrateToCurrent(v1), migrateV2ToV3(v2));

        const Scene s = SceneReader::read(minimal());
        QVERIFY(s.obstacles.empty());
        QVERIFY(!s.keyframes[0].plausibility.enabled);
        QVERIFY(!s.keyframes[0].target.morphFrom);
        const sim::PlausibilityDef dp;
        QCOMPARE(s.keyframes[0].plausibility.window, dp.window);
        QCOMPARE(s.keyframes[0].target.morph.samples, geometry::MorphDef{}.samples);
        // It saves as v3 and reads back the same scene; the bytes read as v2 give it again.
        const QByteArray saved = SceneWriter::write(s);
        QVERIFY(saved.contains("\"version\": 3"));
        QVERIFY(SceneReader::read(saved) == s);
        QVERIFY(SceneReader::read(withValue(minimal(), "version", 2)) == s);
        // The v1 examples migrate too.
        for (const QString& n : exampleNames()) {
            const QJsonObject raw = QJsonDocument::fromJson(exampleBytes(n)).object();
            if (raw.value("version").toInt() == 1)
                QVERIFY(SceneReader::read(exampleBytes(n)) == SceneReader::read(withValue(exampleBytes(n), "version", 2)));
        }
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
