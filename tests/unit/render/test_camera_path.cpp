// A keyframed camera (render::cameraAt): the curve through the keys, and an export that follows it.

#include "render/camera_path.h"
#include "render/export_job.h"

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QTest>

#include <vector>

using namespace ks::render;

namespace {

Camera3D perspective()
{
    Camera3D c;
    c.position = {0.0, 0.0, 6.0};
    c.fovDegrees = 35.0;
    return c;
}

std::vector<CameraKey> orbitKeys()
{
    // A quarter orbit around the origin, rising, with a zoom.
    CameraKey a{.frame = 0, .position = {0.0, 0.0, 6.0}, .fovDegrees = 35.0};
    CameraKey b{.frame = 10, .position = {4.0, 1.0, 4.0}, .target = {0.0, 0.2, 0.0}, .fovDegrees = 45.0};
    CameraKey c{.frame = 30, .position = {6.0, 2.0, 0.0}, .fovDegrees = 25.0, .orthoHeight = 3.0};
    return {a, b, c};
}

/// A fixed 3D cloud of particles: a lattice in a unit cube with its corner colours.
class CubeSource
{
public:
    CubeSource()
    {
        for (int i = 0; i < 8; ++i)
            for (int j = 0; j < 8; ++j)
                for (int k = 0; k < 8; ++k) {
                    m_x.push_back(-0.7f + 0.2f * static_cast<float>(i));
                    m_y.push_back(-0.7f + 0.2f * static_cast<float>(j));
                    m_z.push_back(-0.7f + 0.2f * static_cast<float>(k));
                    m_r.push_back(0.125f * static_cast<float>(i));
                    m_g.push_back(0.125f * static_cast<float>(j));
                    m_b.push_back(0.125f * static_cast<float>(k));
                }
        m_a.assign(m_x.size(), 0.8f);
        m_s.assign(m_x.size(), 0.04f);
    }

    bool operator()(std::int64_t, ParticleView& view, QString*) const
    {
        view = ParticleView{};
        view.x = m_x.data();
        view.y = m_y.data();
        view.z = m_z.data();
        view.r = m_r.data();
        view.g = m_g.data();
        view.b = m_b.data();
        view.a = m_a.data();
        view.size = m_s.data();
        view.count = m_x.size();
        return true;
    }

private:
    std::vector<float> m_x, m_y, m_z, m_r, m_g, m_b, m_a, m_s;
};

ExportDef cubeExport(const QString& dir, const Camera3D& view)
{
    ExportDef def;
    def.outputDir = dir;
    def.camera.width = 96;
    def.camera.height = 64;
    def.camera.view3d = view;
    def.render.threads = 1;
    return def;
}

QByteArray bytes(const QString& path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

} // namespace

class TestCameraPath : public QObject
{
    Q_OBJECT

private slots:
    void keysAreExactAndTheCurveHoldsOutside()
    {
        const std::vector<CameraKey> keys = orbitKeys();
        const Camera3D base = perspective();
        QCOMPARE(cameraAt(base, {}, 12.0), base);
        for (const CameraKey& k : keys) {
            const Camera3D c = cameraAt(base, keys, static_cast<double>(k.frame));
            QCOMPARE(c.position, k.position);
            QCOMPARE(c.target, k.target);
            QCOMPARE(c.up, k.up);
            QCOMPARE(c.fovDegrees, k.fovDegrees);
            QCOMPARE(c.orthoHeight, k.orthoHeight);
            QCOMPARE(c.projection, base.projection);
        }
        QCOMPARE(cameraAt(base, keys, -5.0), cameraAt(base, keys, 0.0));
        QCOMPARE(cameraAt(base, keys, 99.0), cameraAt(base, keys, 30.0));
    }

