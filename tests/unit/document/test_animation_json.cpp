// Animations in the file (issue 25): read, checked with messages naming the key, written canonically.
#include "document/animation_json.h"
#include "document/document_error.h"

#include <QJsonDocument>
#include <QTest>

using namespace ks::doc;

namespace {

FieldInfo strengthInfo()
{
    FieldInfo f{"strength", "Strength"};
    f.type = FieldType::Real;
    f.lo = 0.0;
    f.hi = 100.0;
    return f;
}

FieldInfo colourInfo()
{
    FieldInfo f{"color", "Colour"};
    f.type = FieldType::Color;
    f.lo = 0.0;
    f.hi = 1.0;
    return f;
}

QJsonValue json(const char* text)
{
    return QJsonDocument::fromJson(QByteArray(text)).object().value(QStringLiteral("v"));
}

QString errorOf(const char* text, const FieldInfo& f)
{
    try {
        readAnimation(json(text), f, QStringLiteral("forces[0].strength"));
    } catch (const DocumentError& e) {
        return QString::fromUtf8(e.what());
    }
    return {};
}

} // namespace

class TestAnimationJson : public QObject
{
    Q_OBJECT

private slots:
    void readsAndWritesCanonically()
    {
        const char* text = R"({"v": {"keys": [
            {"frame": 0, "value": 0, "interpolation": "bezier", "out": [20, 0], "in": [0, 0]},
            {"frame": 60, "value": 3, "in": [-20, 0.5]},
            {"frame": 90, "value": 1, "interpolation": "constant"}]}})";
        const ks::sim::Animation a = readAnimation(json(text), strengthInfo(), QStringLiteral("forces[0].strength"));
        QCOMPARE(a.keys.size(), std::size_t(3));
        QCOMPARE(a.keys[0].interpolation, ks::sim::Interpolation::Bezier);
        QCOMPARE(a.keys[0].out.time, 20.0);
        QCOMPARE(a.keys[1].in.value[0], 0.5);
        QCOMPARE(a.keys[1].interpolation, ks::sim::Interpolation::Linear);
        QCOMPARE(a.keys[2].interpolation, ks::sim::Interpolation::Constant);
        const QJsonObject written = writeAnimation(a);
        const QByteArray bytes = QJsonDocument(written).toJson(QJsonDocument::Compact);
        QCOMPARE(bytes, QByteArray(R"({"keys":[{"frame":0,"in":[0,0],"interpolation":"bezier","out":[20,0],"value":0},)"
                                   R"({"frame":60,"in":[-20,0.5],"value":3},{"frame":90,"interpolation":"constant","value":1}]})"));
        QCOMPARE(readAnimation(written, strengthInfo(), QString()), a);
    }

    void coloursKeyAllComponents()
    {
        const char* text = R"({"v": {"keys": [{"frame": 0, "value": [1, 0, 0, 1]},
                                              {"frame": 10, "value": [0, 0, 1, 0.5], "interpolation": "bezier", "in": [-2, 0, 0, 0, 0], "out": [3, 0, 0, 0, 0]}]}})";
        const ks::sim::Animation a = readAnimation(json(text), colourInfo(), QStringLiteral("sources[0].color"));
        QCOMPARE(a.components, 4);
        QCOMPARE(a.evaluate(5)[0], 0.5);
        QCOMPARE(a.evaluate(5)[3], 0.75);
        QCOMPARE(readAnimation(writeAnimation(a), colourInfo(), QString()), a);
    }

    void refusalsNameTheKey()
    {
        const FieldInfo f = strengthInfo();
        QCOMPARE(errorOf(R"({"v": {"keys": [{"frame": 0, "value": 0}, {"frame": 10, "value": 1}, {"frame": 10, "value": 2}]}})", f),
                 QStringLiteral("forces[0].strength.keys[2].frame: must be after the previous key's frame (10)"));
        QCOMPARE(errorOf(R"({"v": {"keys": [{"frame": 0, "value": 0}, {"frame": 10, "value": 200}]}})", f),
                 QStringLiteral("forces[0].strength.keys[1].value: must be in [0, 100] (is 200)"));
        QCOMPARE(errorOf(R"({"v": {"keys": [{"frame": 0, "value": "a lot"}]}})", f),
                 QStringLiteral("forces[0].strength.keys[0].value: must be a number, not a string"));
        QCOMPARE(errorOf(R"({"v": {"keys": [{"value": 1}]}})", f),
                 QStringLiteral("forces[0].strength.keys[0].frame: is missing"));
        QCOMPARE(errorOf(R"({"v": {"keys": []}})", f), QStringLiteral("forces[0].strength.keys: needs at least one key"));
        QVERIFY(errorOf(R"({"v": {"keys": [{"frame": 0, "value": 1, "interpolation": "smooth"}]}})", f)
                    .startsWith(QStringLiteral("forces[0].strength.keys[0].interpolation: unknown value \"smooth\"")));
        QCOMPARE(errorOf(R"({"v": {"keys": [{"frame": 0, "value": 1, "interpolation": "bezier", "out": [-1, 0]}]}})", f),
                 QStringLiteral("forces[0].strength.keys[0].out: must point forward in time (its frame offset must be >= 0)"));
        QCOMPARE(errorOf(R"({"v": {"keys": [{"frame": 0, "value": 1, "out": [1]}]}})", f),
                 QStringLiteral("forces[0].strength.keys[0].out: must have 2 numbers: a frame offset and 1 value offset (got 1)"));
        QCOMPARE(errorOf(R"({"v": {"keys": [{"frame": 0, "value": 1, "ease": 1}]}})", f),
                 QStringLiteral("forces[0].strength.keys[0].ease: unknown field"));
        QCOMPARE(errorOf(R"({"v": {"keys": [{"frame": 0, "value": 1}], "loop": true}})", f),
                 QStringLiteral("forces[0].strength.loop: unknown field"));
        QCOMPARE(errorOf(R"({"v": {"keys": [{"frame": 1e9, "value": 1}]}})", f),
                 QStringLiteral("forces[0].strength.keys[0].frame: must be in [-100000, 100000]"));
        QCOMPARE(errorOf(R"({"v": {"keys": [{"frame": 0, "value": [1, 2]}]}})", colourInfo()),
                 QStringLiteral("forces[0].strength.keys[0].value: must have 4 components (got 2)"));
    }
};

QTEST_GUILESS_MAIN(TestAnimationJson)
#include "test_animation_json.moc"
