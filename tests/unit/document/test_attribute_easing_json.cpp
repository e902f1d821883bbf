// Issue 25 in the file: an attribute keyframe's easing (attributes.easing) and animated attribute
// targets ({"keys": [...]} in attributes.color / opacity / size / velocity): read, written back
// byte for byte, refused with the JSON path, and run by the engine (times in frames -> steps).
#include "document/document_error.h"
#include "document/scene_builder.h"
#include "document/scene_reader.h"
#include "document/scene_writer.h"
#include "sim/world.h"

#include <QDir>
#include <QTest>

using namespace ks;
using namespace ks::doc;

namespace {

// 200 particles, an attribute keyframe from frame 5 to 20 whose "attributes" object is `attributes`.
QByteArray sceneWith(const QByteArray& attributes)
{
    return QByteArray(R"({"format": "keyswarm", "version": 3,
        "settings": {"durationFrames": 40, "fps": 30, "substeps": 2, "seed": 3},
        "sources": [{"id": 1, "name": "ball", "shape": "ball", "radius": 1, "count": 200}],
        "keyframes": [{"id": 2, "name": "tint", "kind": "attribute", "activation": 5, "arrival": 20,
                       "attributes": )")
           + attributes + "}]}";
}

QString errorOf(const QByteArray& json)
{
    try {
        toSceneDef(SceneReader::read(json), QDir::current());
    } catch (const DocumentError& e) {
        return QString::fromUtf8(e.what());
    }
    return {};
}

} // namespace

class TestAttributeEasingJson : public QObject
{
    Q_OBJECT

private slots:
    void easingAndAnimatedTargetsRoundTrip()
    {
        const QByteArray json = sceneWith(R"({"easing": {"curve": "bezier", "out": [0.25, 0.1], "in": [0.5, 1]},
            "opacity": 0.5,
            "color": {"keys": [{"frame": 0, "value": [1, 0, 0, 1], "interpolation": "constant"}, {"frame": 30, "value": [0, 0, 1, 1]}]}})");
        const Scene scene = SceneReader::read(json);
        const Keyframe& k = scene.keyframes.front();
        QCOMPARE(k.attributes.easing.curve, sim::EasingCurve::Bezier);
        QCOMPARE(k.attributes.easing.out, Eigen::Vector2d(0.25, 0.1));
        QCOMPARE(k.attributes.easing.in, Eigen::Vector2d(0.5, 1.0));
        QCOMPARE(k.animations.size(), std::size_t(1));
        QCOMPARE(k.animations.at("attributes.color").keys.size(), std::size_t(2));
        // Save -> load -> save: the same scene and the same bytes.
        const QByteArray once = SceneWriter::write(scene);
        const Scene again = SceneReader::read(once);
        QVERIFY(again == scene);
        QCOMPARE(SceneWriter::write(again), once);
        QVERIFY(once.contains("\"easing\""));
        // The engine gets the easing and the curve in steps (substeps 2).
        const sim::SceneDef def = toSceneDef(scene, QDir::current());
        const sim::AttributeDef& a = def.keyframes.front().attributes;
        QCOMPARE(a.easing, k.attributes.easing);
        QCOMPARE(a.animations.size(), std::size_t(1));
        QCOMPARE(a.animations.front().param, sim::AttributeParam::Color);
        QCOMPARE(a.animations.front().curve.keys.back().time, 60.0);
        // ... and runs it: at arrival (frame 20, step 40) the colour is the curve's there, the
        // opacity the plain one.
        sim::World w(def);
        w.advanceTo(40);
        const auto* t = w.keyframeTargets(2);
        QVERIFY(t && !t->particles.empty());
        for (const auto i : t->particles) {
            QCOMPARE(w.particles().r()[i], 1.0f);
            QCOMPARE(w.particles().a()[i], 0.5f);
        }
    }

    void aDocumentWithoutEasingWritesNoEasing()
    {
        const QByteArray json = sceneWith(R"({"size": 2})");
        const Scene scene = SceneReader::read(json);
        QCOMPARE(scene.keyframes.front().attributes.easing, sim::EasingDef{});
        QVERIFY(scene.keyframes.front().animations.empty());
        const QByteArray out = SceneWriter::write(scene);
        QVERIFY(!out.contains("easing"));
        QVERIFY(!out.contains("\"keys\""));
        // A preset writes its name only (the handles belong to the custom curve).
        Scene eased = scene;
        eased.keyframes.front().attributes.easing.curve = sim::EasingCurve::EaseIn;
        const QByteArray easedOut = SceneWriter::write(eased);
        QVERIFY(easedOut.contains("\"curve\": \"easeIn\""));
        QVERIFY(!easedOut.contains("\"out\""));
    }

    void refusals_data()
    {
        QTest::addColumn<QByteArray>("attributes");
        QTest::addColumn<QString>("error");
        QTest::newRow("handle outside the square")
            << QByteArray(R"({"size": 1, "easing": {"curve": "bezier", "out": [1.5, 0]}})")
            << QStringLiteral("keyframes[0].attributes.easing.out[0]: must be in [0, 1] (got 1.5)");
        QTest::newRow("overshooting handle")
            << QByteArray(R"({"size": 1, "easing": {"curve": "bezier", "in": [0.5, 1.2]}})")
            << QStringLiteral("keyframes[0].attributes.easing.in[1]: must be in [0, 1] (got 1.2)");
        QTest::newRow("unknown easing")
            << QByteArray(R"({"size": 1, "easing": {"curve": "bouncy"}})")
            << QStringLiteral("keyframes[0].attributes.easing.curve: unknown value \"bouncy\" (expected one of \"linear\", "
                              "\"easeIn\", \"easeOut\", \"easeInOut\", \"hold\", \"bezier\")");
        QTest::newRow("opacity key above 1")
            << QByteArray(R"({"opacity": {"keys": [{"frame": 0, "value": 0.5}, {"frame": 10, "value": 1.5}]}})")
            << QStringLiteral("keyframes[0].attributes.opacity.keys[1].value: must be in [0, 1] (is 1.5)");
        QTest::newRow("size keys out of order")
            << QByteArray(R"({"size": {"keys": [{"frame": 10, "value": 1}, {"frame": 5, "value": 2}]}})")
            << QStringLiteral("keyframes[0].attributes.size.keys[1].frame: must be after the previous key's frame (10)");
    }

    void refusals()
    {
        QFETCH(QByteArray, attributes);
        QFETCH(QString, error);
        QCOMPARE(errorOf(sceneWith(attributes)), error);
    }
};

QTEST_APPLESS_MAIN(TestAttributeEasingJson)
#include "test_attribute_easing_json.moc"
