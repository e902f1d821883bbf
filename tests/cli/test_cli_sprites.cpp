// Issue 24: sprites and motion blur from the document to the frames on the command line. An image
// sprite (a PNG next to the document, turned per particle and spinning) and a Gaussian render, and
// `render --from-cache` draws the same bytes (the manifest carries the sprite and its picture);
// a motion-blurred look alone also comes back byte for byte from the cache; a missing or broken
// picture is refused in one line with its JSON path, exit 2, writing no frame.
#include "cli_runner.h"

#include <QBuffer>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

namespace {

/// A small moving cloud in the flat 2D view.
QJsonObject spriteScene(const QJsonObject& look)
{
    const QJsonObject settings{{"fps", 24},    {"substeps", 2}, {"durationFrames", 8}, {"seed", 9},
                               {"width", 160}, {"height", 90},  {"look", look}};
    const QJsonObject source{{"id", 1},
                             {"name", "ball"},
                             {"shape", "ball"},
                             {"center", QJsonArray{0, 0, 0}},
                             {"radius", 0.5},
                             {"count", 300},
                             {"color", QJsonArray{0.9, 0.7, 0.5, 0.6}},
                             {"size", 0.06},
                             {"velocity", QJsonArray{1.5, 0.4, 0}},
                             {"velocityJitter", 1}};
    return QJsonObject{
        {"format", "keyswarm"}, {"version", 1}, {"settings", settings}, {"sources", QJsonArray{source}}};
}

/// A lopsided puff: opaque on its right, see-through elsewhere, so a turn shows.
QByteArray puffPng()
{
    QImage image(32, 32, QImage::Format_RGBA8888);
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) {
            const double dx = x + 0.5 - 16, dy = y + 0.5 - 16, ex = x + 0.5 - 22;
            const int alpha = ex * ex + dy * dy < 36 ? 255 : dx * dx + dy * dy < 196 ? 90 : 0;
            image.setPixelColor(x, y, QColor(255, 255, 255, alpha));
        }
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    image.save(&buffer, "PNG");
    return bytes;
}

} // namespace

class TestCliSprites : public QObject
{
    Q_OBJECT

    QTemporaryDir m_tmp;

    QString writeScene(const QString& name, const QJsonObject& scene)
    {
        const QString path = m_tmp.filePath(name);
        writeAll(path, QJsonDocument(scene).toJson());
        return path;
    }

    /// Renders `file` (frames 2-4) from the document with 5 threads and 1, then from its cache with 2:
    /// every frame's bytes must agree. Returns the document render's folder.
    QString expectSameBytesFromCache(const QString& file, const QString& tag)
    {
        const QString doc = m_tmp.filePath(tag + "-doc"), one = m_tmp.filePath(tag + "-one"),
                      cache = m_tmp.filePath(tag + "-cache");
        const QString frames = QStringLiteral("2-4");
        // From another folder than the document's: the picture is found next to the document.
        CliResult r = runKeyswarm({"render", file, "-o", doc, "--frames", frames, "--ply", "--threads", "5"},
                                  QDir::tempPath());
        if (r.exitCode != 0)
            qWarning("%s", qPrintable(r.err));
        [&] { KS_EXPECT_EXIT(r, 0); }();
        r = runKeyswarm({"render", file, "-o", one, "--frames", frames, "--threads", "1"});
        [&] { KS_EXPECT_EXIT(r, 0); }();
        r = runKeyswarm({"render", "--from-cache", doc, "-o", cache, "--frames", frames, "--threads", "2"});
        if (r.exitCode != 0)
            qWarning("%s", qPrintable(r.err));
        [&] { KS_EXPECT_EXIT(r, 0); }();
        for (const char* name : {"frame_0002.png", "frame_0003.png", "frame_0004.png"}) {
            const QByteArray reference = readAll(QDir(doc).filePath(name));
            [&] { QVERIFY2(!reference.isEmpty(), name); }();
            [&] {
                QVERIFY2(readAll(QDir(one).filePath(name)) == reference, qPrintable(tag + ": 1 thread: " + name));
            }();
            [&] {
                QVERIFY2(readAll(QDir(cache).filePath(name)) == reference,
                         qPrintable(tag + ": --from-cache: " + name));
            }();
        }
        return doc;
    }

private slots:
    void initTestCase()
    {
        QVERIFY2(QFile::exists(keyswarmExe()), qPrintable(QStringLiteral("KEYSWARM_EXE: ") + keyswarmExe()));
        QVERIFY(m_tmp.isValid());
        QVERIFY(QDir(m_tmp.path()).mkpath("sprites"));
        QVERIFY(writeAll(m_tmp.filePath("sprites/puff.png"), puffPng()));
    }

