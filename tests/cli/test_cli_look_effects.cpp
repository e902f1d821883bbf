// Issue 24: the look effects (motion blur, depth of field, glow) from the document to the frames:
// `render --from-cache` draws the same bytes, any thread count draws the same bytes, and bad
// values are refused with their JSON path (exit 2).
#include "cli_runner.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

namespace {

/// A small moving scene with a keyed camera and every look effect on.
QJsonObject lookScene()
{
    const QJsonObject look{{"softness", 0.8},
                           {"exposure", 3},
                           {"motionBlur", QJsonObject{{"shutterDegrees", 270}, {"samples", 6}}},
                           {"depthOfField", QJsonObject{{"focusDistance", 4.5}, {"fStop", 0.4}}},
                           {"glow", QJsonObject{{"threshold", 0.5}, {"radius", 6}, {"intensity", 1.5}}}};
    const QJsonObject camera{
        {"position", QJsonArray{0, 0, 5}},
        {"keys",
         QJsonArray{
             QJsonObject{{"frame", 0}, {"position", QJsonArray{-0.5, 0, 5}}, {"target", QJsonArray{0, 0, 0}}},
             QJsonObject{
                 {"frame", 6}, {"position", QJsonArray{0.5, 0.2, 4}}, {"target", QJsonArray{0, 0, 0}}}}}};
    const QJsonObject settings{{"fps", 24},    {"substeps", 2}, {"durationFrames", 8}, {"seed", 3},
                               {"width", 160}, {"height", 90},  {"look", look},        {"camera", camera}};
    const QJsonObject source{{"id", 1},
                             {"name", "ball"},
                             {"shape", "ball"},
                             {"center", QJsonArray{0, 0, 0}},
                             {"radius", 0.4},
                             {"count", 400},
                             {"color", QJsonArray{0.9, 0.7, 0.5, 0.5}},
                             {"size", 0.03},
                             {"velocity", QJsonArray{1.5, 0.4, -1}},
                             {"velocityJitter", 1}};
    return QJsonObject{
        {"format", "keyswarm"}, {"version", 1}, {"settings", settings}, {"sources", QJsonArray{source}}};
}

} // namespace

class TestCliLookEffects : public QObject
{
    Q_OBJECT

    QTemporaryDir m_tmp;

    QString writeScene(const QString& name, const QJsonObject& scene)
    {
        const QString path = m_tmp.filePath(name);
        writeAll(path, QJsonDocument(scene).toJson());
        return path;
    }

private slots:
    void initTestCase()
    {
        QVERIFY2(QFile::exists(keyswarmExe()), qPrintable(QStringLiteral("KEYSWARM_EXE: ") + keyswarmExe()));
        QVERIFY(m_tmp.isValid());
    }

    void fromCacheAndThreadsGiveTheSameBytes()
    {
        const QString file = writeScene("look.keyswarm", lookScene());
        const QString doc = m_tmp.filePath("doc"), one = m_tmp.filePath("one"),
                      cache = m_tmp.filePath("cache");
        const QString frames = QStringLiteral("2-4");
        CliResult r = runKeyswarm({"render", file, "-o", doc, "--frames", frames, "--ply", "--threads", "5"});
        KS_EXPECT_EXIT(r, 0);
        r = runKeyswarm({"render", file, "-o", one, "--frames", frames, "--threads", "1"});
        KS_EXPECT_EXIT(r, 0);
        r = runKeyswarm({"render", "--from-cache", doc, "-o", cache, "--frames", frames, "--threads", "2"});
        KS_EXPECT_EXIT(r, 0);
        for (const char* name : {"frame_0002.png", "frame_0003.png", "frame_0004.png"}) {
            const QByteArray reference = readAll(QDir(doc).filePath(name));
            QVERIFY2(!reference.isEmpty(), name);
            QVERIFY2(readAll(QDir(one).filePath(name)) == reference,
                     qPrintable(QStringLiteral("1 thread: ") + name));
            QVERIFY2(readAll(QDir(cache).filePath(name)) == reference,
                     qPrintable(QStringLiteral("--from-cache: ") + name));
        }
        // The effects are on: the same scene without them draws other bytes.
        QJsonObject plain = lookScene();
        QJsonObject settings = plain["settings"].toObject();
        settings["look"] = QJsonObject{{"softness", 0.8}, {"exposure", 3}};
        plain["settings"] = settings;
        const QString plainOut = m_tmp.filePath("plain");
        r = runKeyswarm({"render", writeScene("plain.keyswarm", plain), "-o", plainOut, "--frames", "3-3"});
        KS_EXPECT_EXIT(r, 0);
        QVERIFY(readAll(QDir(plainOut).filePath("frame_0003.png")) !=
                readAll(QDir(doc).filePath("frame_0003.png")));
    }

