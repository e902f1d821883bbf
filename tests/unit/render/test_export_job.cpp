#include "render/export_job.h"
#include "render/video_encoder.h"
#include "sim/world.h"
#include "sim_scenes.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <stdexcept>
#include <vector>

using namespace ks;
using namespace ks::render;

namespace {

/// A deterministic moving ring of particles: frame f rotates it by f * 0.1 rad.
class RingSource
{
public:
    explicit RingSource(std::size_t n) : m_n(n) {}

    bool operator()(std::int64_t frame, ParticleView& view, QString*)
    {
        m_x.resize(m_n);
        m_y.resize(m_n);
        m_c.assign(m_n, 0.7f);
        m_a.assign(m_n, 0.6f);
        m_s.assign(m_n, 0.03f);
        for (std::size_t i = 0; i < m_n; ++i) {
            const double t = 6.283185307179586 * double(i) / double(m_n) + 0.1 * double(frame);
            m_x[i] = static_cast<float>(std::cos(t));
            m_y[i] = static_cast<float>(0.6 * std::sin(t));
        }
        view = ParticleView{};
        view.x = m_x.data();
        view.y = m_y.data();
        view.r = view.g = view.b = m_c.data();
        view.a = m_a.data();
        view.size = m_s.data();
        view.count = m_n;
        return true;
    }

private:
    std::size_t m_n;
    std::vector<float> m_x, m_y, m_c, m_a, m_s;
};

ExportDef smallExport(const QString& dir)
{
    ExportDef def;
    def.outputDir = dir;
    def.firstFrame = 1;
    def.lastFrame = 5;
    def.ply = true;
    def.csv = true;
    def.camera = Camera::fitting(-1.0, -0.6, 1.0, 0.6, 160, 90);
    def.fps = 24;
    def.sceneHash = ExportManifest::hashScene("ring");
    def.keyframes.push_back({"k", "ring", "position", 2, 4});
    return def;
}

QJsonObject readManifest(const QString& dir)
{
    QFile file(QDir(dir).filePath("manifest.json"));
    if (!file.open(QIODevice::ReadOnly))
        return {};
    return QJsonDocument::fromJson(file.readAll()).object();
}

QByteArray folderDigest(const QString& dir)
{
    QCryptographicHash hash(QCryptographicHash::Sha256);
    for (const QString& name : QDir(dir).entryList(QDir::Files, QDir::Name)) {
        if (name == "manifest.json")
            continue;
        QFile file(QDir(dir).filePath(name));
        file.open(QIODevice::ReadOnly);
        hash.addData(name.toUtf8());
        hash.addData(file.readAll());
    }
    return hash.result().toHex();
}

} // namespace

