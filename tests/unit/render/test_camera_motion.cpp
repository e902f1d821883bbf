// A moving camera (render::CameraMotion, issue 25): the old key list's curve migrated into per-field
// Bézier animations, an export that follows it, and the manifest that records it.

#include "legacy_camera_path.h"
#include "render/camera_path.h"
#include "render/export_job.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>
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

class TestCameraMotion : public QObject
{
    Q_OBJECT

private slots:
    void theMigratedMotionIsTheOldCurveAtEveryTime()
    {
        const std::vector<CameraKey> keys = orbitKeys();
        const Camera3D base = perspective();
        const CameraMotion motion = cameraMotionOf(keys);
        QCOMPARE(motion.position->keys.size(), keys.size());
        QCOMPARE(motion.fov->keys[1].interpolation, ks::sim::Interpolation::Bezier);
        QVERIFY(cameraMotionOf({}).empty());
        QCOMPARE(CameraMotion{}.at(base, 12.0), base);
        // At a key the camera is exactly the key.
        for (const CameraKey& k : keys)
            QCOMPARE(motion.at(base, static_cast<double>(k.frame)),
                     ks::test::legacyCameraAt(base, keys, static_cast<double>(k.frame)));
        // Between and around them it is the old Hermite curve and smoothstep, up to rounding.
        double worst = 0.0;
        for (double f = -5.0; f <= 35.0; f += 0.125)
            worst = std::max(
                worst, ks::test::cameraDistance(motion.at(base, f), ks::test::legacyCameraAt(base, keys, f)));
        QVERIFY2(worst < 1e-12, qPrintable(QString::number(worst)));
    }

    void theCurveIsSmoothAndTheLensStaysBetweenItsKeys()
    {
        const std::vector<CameraKey> keys = orbitKeys();
        const Camera3D base = perspective();
        const CameraMotion motion = cameraMotionOf(keys);
        const auto at = [&](double f) { return motion.at(base, f).position; };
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
            const Camera3D c = motion.at(base, f);
            const double fovLo = f <= 10.0 ? 35.0 : 25.0, fovHi = 45.0;
            QVERIFY2(c.fovDegrees >= fovLo - 1e-12 && c.fovDegrees <= fovHi + 1e-12,
                     qPrintable(QString::number(f)));
            QVERIFY(c.orthoHeight >= 2.0 - 1e-12 && c.orthoHeight <= 3.0 + 1e-12);
            QVERIFY(c.validate().isEmpty());
        }
    }

    void anExportFollowsTheKeysAndMatchesAFixedCameraAtAKey()
    {
        QTemporaryDir moving, fixed, still;
        const Camera3D base = perspective();
        const CubeSource source;

        ExportDef def = cubeExport(moving.path(), base);
        def.cameraMotion = cameraMotionOf(orbitKeys());
        def.firstFrame = 0;
        def.lastFrame = 10;
        ExportJob job(def);
        QVERIFY(job.run(source).ok);

        // A camera that does not move at all: the key's camera, fixed.
        ExportDef fixedDef = cubeExport(fixed.path(), def.cameraMotion.at(base, 10.0));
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

        // Without a move every frame is the base camera's.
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
        const auto manifest =
            ExportManifest::fromJson(QJsonDocument::fromJson(file.readAll()).object(), &error);
        QVERIFY2(manifest, qPrintable(error));
        QCOMPARE(manifest->frames.size(), std::size_t{11});
        for (const ManifestFrame& f : manifest->frames) {
            QVERIFY(f.view3d);
            QCOMPARE(*f.view3d, *def.cameraAt(f.frame).view3d);
        }
        QVERIFY(manifest->camera && manifest->camera->view3d);
        // And the move itself, so that a render from the cache sees the same camera between frames.
        QCOMPARE(manifest->cameraMotion, def.cameraMotion);
    }

    void aManifestsOldCameraKeysReadAsTheSameMove()
    {
        ExportManifest old;
        old.width = 96;
        old.height = 64;
        QJsonObject json = old.toJson();
        QJsonArray keys;
        for (const CameraKey& k : orbitKeys())
            keys.append(QJsonObject{{"frame", static_cast<double>(k.frame)},
                                    {"position", QJsonArray{k.position.x(), k.position.y(), k.position.z()}},
                                    {"target", QJsonArray{k.target.x(), k.target.y(), k.target.z()}},
                                    {"up", QJsonArray{k.up.x(), k.up.y(), k.up.z()}},
                                    {"fov", k.fovDegrees},
                                    {"orthoHeight", k.orthoHeight}});
        json["cameraKeys"] = keys;
        QString error;
        const auto manifest = ExportManifest::fromJson(json, &error);
        QVERIFY2(manifest, qPrintable(error));
        QCOMPARE(manifest->cameraMotion, cameraMotionOf(orbitKeys()));
        // A damaged move is refused with its place.
        json.remove("cameraKeys");
        json["cameraMotion"] =
            QJsonObject{{"fov", QJsonObject{{"keys", QJsonArray{QJsonObject{{"frame", 1}}}}}}};
        QVERIFY(!ExportManifest::fromJson(json, &error));
        QVERIFY2(error.startsWith(QStringLiteral("cameraMotion.fov.keys[0].value")), qPrintable(error));
    }

    void aBadMoveIsRefused()
    {
        QTemporaryDir dir;
        ExportDef def = cubeExport(dir.path(), perspective());
        std::vector<CameraKey> blind = orbitKeys();
        blind[1].target = blind[1].position;
        def.cameraMotion = cameraMotionOf(blind);
        def.lastFrame = 20;
        QVERIFY2(def.validate().startsWith(QStringLiteral("frame 10: camera.target")),
                 qPrintable(def.validate()));
        def.cameraMotion = cameraMotionOf(orbitKeys());
        def.camera.view3d.reset();
        QVERIFY(def.validate().contains(QStringLiteral("needs a 3D camera")));
    }
};

QTEST_GUILESS_MAIN(TestCameraMotion)
#include "test_camera_motion.moc"