    void fastStreaksFromCacheGiveTheSameBytes()
    {
        // Particles that cross many sprite widths while the shutter is open are drawn at more
        // instants than the document's (ShutterSamples::piecesFor): the cache draws those too.
        QJsonObject scene = lookScene();
        QJsonArray sources = scene["sources"].toArray();
        QJsonObject source = sources[0].toObject();
        source["velocity"] = QJsonArray{30, 8, -4};
        source["velocityJitter"] = 10;
        sources[0] = source;
        scene["sources"] = sources;
        const QString file = writeScene("fast.keyswarm", scene);
        const QString doc = m_tmp.filePath("fast-doc"), cache = m_tmp.filePath("fast-cache");
        CliResult r = runKeyswarm({"render", file, "-o", doc, "--frames", "1-2", "--ply", "--threads", "5"});
        KS_EXPECT_EXIT(r, 0);
        r = runKeyswarm({"render", "--from-cache", doc, "-o", cache, "--threads", "1"});
        KS_EXPECT_EXIT(r, 0);
        for (const char* name : {"frame_0001.png", "frame_0002.png"}) {
            const QByteArray reference = readAll(QDir(doc).filePath(name));
            QVERIFY2(!reference.isEmpty(), name);
            QVERIFY2(readAll(QDir(cache).filePath(name)) == reference,
                     qPrintable(QStringLiteral("--from-cache: ") + name));
        }
    }

    void badValuesAreRefusedWithTheirPath_data()
    {
        QTest::addColumn<QString>("group");
        QTest::addColumn<QString>("key");
        QTest::addColumn<double>("value");
        QTest::newRow("negative shutter") << "motionBlur"
                                          << "shutterDegrees" << -10.0;
        QTest::newRow("shutter beyond 720") << "motionBlur"
                                            << "shutterDegrees" << 721.0;
        QTest::newRow("one sample") << "motionBlur"
                                    << "samples" << 1.0;
        QTest::newRow("negative f-stop") << "depthOfField"
                                         << "fStop" << -1.0;
        QTest::newRow("negative focus") << "depthOfField"
                                        << "focusDistance" << -3.0;
        QTest::newRow("huge glow radius") << "glow"
                                          << "radius" << 1e6;
        QTest::newRow("negative glow intensity") << "glow"
                                                 << "intensity" << -1.0;
    }
    void badValuesAreRefusedWithTheirPath()
    {
        QFETCH(QString, group);
        QFETCH(QString, key);
        QFETCH(double, value);
        QJsonObject scene = lookScene();
        QJsonObject settings = scene["settings"].toObject();
        QJsonObject look = settings["look"].toObject();
        QJsonObject g = look[group].toObject();
        g[key] = value;
        look[group] = g;
        settings["look"] = look;
        scene["settings"] = settings;
        const QString file = writeScene("bad.keyswarm", scene);
        const CliResult r = runKeyswarm({"validate", file});
        KS_EXPECT_EXIT(r, 2);
        const QString path = QStringLiteral("settings.look.%1.%2").arg(group, key);
        QVERIFY2(r.err.contains(path), qPrintable(r.err));
        QCOMPARE(r.err.trimmed().count('\n'), 0);
    }
};

QTEST_GUILESS_MAIN(TestCliLookEffects)
#include "test_cli_look_effects.moc"