class TestExportJob : public QObject
{
    Q_OBJECT

private slots:
    void writesEveryOutputAndAManifest()
    {
        QTemporaryDir dir;
        ExportJob job(smallExport(dir.path()));
        std::vector<ExportProgress> seen;
        job.setProgressCallback([&seen](const ExportProgress& p) { seen.push_back(p); });
        RingSource source(500);
        const ExportResult result = job.run(std::ref(source));
        QVERIFY2(result.ok, qPrintable(result.error));
        QCOMPARE(result.framesWritten, std::int64_t(5));
        for (int f = 1; f <= 5; ++f)
            for (const char* ext : {"png", "ply", "csv"})
                QVERIFY2(QFile::exists(QDir(dir.path()).filePath(job.fileName(f, ext))),
                         qPrintable(job.fileName(f, ext)));
        QCOMPARE(job.fileName(3, "png"), QString("frame_0003.png"));
        const QImage frame(QDir(dir.path()).filePath("frame_0003.png"));
        QCOMPARE(frame.size(), QSize(160, 90));

        const QJsonObject m = readManifest(dir.path());
        QCOMPARE(m["complete"].toBool(), true);
        QVERIFY(!m.contains("stoppedAtFrame"));
        QCOMPARE(m["fps"].toInt(), 24);
        QCOMPARE(m["particleCount"].toInt(), 500);
        QCOMPARE(m["frames"].toArray().size(), 5);
        QCOMPARE(m["frames"].toArray()[4].toObject()["ply"].toString(), QString("frame_0005.ply"));
        QCOMPARE(m["keyframes"].toArray()[0].toObject()["arrivalFrame"].toInt(), 4);
        QCOMPARE(m["sceneHash"].toString(), ExportManifest::hashScene("ring"));

        // One report per frame on disk, in order: the first says 1 frame is done, not 0.
        QCOMPARE(seen.size(), std::size_t(5));
        for (std::size_t i = 0; i < seen.size(); ++i) {
            QCOMPARE(seen[i].done, std::int64_t(i + 1));
            QCOMPARE(seen[i].frame, std::int64_t(i + 1));
            QCOMPARE(seen[i].total, std::int64_t(5));
            QVERIFY(seen[i].etaSeconds >= 0.0);
            QVERIFY(i == 0 || seen[i].elapsedSeconds >= seen[i - 1].elapsedSeconds);
        }
        QCOMPARE(seen.back().etaSeconds, 0.0);
        // The manifest records how the frames were drawn, for render --from-cache.
        QVERIFY(m.contains("camera") && m.contains("render"));
        QCOMPARE(m["camera"].toObject()["width"].toInt(), 160);
        QVERIFY(!m["render"].toObject().contains("threads"));
    }

    void sameBytesForAnyThreadCount()
    {
        QTemporaryDir one, two;
        ExportDef def = smallExport(one.path());
        def.render.threads = 1;
        RingSource a(800), b(800);
        QVERIFY(ExportJob(def).run(std::ref(a)).ok);
        def.outputDir = two.path();
        def.render.threads = 2;
        QVERIFY(ExportJob(def).run(std::ref(b)).ok);
        QCOMPARE(folderDigest(one.path()), folderDigest(two.path()));
    }

    void cancelLeavesWholeFramesAndSaysWhere()
    {
        QTemporaryDir dir;
        ExportDef def = smallExport(dir.path());
        def.lastFrame = 40;
        ExportJob job(def);
        std::vector<std::int64_t> reported;
        job.setProgressCallback([&job, &reported, &dir](const ExportProgress& p) {
            // Reported frames are on disk already.
            if (QFile::exists(QDir(dir.path()).filePath(job.fileName(p.frame, "png"))))
                reported.push_back(p.done);
            if (p.frame == 3)
                job.cancel();
        });
        RingSource source(300);
        const ExportResult result = job.run(std::ref(source));
        QVERIFY(!result.ok);
        QVERIFY(result.cancelled);
        // Frame 3 was on disk when it was reported; the frames queued behind it (at most the writer's
        // one in flight and the queue's two) still land whole.
        QVERIFY(result.framesWritten >= 3 && result.framesWritten <= 6);
        QCOMPARE(reported.size(), std::size_t(result.framesWritten));
        QCOMPARE(reported.back(), result.framesWritten);
        const QJsonObject m = readManifest(dir.path());
        QCOMPARE(m["complete"].toBool(true), false);
        QCOMPARE(m["stopReason"].toString(), QString("cancelled"));
        QCOMPARE(m["stoppedAtFrame"].toInt(), 1 + int(result.framesWritten));
        QCOMPARE(m["frames"].toArray().size(), int(result.framesWritten));
        // Exactly the frames the manifest lists exist, each PNG whole.
        const QStringList pngs = QDir(dir.path()).entryList({"*.png"}, QDir::Files);
        QCOMPARE(pngs.size(), int(result.framesWritten));
        for (const QString& name : pngs)
            QVERIFY(!QImage(QDir(dir.path()).filePath(name)).isNull());
        QVERIFY(QDir(dir.path()).entryList(QDir::Hidden | QDir::Files, QDir::Name).size() ==
                3 * int(result.framesWritten) + 1);
    }

