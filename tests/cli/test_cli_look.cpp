// Issue 24, the volumetric look on the command line: a document with volumetric shading and a key
// light renders lit frames that differ from the additive ones, `render --from-cache` gives the same
// bytes as the render from the document (the manifest carries the look), --threads 1 and 2 agree,
// and a bad look value is refused in one line naming its JSON path, exit 2.

#include "cli_runner.h"

#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

namespace {

constexpr int kFirst = 104;
constexpr int kLast = 106;

QJsonObject letterS()
{
    return QJsonDocument::fromJson(readAll(example(QStringLiteral("letter-s")))).object();
}

/// letter-s with `look` merged into settings.look.
QJsonObject withLook(const QJsonObject& look)
{
    QJsonObject json = letterS();
    QJsonObject settings = json.value(QStringLiteral("settings")).toObject();
    QJsonObject merged = settings.value(QStringLiteral("look")).toObject();
    for (auto it = look.begin(); it != look.end(); ++it)
        merged.insert(it.key(), it.value());
    settings.insert(QStringLiteral("look"), merged);
    json.insert(QStringLiteral("settings"), settings);
    return json;
}

QJsonObject volumetricLook()
{
    return QJsonObject{
        {"shading", "volumetric"},
        {"lights", QJsonArray{QJsonObject{{"kind", "directional"}, {"direction", QJsonArray{-1.0, -0.5, -0.5}},
                                          {"color", QJsonArray{1.0, 0.95, 0.85}}, {"intensity", 2.0}},
                              QJsonObject{{"kind", "point"}, {"position", QJsonArray{0.0, 1.5, 1.0}},
                                          {"intensity", 0.5}}}},
        {"ambient", QJsonArray{0.05, 0.05, 0.08}},
        {"absorption", 2.0},
        {"phase", QJsonObject{{"g", 0.3}}},
        {"emission", 0.1}};
}

} // namespace

class TestCliLook : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_tmp;

    QString write(const QString& name, const QJsonObject& json)
    {
        const QString path = m_tmp.filePath(name);
        return writeAll(path, QJsonDocument(json).toJson()) ? path : QString();
    }

    CliResult render(const QStringList& extra)
    {
        return runKeyswarm(QStringList{QStringLiteral("render")} + extra);
    }

private slots:
    void initTestCase()
    {
        QVERIFY(QFile::exists(keyswarmExe()));
        QVERIFY(m_tmp.isValid());
    }

    void fromCacheIsByteIdentical()
    {
        const QString doc = write(QStringLiteral("lit.keyswarm"), withLook(volumetricLook()));
        const QString frames = QStringLiteral("%1-%2").arg(kFirst).arg(kLast);
        const QString cache = m_tmp.filePath(QStringLiteral("cache"));
        const QString twoThreads = m_tmp.filePath(QStringLiteral("two"));
        const QString again = m_tmp.filePath(QStringLiteral("again"));
        const QString plain = m_tmp.filePath(QStringLiteral("plain"));
        const QString size = QStringLiteral("160x90");
        CliResult r = render({doc, "-o", cache, "--size", size, "--frames", frames, "--ply", "--threads", "1"});
        KS_EXPECT_EXIT(r, 0);
        r = render({doc, "-o", twoThreads, "--size", size, "--frames", frames, "--threads", "2"});
        KS_EXPECT_EXIT(r, 0);
        r = render({"--from-cache", cache, "-o", again, "--threads", "2"});
        KS_EXPECT_EXIT(r, 0);
        const QString plainDoc = write(QStringLiteral("plain.keyswarm"), letterS());
        r = render({plainDoc, "-o", plain, "--size", size, "--frames", frames});
        KS_EXPECT_EXIT(r, 0);
        int compared = 0;
        for (const QString& name : QDir(cache).entryList({QStringLiteral("*.png")}, QDir::Files)) {
            const QByteArray lit = readAll(QDir(cache).filePath(name));
            QVERIFY2(!lit.isEmpty(), qPrintable(name));
            QVERIFY2(lit == readAll(QDir(twoThreads).filePath(name)), qPrintable(name + " --threads 1 vs 2"));
            QVERIFY2(lit == readAll(QDir(again).filePath(name)), qPrintable(name + " --from-cache"));
            QVERIFY2(lit != readAll(QDir(plain).filePath(name)), qPrintable(name + " the look changes the frame"));
            ++compared;
        }
        QCOMPARE(compared, kLast - kFirst + 1);
    }

    void badLookIsRefusedWithItsPath_data()
    {
        QTest::addColumn<QJsonObject>("look");
        QTest::addColumn<QString>("path");
        QTest::newRow("g outside (-1, 1)") << QJsonObject{{"phase", QJsonObject{{"g", 1.0}}}}
                                           << QStringLiteral("settings.look.phase.g");
        QTest::newRow("NaN intensity")
            << QJsonObject{{"lights", QJsonArray{QJsonObject{{"kind", "point"}, {"intensity", "NaN"}}}}}
            << QStringLiteral("settings.look.lights[0].intensity");
        QJsonArray many;
        for (int i = 0; i < 1000; ++i)
            many.append(QJsonObject{{"kind", "directional"}});
        QTest::newRow("1000 lights") << QJsonObject{{"lights", many}} << QStringLiteral("settings.look.lights");
    }

    void badLookIsRefusedWithItsPath()
    {
        QFETCH(QJsonObject, look);
        QFETCH(QString, path);
        const QString doc = write(QStringLiteral("bad.keyswarm"), withLook(look));
        const QString out = m_tmp.filePath(QStringLiteral("bad-out"));
        const CliResult r = render({doc, "-o", out});
        KS_EXPECT_EXIT(r, 2);
        QVERIFY2(r.err.contains(path), qPrintable(r.err));
        QCOMPARE(r.err.trimmed().count(QLatin1Char('\n')), 0);
        QVERIFY(!QFileInfo::exists(out));
    }
};

QTEST_GUILESS_MAIN(TestCliLook)
#include "test_cli_look.moc"
