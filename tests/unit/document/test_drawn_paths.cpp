// Drawn shapes as Bézier paths in the file: the v2 -> v3 migration of polygons (same area, same
// target), byte-identical save -> load -> save of curves, and every malformed path refused at its
// JSON path.

#include "document/document_error.h"
#include "document/migrations.h"
#include "document/scene_builder.h"
#include "document/scene_reader.h"
#include "document/scene_writer.h"
#include "geometry/shape_validation.h"
#include "json_edit.h"

#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTest>

#include <cmath>

using namespace ks;
using namespace ks::doc;
using ks::doc::test::withValue;

namespace {

QString loadError(const QByteArray& json)
{
    try {
        SceneReader::read(json);
    } catch (const DocumentError& e) {
        return QString::fromStdString(e.what());
    }
    return {};
}

/// A v2 document: a square with a square hole (ring orientations as a user typed them, both
/// counter-clockwise) and a triangle, and a keyframe forming the first.
QByteArray v2WithHoles()
{
    return R"({"format": "keyswarm", "version": 2,
               "settings": {"fps": 30, "substeps": 4, "durationFrames": 100},
               "sources": [{"id": 1, "shape": "ball", "count": 500}],
               "shapes": [{"id": 2, "origin": "drawn",
                           "polygons": [{"outer": [[0, 0], [4, 0], [4, 4], [0, 4]],
                                         "holes": [[[1, 1], [3, 1], [3, 3], [1, 3]]]},
                                        {"outer": [[5, 0], [6, 0], [5.5, 1]]}]},
                          {"id": 4, "origin": "drawn",
                           "polygons": [{"outer": [[0, 0], [1, 0], [0.5, 1]]}]}],
               "keyframes": [{"id": 3, "kind": "position", "activation": 10, "arrival": 40,
                              "target": {"kind": "shape", "shape": 2}}]})";
}

/// A v3 document with curves: a circle, an open curved path, even-odd.
QByteArray v3Curves()
{
    return R"({"format": "keyswarm", "version": 3,
               "settings": {"fps": 30, "substeps": 4, "durationFrames": 100},
               "sources": [{"id": 1, "shape": "ball", "count": 10}],
               "shapes": [{"id": 2, "origin": "drawn", "fillRule": "evenOdd",
                           "paths": [{"closed": true, "nodes": [
                                        {"p": [0, 0.5], "in": [-1.2, 1.3], "out": [1.2, 1.3]},
                                        {"p": [0, -1], "in": [1.3, 0.1], "out": [-1.3, 0.1]}]},
                                     {"closed": false, "nodes": [{"p": [2, 0]}, {"p": [3, 0], "in": [2.5, 1]},
                                                                 {"p": [3, 1]}]}]}],
               "keyframes": [{"id": 3, "kind": "position", "activation": 10, "arrival": 40,
                              "target": {"kind": "shape", "shape": 2}}]})";
}

} // namespace

class TestDrawnPaths : public QObject
{
    Q_OBJECT

private slots:
    void polygonsMigrateToCornerPaths()
    {
        const Scene s = SceneReader::read(v2WithHoles());
        const Shape& a = s.shapes[0];
        QCOMPARE(a.paths.paths.size(), std::size_t(3)); // outer, hole, triangle
        QCOMPARE(a.paths.rule, geometry::FillRule::EvenOdd);
        for (const auto& path : a.paths.paths) {
            QVERIFY(path.closed);
            for (const auto& n : path.nodes)
                QVERIFY(!n.in && !n.out);
        }
        QCOMPARE(s.shapes[1].paths.rule, geometry::FillRule::NonZero); // no holes: the default
        // The same target: exactly the polygons version 2 sampled.
        geometry::Shape old;
        old.parts.push_back({geometry::Ring{{{0, 0}, {4, 0}, {4, 4}, {0, 4}}},
                             {geometry::Ring{{{1, 1}, {3, 1}, {3, 3}, {1, 3}}}}});
        old.parts.push_back({geometry::Ring{{{5, 0}, {6, 0}, {5.5, 1}}}, {}});
        QCOMPARE(resolveShape(s, 0, QDir::current()).shape, geometry::normalized(old));
        QCOMPARE(geometry::area(resolveShape(s, 0, QDir::current()).shape), 12.5);
        // Saved, it is a version-3 document with paths, and reads back the same scene.
        const QByteArray saved = SceneWriter::write(s);
        QVERIFY(saved.contains("\"version\": 3"));
        QVERIFY(saved.contains("\"paths\""));
        QVERIFY(!saved.contains("\"polygons\""));
        QVERIFY(SceneReader::read(saved) == s);
        // The engine samples exactly that shape, so the particles land where they did before.
        const sim::SceneDef def = toSceneDef(s, QDir::current());
        QCOMPARE(def.keyframes.size(), std::size_t(1));
        QVERIFY(def.keyframes[0].target.shape == geometry::normalized(old));
    }