    void badRequestsAreRefused()
    {
        QTemporaryDir dir;
        ExportDef def = smallExport(dir.path());
        def.lastFrame = 0;
        RingSource source(10);
        ExportResult result = ExportJob(def).run(std::ref(source));
        QVERIFY(!result.ok);
        QVERIFY2(result.error.contains("export.frames"), qPrintable(result.error));

        def = smallExport(dir.path());
        def.lastFrame = 10'000'000;
        result = ExportJob(def).run(std::ref(source));
        QVERIFY2(result.error.contains("limit"), qPrintable(result.error));

        QFile blocker(dir.filePath("file"));
        blocker.open(QIODevice::WriteOnly);
        blocker.close();
        def = smallExport(dir.filePath("file/sub"));
        result = ExportJob(def).run(std::ref(source));
        QVERIFY(!result.ok);
        QVERIFY2(result.error.contains("file/sub"), qPrintable(result.error));

        def = smallExport(dir.filePath("out"));
        def.videoPath = dir.filePath("out/preview.webm");
        result = ExportJob(def).run(std::ref(source));
        QVERIFY(!result.ok);
        QVERIFY2(result.error.contains(".mp4 or .gif"), qPrintable(result.error));
        QCOMPARE(readManifest(dir.filePath("out"))["complete"].toBool(true), false);
    }

    void sourceFailuresStopCleanly()
    {
        QTemporaryDir dir;
        ExportDef def = smallExport(dir.path());
        RingSource ring(100);
        const ExportResult thrown = ExportJob(def).run([&ring](std::int64_t f, ParticleView& v, QString* e) {
            if (f == 3)
                throw std::runtime_error("engine exploded");
            return ring(f, v, e);
        });
        QVERIFY(!thrown.ok);
        QVERIFY2(thrown.error.contains("frame 3") && thrown.error.contains("engine exploded"), qPrintable(thrown.error));
        QCOMPARE(thrown.framesWritten, std::int64_t(2));
        QCOMPARE(readManifest(dir.path())["stoppedAtFrame"].toInt(), 3);
    }

    void pipesAPreviewVideo()
    {
        if (VideoEncoder::findFfmpeg().isEmpty())
            QSKIP("ffmpeg is not installed");
        QTemporaryDir dir;
        ExportDef def = smallExport(dir.path());
        def.png = def.ply = def.csv = false;
        def.videoPath = dir.filePath("preview.gif");
        RingSource ring(200);
        const ExportResult result = ExportJob(def).run(std::ref(ring));
        QVERIFY2(result.ok, qPrintable(result.error));
        QVERIFY(QFileInfo(def.videoPath).size() > 100);
        QCOMPARE(readManifest(dir.path())["video"].toString(), QString("preview.gif"));
    }

    void exportsAWorld()
    {
        QTemporaryDir dir;
        sim::SceneDef scene = testing::ballScene(2000);
        scene.forces = {testing::gravity(1, 1.0)};
        sim::World world(scene);
        ExportDef def = smallExport(dir.path());
        def.firstFrame = 0;
        def.lastFrame = 3;
        def.csv = false;
        def.camera = Camera::fitting(-1.5, -1.5, 1.5, 1.5, 120, 120);
        def.render.blend = BlendMode::Alpha;
        const ExportResult result = ExportJob(def).run(world);
        QVERIFY2(result.ok, qPrintable(result.error));
        QCOMPARE(world.currentStep(), scene.grid.frameToStep(3));
        QCOMPARE(readManifest(dir.path())["particleCount"].toInt(), 2000);
        QFile ply(QDir(dir.path()).filePath("frame_0003.ply"));
        QVERIFY(ply.open(QIODevice::ReadOnly));
        QVERIFY(ply.readAll().contains("element vertex 2000\n"));
    }
};

QTEST_GUILESS_MAIN(TestExportJob)
#include "test_export_job.moc"