    void imageSpriteRendersAndComesBackFromTheCache()
    {
        const QJsonObject sprite{{"kind", "image"}, {"file", "sprites/puff.png"}, {"rotationJitter", 90},
                                 {"spin", 120}};
        const QString file = writeScene("image.keyswarm", spriteScene({{"exposure", 2}, {"sprite", sprite}}));
        const QString doc = expectSameBytesFromCache(file, "image");
        if (QTest::currentTestFailed())
            return;
        // The picture is what was drawn: the disc draws other bytes.
        const QString disc = m_tmp.filePath("disc");
        const CliResult r = runKeyswarm({"render", writeScene("disc.keyswarm", spriteScene({{"exposure", 2}})), "-o",
                                         disc, "--frames", "3-3"});
        KS_EXPECT_EXIT(r, 0);
        const QImage drawn(QDir(doc).filePath("frame_0003.png"));
        QVERIFY(!drawn.isNull());
        QVERIFY(drawn != QImage(QDir(disc).filePath("frame_0003.png")));
        // The manifest carries the picture itself: the cache draws without the document's folder.
        const QJsonObject manifest = QJsonDocument::fromJson(readAll(QDir(doc).filePath("manifest.json"))).object();
        const QJsonObject carried = manifest["render"].toObject()["sprite"].toObject();
        QCOMPARE(carried["kind"].toString(), QStringLiteral("image"));
        QCOMPARE(QByteArray::fromBase64(carried["image"].toString().toLatin1()), puffPng());
        // And a disc's manifest has no sprite at all (it stays as it was before sprites).
        const QJsonObject discManifest =
            QJsonDocument::fromJson(readAll(QDir(disc).filePath("manifest.json"))).object();
        QVERIFY(!discManifest["render"].toObject().contains("sprite"));
    }

    void gaussianAndVolumetricImageComeBackFromTheCache()
    {
        expectSameBytesFromCache(writeScene("gauss.keyswarm", spriteScene({{"sprite", QJsonObject{{"kind", "gaussian"}}}})),
                                 "gaussian");
        const QJsonObject look{
            {"shading", "volumetric"},
            {"lights", QJsonArray{QJsonObject{{"kind", "directional"}, {"direction", QJsonArray{-1, -0.5, -0.3}},
                                              {"intensity", 2}}}},
            {"sprite", QJsonObject{{"kind", "image"}, {"file", "sprites/puff.png"}, {"rotationJitter", 180}}}};
        expectSameBytesFromCache(writeScene("vol.keyswarm", spriteScene(look)), "volumetric-image");
    }

    // Issue 24's motion blur alone (no depth of field or glow to hide behind): the sub-frame
    // positions come from the stored velocity, which the PLY cache holds too.
    void motionBlurComesBackFromTheCache()
    {
        const QJsonObject blur{{"motionBlur", QJsonObject{{"shutterDegrees", 180}, {"samples", 8}}}, {"exposure", 2}};
        const QString doc = expectSameBytesFromCache(writeScene("blur.keyswarm", spriteScene(blur)), "blur");
        if (QTest::currentTestFailed())
            return;
        const QString sharp = m_tmp.filePath("sharp");
        const CliResult r =
            runKeyswarm({"render", writeScene("sharp.keyswarm", spriteScene({{"exposure", 2}})), "-o", sharp, "--frames", "3-3"});
        KS_EXPECT_EXIT(r, 0);
        QVERIFY(readAll(QDir(sharp).filePath("frame_0003.png")) != readAll(QDir(doc).filePath("frame_0003.png")));
        // With an image sprite too.
        QJsonObject both = blur;
        both["sprite"] = QJsonObject{{"kind", "image"}, {"file", "sprites/puff.png"}, {"spin", 200}};
        expectSameBytesFromCache(writeScene("blur-image.keyswarm", spriteScene(both)), "blur-image");
    }

    void unusablePicturesAreRefusedWithTheirPath_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("says");
        QTest::newRow("missing") << "sprites/nope.png" << "no such file";
        QTest::newRow("not a picture") << "broken.png" << "cannot decode";
    }
    void unusablePicturesAreRefusedWithTheirPath()
    {
        QFETCH(QString, file);
        QFETCH(QString, says);
        QVERIFY(writeAll(m_tmp.filePath("broken.png"), "this is not a PNG"));
        const QString scene = writeScene(
            "bad-sprite.keyswarm", spriteScene({{"sprite", QJsonObject{{"kind", "image"}, {"file", file}}}}));
        const QString out = m_tmp.filePath("refused-" + QString(QTest::currentDataTag()).replace(' ', '-'));
        for (const QStringList& args : {QStringList{"render", scene, "-o", out, "--frames", "0-1"},
                                        QStringList{"validate", scene}}) {
            const CliResult r = runKeyswarm(args);
            KS_EXPECT_EXIT(r, 2);
            QVERIFY2(r.err.contains("settings.look.sprite.file"), qPrintable(r.err));
            QVERIFY2(r.err.contains(says), qPrintable(r.err));
            QCOMPARE(r.err.trimmed().count('\n'), 0);
        }
        QVERIFY(QDir(out).entryList({"*.png"}, QDir::Files).isEmpty());
        // An image sprite that names no picture at all.
        const QString none =
            writeScene("no-sprite.keyswarm", spriteScene({{"sprite", QJsonObject{{"kind", "image"}}}}));
        const CliResult r = runKeyswarm({"validate", none});
        KS_EXPECT_EXIT(r, 2);
        QVERIFY2(r.err.contains("settings.look.sprite.file"), qPrintable(r.err));
        // A bad turn.
        const QString bad = writeScene(
            "bad-jitter.keyswarm",
            spriteScene({{"sprite", QJsonObject{{"kind", "image"}, {"file", "sprites/puff.png"}, {"rotationJitter", 400}}}}));
        const CliResult j = runKeyswarm({"validate", bad});
        KS_EXPECT_EXIT(j, 2);
        QVERIFY2(j.err.contains("settings.look.sprite.rotationJitter"), qPrintable(j.err));
    }
};

QTEST_GUILESS_MAIN(TestCliSprites)
#include "test_cli_sprites.moc"
