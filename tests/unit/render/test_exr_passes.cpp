// Issue 24: `--exr` frames carry depth, motion vectors and emission beside the beauty, under the
// channel names Blender and Nuke read; read back with OpenEXR (and oiiotool when installed).
#include "render/export_job.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <QDir>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <map>
#include <string>
#include <vector>

using namespace ks::render;

namespace {

/// Every channel of an EXR as floats.
std::map<std::string, std::vector<float>> readChannels(const QString& path, int& width, int& height)
{
    Imf::InputFile file(QFile::encodeName(path).constData());
    const Imath::Box2i window = file.header().dataWindow();
    width = window.max.x - window.min.x + 1;
    height = window.max.y - window.min.y + 1;
    std::map<std::string, std::vector<float>> channels;
    Imf::FrameBuffer frame;
    for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it) {
        std::vector<float>& data = channels[it.name()];
        data.resize(static_cast<std::size_t>(width) * height);
        frame.insert(it.name(), Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(data.data()), sizeof(float),
                                           sizeof(float) * static_cast<std::size_t>(width)));
    }
    file.setFrameBuffer(frame);
    file.readPixels(window.min.y, window.max.y);
    return channels;
}

} // namespace

class TestExrPasses : public QObject
{
    Q_OBJECT

private slots:
    void depthAndMotionOfAKnownParticle()
    {
        QTemporaryDir dir;
        ExportDef def;
        def.outputDir = dir.path();
        def.firstFrame = def.lastFrame = 3;
        def.png = false;
        def.exr = true;
        def.fps = 25;
        def.camera.width = 200;
        def.camera.height = 100;
        Camera3D eye;
        eye.position = {1.0, 2.0, 6.0};
        eye.target = {0.0, 0.0, 0.0};
        def.camera.view3d = eye;
        def.render.exposure = 0.5f;

        // One particle at the target (the centre pixel), moving along the camera's right and up.
        const Projector projector(eye, def.camera.width, def.camera.height);
        const Eigen::Vector3d velocity = projector.right * 5.0 + projector.up * 2.5; // units per second
        float x = 0, y = 0, z = 0, c = 1, a = 1, size = 0.05f;
        float vx = static_cast<float>(velocity.x()), vy = static_cast<float>(velocity.y()),
              vz = static_cast<float>(velocity.z());
        ExportJob job(def);
        const ExportResult result = job.run([&](std::int64_t, ParticleView& v, QString*) {
            v = ParticleView{};
            v.x = &x;
            v.y = &y;
            v.z = &z;
            v.r = v.g = v.b = &c;
            v.a = &a;
            v.size = &size;
            v.vx = &vx;
            v.vy = &vy;
            v.vz = &vz;
            v.count = 1;
            return true;
        });
        QVERIFY2(result.ok, qPrintable(result.error));

        const QString path = QDir(dir.path()).filePath("frame_0003.exr");
        int w = 0, h = 0;
        const auto channels = readChannels(path, w, h);
        QCOMPARE(w, 200);
        QCOMPARE(h, 100);
        for (const char* name : {"R", "G", "B", "A", "Z", "Vector.X", "Vector.Y", "Vector.Z", "Vector.W",
                                 "Emit.R", "Emit.G", "Emit.B"})
            QVERIFY2(channels.count(name), name);
        const std::size_t centre = static_cast<std::size_t>(h / 2) * w + w / 2;
        const double distance = eye.position.norm();
        QVERIFY2(std::fabs(channels.at("Z")[centre] - distance) < 1e-5,
                 qPrintable(QString::number(channels.at("Z")[centre])));
        QCOMPARE(channels.at("Z")[0], 1e10f); // no particle there
        // Lateral motion at the target's depth: focal / depth pixels per unit, one frame of it;
        // the sideways move changes the depth only to second order.
        const double perUnit = projector.focalPx / distance;
        const double expectX = 5.0 * perUnit / def.fps, expectY = 2.5 * perUnit / def.fps;
        const double gotX = channels.at("Vector.X")[centre], gotY = channels.at("Vector.Y")[centre];
        QVERIFY2(std::fabs(gotX - expectX) < 0.01 * expectX && std::fabs(gotY - expectY) < 0.01 * expectY,
                 qPrintable(QStringLiteral("motion (%1, %2), expected (%3, %4)")
                                .arg(gotX)
                                .arg(gotY)
                                .arg(expectX)
                                .arg(expectY)));
        QCOMPARE(channels.at("Vector.Z")[centre], channels.at("Vector.X")[centre]);
        QCOMPARE(channels.at("Vector.W")[centre], channels.at("Vector.Y")[centre]);
        // Emission is the particle's light (on black, the beauty's colour).
        QVERIFY(channels.at("Emit.R")[centre] > 0.1f);
        QCOMPARE(channels.at("Emit.R")[centre], channels.at("R")[centre]);

        // oiiotool, when installed, reads the same channels.
        const QString oiiotool = QStandardPaths::findExecutable(QStringLiteral("oiiotool"));
        if (oiiotool.isEmpty())
            return;
        QProcess process;
        process.start(oiiotool, {QStringLiteral("--info"), QStringLiteral("-v"), path});
        QVERIFY(process.waitForFinished(60000));
        const QString info = QString::fromUtf8(process.readAllStandardOutput());
        QCOMPARE(process.exitCode(), 0);
        for (const char* name : {"Vector.X", "Vector.W", "Emit.R", "Emit.B", "12 channel", "Z (float)"})
            QVERIFY2(info.contains(QLatin1String(name)), qPrintable(info));
    }
};

QTEST_GUILESS_MAIN(TestExrPasses)
#include "test_exr_passes.moc"
