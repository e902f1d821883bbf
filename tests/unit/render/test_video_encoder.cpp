#include "render/video_encoder.h"

#include <QDir>
#include <QFile>
#include <QImage>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace ks::render;

namespace {

QImage testFrame(int width, int height, int frame)
{
    QImage image(width, height, QImage::Format_RGBX8888);
    image.fill(QColor(20, 20, 40));
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width / 4; ++x)
            image.setPixelColor((x + frame * 3) % width, y, QColor(240, 200, 80));
    return image;
}

/// Frames ffprobe counts in a video, or -1 when ffprobe is not installed or fails.
int probeFrameCount(const QString& path)
{
    const QString ffprobe = QStandardPaths::findExecutable("ffprobe");
    if (ffprobe.isEmpty())
        return -1;
    QProcess probe;
    probe.start(ffprobe, {"-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                          "stream=nb_read_frames", "-of", "default=nokey=1:noprint_wrappers=1", path});
    if (!probe.waitForFinished(60000) || probe.exitCode() != 0)
        return -1;
    return probe.readAllStandardOutput().trimmed().toInt();
}

} // namespace

class TestVideoEncoder : public QObject
{
    Q_OBJECT

private slots:
    void missingFfmpegIsAClearError()
    {
        QTemporaryDir dir;
        QTemporaryDir emptyBin;
        const QByteArray savedPath = qgetenv("PATH");
        qputenv("PATH", emptyBin.path().toLocal8Bit());
        VideoEncoder encoder;
        VideoDef def;
        def.path = dir.filePath("preview.mp4");
        def.width = 64;
        def.height = 48;
        QString error;
        const bool started = encoder.start(def, &error);
        qputenv("PATH", savedPath);
        QVERIFY(!started);
        QVERIFY2(error.contains("ffmpeg") && error.contains("not found") && error.contains("preview.mp4"),
                 qPrintable(error));
        QVERIFY(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).isEmpty());
    }

    void badRequestsAreRefused()
    {
        QTemporaryDir dir;
        VideoEncoder encoder;
        VideoDef def;
        def.width = 64;
        def.height = 48;
        QString error;
        def.path = dir.filePath("preview.avi");
        QVERIFY(!encoder.start(def, &error));
        QVERIFY2(error.contains(".mp4 or .gif"), qPrintable(error));
        def.path = dir.filePath("missing-folder/preview.mp4");
        QVERIFY(!encoder.start(def, &error));
        QVERIFY2(error.contains("does not exist"), qPrintable(error));
        def.path = dir.filePath("preview.mp4");
        def.width = 0;
        QVERIFY(!encoder.start(def, &error));
        QVERIFY2(error.contains("size"), qPrintable(error));
    }

    void encodesMp4AndGif_data()
    {
        QTest::addColumn<QString>("name");
        QTest::newRow("mp4, odd size") << "preview.mp4";
        QTest::newRow("gif") << "preview.gif";
    }

    void encodesMp4AndGif()
    {
        QFETCH(QString, name);
        if (VideoEncoder::findFfmpeg().isEmpty())
            QSKIP("ffmpeg is not installed (packaging/install-deps.sh installs it)");
        QTemporaryDir dir;
        VideoEncoder encoder;
        VideoDef def;
        def.path = dir.filePath(name);
        def.width = 65; // odd: MP4 pads to even
        def.height = 49;
        def.fps = 12;
        QString error;
        QVERIFY2(encoder.start(def, &error), qPrintable(error));
        for (int frame = 0; frame < 10; ++frame)
            QVERIFY2(encoder.addFrame(testFrame(65, 49, frame), &error), qPrintable(error));
        QVERIFY(!encoder.addFrame(testFrame(10, 10, 0), &error));
        QVERIFY2(error.contains("expected 65x49"), qPrintable(error));
        // Until finish() only the hidden partial file exists.
        QVERIFY(!QFile::exists(def.path));
        QVERIFY2(encoder.finish(&error), qPrintable(error));
        QVERIFY(QFileInfo(def.path).size() > 100);
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden), QStringList{name});
        const int frames = probeFrameCount(def.path);
        if (frames >= 0)
            QCOMPARE(frames, 10);
    }

    void cancelLeavesNothing()
    {
        if (VideoEncoder::findFfmpeg().isEmpty())
            QSKIP("ffmpeg is not installed");
        QTemporaryDir dir;
        VideoDef def;
        def.path = dir.filePath("preview.mp4");
        def.width = 32;
        def.height = 32;
        {
            VideoEncoder encoder;
            QString error;
            QVERIFY2(encoder.start(def, &error), qPrintable(error));
            QVERIFY(encoder.addFrame(testFrame(32, 32, 0), &error));
            encoder.cancel();
            QVERIFY(!encoder.isRunning());
        }
        QVERIFY(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).isEmpty());
    }
};

QTEST_GUILESS_MAIN(TestVideoEncoder)
#include "test_video_encoder.moc"
