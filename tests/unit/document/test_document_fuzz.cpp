// A structure-aware mutation test of the loader: seeded mutants of the three examples (keys
// deleted, values replaced by other types, huge / negative / non-integral numbers, long strings,
// truncated text) must each load or throw DocumentError, and what loads must also save, reload
// equal, and build (toSceneDef) or throw DocumentError. Never a crash, never another exception.

#include "document/document_error.h"
#include "document/examples.h"
#include "document/scene_builder.h"
#include "document/scene_reader.h"
#include "document/scene_writer.h"
#include "base/rng.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

using namespace ks;
using namespace ks::doc;

namespace {

/// Counter-based choices (base/rng.h), so every run tests the same mutants.
struct Choices
{
    std::uint64_t seed;
    std::uint64_t counter = 0;
    std::uint64_t next(std::uint64_t n) { return sim::mix64(seed * 0x9e3779b97f4a7c15ULL + counter++) % n; }
};

QJsonValue hostileValue(Choices& c)
{
    static const QJsonValue kValues[] = {
        QJsonValue(), QJsonValue(true), QJsonValue(-1), QJsonValue(0), QJsonValue(1e308), QJsonValue(-1e308),
        QJsonValue(1e12), QJsonValue(0.5), QJsonValue(2.3), QJsonValue(4294967296.0), QJsonValue(-0.25),
        QJsonValue(QStringLiteral("")), QJsonValue(QStringLiteral("points")), QJsonValue(QStringLiteral("x")),
        QJsonValue(QJsonArray{}), QJsonValue(QJsonArray{1, 2}), QJsonValue(QJsonArray{0, 0, 0}),
        QJsonValue(QJsonObject{}), QJsonValue(1e6), QJsonValue(100001), QJsonValue(QJsonArray{1e308, 0, 0, 1})};
    return kValues[c.next(std::size(kValues))];
}

/// One mutation somewhere in the tree (depth-first, at a random depth).
QJsonValue mutate(const QJsonValue& v, Choices& c, int depth)
{
    const bool here = depth > 6 || c.next(4) == 0 || !(v.isObject() || v.isArray());
    if (here) {
        switch (c.next(6)) {
        case 0: return QJsonValue(QJsonValue::Undefined); // delete
        case 1: return hostileValue(c);
        case 2:
            if (v.isDouble())
                return v.toDouble() * (c.next(2) ? -1.0 : 1e9);
            return hostileValue(c);
        case 3:
            if (v.isDouble())
                return v.toDouble() + 0.1;
            return hostileValue(c);
        case 4: return QJsonValue(QString(static_cast<int>(c.next(3000)), QLatin1Char('z')));
        default:
            if (v.isArray()) {
                QJsonArray a = v.toArray();
                const QJsonValue first = a.isEmpty() ? QJsonValue(0) : a.first();
                for (int i = 0; i < 50; ++i)
                    a.append(first);
                return a;
            }
            return hostileValue(c);
        }
    }
    if (v.isObject()) {
        QJsonObject o = v.toObject();
        if (o.isEmpty())
            return hostileValue(c);
        const QStringList keys = o.keys();
        const QString key = keys[static_cast<qsizetype>(c.next(static_cast<std::uint64_t>(keys.size())))];
        const QJsonValue child = mutate(o.value(key), c, depth + 1);
        if (child.isUndefined())
            o.remove(key);
        else
            o.insert(key, child);
        if (c.next(8) == 0)
            o.insert(QStringLiteral("extra"), 1);
        return o;
    }
    QJsonArray a = v.toArray();
    if (a.isEmpty())
        return hostileValue(c);
    const auto i = static_cast<qsizetype>(c.next(static_cast<std::uint64_t>(a.size())));
    const QJsonValue child = mutate(a.at(i), c, depth + 1);
    if (child.isUndefined())
        a.removeAt(i);
    else
        a[i] = child;
    return a;
}

} // namespace

class TestDocumentFuzz : public QObject
{
    Q_OBJECT

private slots:
    void mutantsLoadOrFailCleanly()
    {
        const int mutantsPerExample = qEnvironmentVariableIntValue("KEYSWARM_FUZZ_MUTANTS") > 0
            ? qEnvironmentVariableIntValue("KEYSWARM_FUZZ_MUTANTS")
            : 700;
        int loaded = 0, refused = 0, built = 0;
        for (const QString& name : exampleNames()) {
            QFile f(examplePath(name));
            QVERIFY(f.open(QIODevice::ReadOnly));
            const QByteArray original = f.readAll();
            const QJsonObject root = QJsonDocument::fromJson(original).object();
            for (int m = 0; m < mutantsPerExample; ++m) {
                Choices c{static_cast<std::uint64_t>(qHash(name)) ^ static_cast<std::uint64_t>(m)};
                QByteArray bytes;
                if (c.next(10) == 0) {
                    bytes = original.left(static_cast<qsizetype>(c.next(static_cast<std::uint64_t>(original.size()))));
                } else {
                    QJsonValue v = root;
                    const int edits = 1 + static_cast<int>(c.next(3));
                    for (int e = 0; e < edits; ++e) {
                        const QJsonValue next = mutate(v, c, 0);
                        v = next.isObject() ? next : v;
                    }
                    bytes = QJsonDocument(v.toObject()).toJson();
                }
                try {
                    const Scene scene = SceneReader::read(bytes);
                    ++loaded;
                    const QByteArray saved = SceneWriter::write(scene);
                    const Scene again = SceneReader::read(saved);
                    QVERIFY2(again == scene, qPrintable(QString("%1 mutant %2 does not round-trip").arg(name).arg(m)));
                    // Building resolves assets and samples shapes: only for the cheap ones.
                    if (scene.shapes.empty() || scene.shapes[0].origin != ShapeOrigin::Text) {
                        try {
                            toSceneDef(scene, exampleDir());
                            ++built;
                        } catch (const DocumentError&) {
                        }
                    }
                } catch (const DocumentError& e) {
                    ++refused;
                    QVERIFY(std::string(e.what()).size() < 4096);
                }
            }
        }
        qInfo("%d mutants loaded (%d of them built), %d refused with a DocumentError", loaded, built, refused);
        QVERIFY(loaded > 0);
        QVERIFY(refused > 0);
    }
};

QTEST_GUILESS_MAIN(TestDocumentFuzz)
#include "test_document_fuzz.moc"