    void theCurveIsSmoothAndTheLensStaysBetweenItsKeys()
    {
        const std::vector<CameraKey> keys = orbitKeys();
        const Camera3D base = perspective();
        const auto at = [&](double f) { return cameraAt(base, keys, f).position; };
        // Through the middle key the velocity is the same from both sides (C1), and it is the
        // Catmull-Rom tangent (key 2 - key 0) / 30 frames.
        const double h = 1e-4;
        const Eigen::Vector3d left = (at(10.0) - at(10.0 - h)) / h;
        const Eigen::Vector3d right = (at(10.0 + h) - at(10.0)) / h;
        const Eigen::Vector3d tangent = (keys[2].position - keys[0].position) / 30.0;
        QVERIFY((left - tangent).norm() < 1e-3);
        QVERIFY((right - tangent).norm() < 1e-3);
        // It eases out of the first key and into the last.
        QVERIFY(((at(h) - at(0.0)) / h).norm() < 1e-3);
        QVERIFY(((at(30.0) - at(30.0 - h)) / h).norm() < 1e-3);
        for (double f = 0.0; f <= 30.0; f += 0.25) {
            const Camera3D c = cameraAt(base, keys, f);
            const double fovLo = f <= 10.0 ? 35.0 : 25.0, fovHi = 45.0;
            QVERIFY2(c.fovDegrees >= fovLo && c.fovDegrees <= fovHi, qPrintable(QString::number(f)));
            QVERIFY(c.orthoHeight >= 2.0 && c.orthoHeight <= 3.0);
            QVERIFY(c.validate().isEmpty());
        }
    }

    void anExportFollowsTheKeysAndMatchesAFixedCameraAtAKey()
    {
        QTemporaryDir moving, fixed, still;
        const Camera3D base = perspective();
        const CubeSource source;

        ExportDef def = cubeExport(moving.path(), base);
        def.cameraKeys = orbitKeys();
        def.firstFrame = 0;
        def.lastFrame = 10;
        ExportJob job(def);
        QVERIFY(job.run(source).ok);

        // A camera that does not move at all: the key's camera, fixed.
        ExportDef fixedDef = cubeExport(fixed.path(), cameraAt(base, orbitKeys(), 10.0));
        fixedDef.firstFrame = fixedDef.lastFrame = 10;
        ExportJob fixedJob(fixedDef);
        QVERIFY(fixedJob.run(source).ok);

        const QByteArray first = bytes(QDir(moving.path()).filePath(job.fileName(0, "png")));
        const QByteArray middle = bytes(QDir(moving.path()).filePath(job.fileName(5, "png")));
        const QByteArray last = bytes(QDir(moving.path()).filePath(job.fileName(10, "png")));
        QVERIFY(!first.isEmpty() && !middle.isEmpty());
        QVERIFY(first != middle);
        QVERIFY(middle != last);
        QCOMPARE(last, bytes(QDir(fixed.path()).filePath(fixedJob.fileName(10, "png"))));

        // Without keys every frame is the base camera's.
        ExportDef stillDef = cubeExport(still.path(), base);
        stillDef.firstFrame = 0;
        stillDef.lastFrame = 0;
        ExportJob stillJob(stillDef);
        QVERIFY(stillJob.run(source).ok);
        QCOMPARE(first, bytes(QDir(still.path()).filePath(stillJob.fileName(0, "png"))));

        // The manifest records each frame's camera; read back, it is the same camera bit for bit.
        QFile file(QDir(moving.path()).filePath("manifest.json"));
        QVERIFY(file.open(QIODevice::ReadOnly));
        QString error;
        const auto manifest = ExportManifest::fromJson(QJsonDocument::fromJson(file.readAll()).object(), &error);
        QVERIFY2(manifest, qPrintable(error));
        QCOMPARE(manifest->frames.size(), std::size_t{11});
        for (const ManifestFrame& f : manifest->frames) {
            QVERIFY(f.view3d);
            QCOMPARE(*f.view3d, *def.cameraAt(f.frame).view3d);
        }
        QVERIFY(manifest->camera && manifest->camera->view3d);
    }

    void badKeysAreRefused()
    {
        QTemporaryDir dir;
        ExportDef def = cubeExport(dir.path(), perspective());
        def.cameraKeys = orbitKeys();
        std::swap(def.cameraKeys[0], def.cameraKeys[1]);
        QVERIFY(def.validate().contains(QStringLiteral("after the key before")));
        def.cameraKeys = orbitKeys();
        def.cameraKeys[1].target = def.cameraKeys[1].position;
        def.lastFrame = 20;
        QVERIFY2(def.validate().startsWith(QStringLiteral("frame 10: camera.target")), qPrintable(def.validate()));
        def.cameraKeys = orbitKeys();
        def.camera.view3d.reset();
        QVERIFY(def.validate().contains(QStringLiteral("needs a 3D camera")));
    }
};

QTEST_GUILESS_MAIN(TestCameraPath)
#include "test_camera_path.moc"