    void migrationKeepsPolygonMessages()
    {
        QCOMPARE(loadError(withValue(v2WithHoles(), "shapes[1].polygons[0].outer", QJsonArray{QJsonArray{0, 0}})),
                 QStringLiteral("shapes[1].polygons[0].outer: needs at least 3 points (got 1)"));
    }

    void curvesRoundTripByteIdentical()
    {
        const Scene s = SceneReader::read(v3Curves());
        const Shape& shape = s.shapes[0];
        QCOMPARE(shape.paths.rule, geometry::FillRule::EvenOdd);
        QCOMPARE(shape.paths.paths.size(), std::size_t(2));
        QVERIFY(!shape.paths.paths[1].closed);
        QCOMPARE(*shape.paths.paths[0].nodes[0].out, geometry::Point(1.2, 1.3));
        QVERIFY(!shape.paths.paths[1].nodes[0].in && !shape.paths.paths[1].nodes[0].out);
        QVERIFY(shape.paths.paths[1].nodes[1].in && !shape.paths.paths[1].nodes[1].out);
        const QByteArray once = SceneWriter::write(s);
        const Scene back = SceneReader::read(once);
        QVERIFY(back == s);
        QCOMPARE(SceneWriter::write(back), once);
        // The target is the flattened curve's area (a heart and a closed-up open path).
        QVERIFY(geometry::area(resolveShape(s, 0, QDir::current()).shape) > 2.0);
    }

    void ellipseAndRoundedRectangleRoundTrip()
    {
        Scene s = SceneReader::read(v3Curves());
        s.shapes[0].paths.paths = {geometry::ellipsePath({0.1, 0.2}, 0.7, 0.3),
                                   geometry::roundedRectPath({2, 2}, {3, 2.5}, 0.1)};
        s.shapes[0].paths.rule = geometry::FillRule::NonZero;
        const QByteArray once = SceneWriter::write(s);
        QVERIFY(SceneReader::read(once) == s);
        QCOMPARE(SceneWriter::write(SceneReader::read(once)), once);
        const double a = geometry::area(resolveShape(s, 0, QDir::current()).shape);
        const double exact = M_PI * 0.7 * 0.3 + 0.5 - (4.0 - M_PI) * 0.01;
        QVERIFY2(std::abs(a - exact) / exact < 1e-3, qPrintable(QString::number(a)));
    }

    void malformedPathsNameTheirPlace_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("expected");
        const QByteArray m = v3Curves();
        QTest::newRow("no paths") << withValue(m, "shapes[0].paths", QJsonArray{})
                                  << "shapes[0].paths: has no paths";
        QTest::newRow("not an array") << withValue(m, "shapes[0].paths", 3)
                                      << "shapes[0].paths: must be an array of paths, not a number";
        QTest::newRow("one node") << withValue(m, "shapes[0].paths[1].nodes", QJsonArray{QJsonObject{{"p", QJsonArray{0, 0}}}})
                                  << "shapes[0].paths[1].nodes: needs at least 2 nodes (got 1)";
        QTest::newRow("bad handle") << withValue(m, "shapes[0].paths[0].nodes[1].in", QJsonArray{1e308, 0})
                                    << "shapes[0].paths[0].nodes[1].in[0]: must be in [-1000000, 1000000] (got 1e+308)";
        QTest::newRow("node not an object") << withValue(m, "shapes[0].paths[0].nodes[0]", 7)
                                            << "shapes[0].paths[0].nodes[0]: must be an object {\"p\": [x, y]}, not a number";
        QTest::newRow("typo in a node") << withValue(m, "shapes[0].paths[0].nodes[0].ot", QJsonArray{0, 0})
                                        << "shapes[0].paths[0].nodes[0].ot: unknown field";
        QTest::newRow("missing p") << withValue(m, "shapes[0].paths[0].nodes[0]", QJsonObject{{"in", QJsonArray{0, 0}}})
                                   << "shapes[0].paths[0].nodes[0].p: is missing";
        QTest::newRow("fill rule") << withValue(m, "shapes[0].fillRule", "winding")
                                   << "shapes[0].fillRule: unknown value \"winding\" (expected one of \"nonzero\", \"evenOdd\")";
        QTest::newRow("closed type") << withValue(m, "shapes[0].paths[0].closed", "yes")
                                     << "shapes[0].paths[0].closed: must be true or false, not a string";
    }
    void malformedPathsNameTheirPlace()
    {
        QFETCH(QByteArray, json);
        QFETCH(QString, expected);
        QCOMPARE(loadError(json), expected);
    }

    void polygonsInAVersion3DocumentAreUnknown()
    {
        QByteArray m = withValue(v3Curves(), "shapes[0].polygons", QJsonArray{});
        QCOMPARE(loadError(m), QStringLiteral("shapes[0].polygons: unknown field"));
    }
};

QTEST_GUILESS_MAIN(TestDrawnPaths)
#include "test_drawn_paths.moc"
