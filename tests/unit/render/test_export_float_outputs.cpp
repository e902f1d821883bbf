// ExportJob with EXR and VDB output (issue 15): files beside (or instead of) the PNGs, the
// manifest's entries and voxel size, identical bytes for any thread count.
#include "particle_arrays.h"
#include "render/export_job.h"
#include "render/exr_passes.h"
#include "render/exr_writer.h"
#include "render/splat_renderer.h"
#include "render/vdb_writer.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace ks;
using namespace ks::render;

namespace {

/// A spiral of particles that turns by 0.2 rad a frame, with depth, colour and opacity.
bool spiral(std::int64_t frame, ParticleView& view, testing::ParticleArrays& p)
{
    p = testing::ParticleArrays{};
    for (int i = 0; i < 400; ++i) {
        const double t = 0.05 * i + 0.2 * static_cast<double>(frame);
        const float r = 0.1f + 0.002f * static_cast<float>(i);
        p.add(r * static_cast<float>(std::cos(t)), r * static_cast<float>(std::sin(t)), 0.01f + 0.0001f * i,
              0.2f + 0.002f * i, 0.5f, 1.0f - 0.002f * i, 0.7f, 0.001f * static_cast<float>(i % 17));
    }
    view = p.view();
    return true;
}

ExportDef floatExport(const QString& dir, int threads)
{
    ExportDef def;
    def.outputDir = dir;
    def.firstFrame = 3;
    def.lastFrame = 5;
    def.png = false;
    def.exr = true;
    def.vdb = true;
    def.camera = Camera::fitting(-1.0, -1.0, 1.0, 1.0, 120, 90);
    def.render.threads = threads;
    return def;
}

QByteArray readAll(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

} // namespace

class TestExportFloatOutputs : public QObject
{
    Q_OBJECT

private slots:
    void writesExrAndVdbInsteadOfPng()
    {
        QTemporaryDir dir;
        testing::ParticleArrays particles;
        ExportJob job(floatExport(dir.path(), 2));
        const ExportResult result =
            job.run([&](std::int64_t f, ParticleView& v, QString*) { return spiral(f, v, particles); });
        QVERIFY2(result.ok, qPrintable(result.error));
        const QDir out(dir.path());
        QCOMPARE(out.entryList({QStringLiteral("*.png")}, QDir::Files).size(), 0);

        // Each file is what the writers make of the frame's particles.
        const ExportDef& def = job.def();
        testing::ParticleArrays p;
        ParticleView view;
        spiral(4, view, p);
        SplatRenderer renderer(def.render);
        QVERIFY(!renderer.render(view, def.camera).isNull());
        const std::vector<float> linear = renderer.linearFrame();
        const ExrPasses passes =
            ExrPasses::compute(view, def.camera, def.camera, def.render, def.fps, renderer.accumulation());
        QCOMPARE(readAll(out.filePath(QStringLiteral("frame_0004.exr"))),
                 encodeExr(linear.data(), def.camera.width, def.camera.height, nullptr, &passes));
        QCOMPARE(readAll(out.filePath(QStringLiteral("frame_0004.vdb"))),
                 encodeVdb(view, def.render, def.camera, defaultVoxelSize(def.camera)));

        QFile file(out.filePath(QStringLiteral("manifest.json")));
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QJsonObject json = QJsonDocument::fromJson(file.readAll()).object();
        QCOMPARE(json["voxelSize"].toDouble(), defaultVoxelSize(def.camera));
        const QJsonObject frame = json["frames"].toArray()[1].toObject();
        QCOMPARE(frame["exr"].toString(), QStringLiteral("frame_0004.exr"));
        QCOMPARE(frame["vdb"].toString(), QStringLiteral("frame_0004.vdb"));
        QVERIFY(!frame.contains("png"));
        QString error;
        const std::optional<ExportManifest> manifest = ExportManifest::fromJson(json, &error);
        QVERIFY2(manifest, qPrintable(error));
        QCOMPARE(manifest->voxelSize, std::optional<double>(defaultVoxelSize(def.camera)));
        QCOMPARE(manifest->frames[2].exr, QStringLiteral("frame_0005.exr"));
        QCOMPARE(manifest->frames[2].vdb, QStringLiteral("frame_0005.vdb"));
    }

    void sameBytesForAnyThreadCount()
    {
        QTemporaryDir one, three;
        for (auto [path, threads] : {std::pair{one.path(), 1}, std::pair{three.path(), 3}}) {
            testing::ParticleArrays particles;
            ExportDef def = floatExport(path, threads);
            def.png = true;
            def.voxelSize = 0.01;
            ExportJob job(def);
            const ExportResult result =
                job.run([&](std::int64_t f, ParticleView& v, QString*) { return spiral(f, v, particles); });
            QVERIFY2(result.ok, qPrintable(result.error));
        }
        const QStringList names = QDir(one.path()).entryList(QDir::Files, QDir::Name);
        QCOMPARE(names.size(), 10); // 3 frames x png, exr, vdb + manifest
        for (const QString& name : names)
            QVERIFY2(readAll(QDir(one.path()).filePath(name)) == readAll(QDir(three.path()).filePath(name)),
                     qPrintable(name));
    }

    void refusesAFrameTooFineForItsParticles()
    {
        QTemporaryDir dir;
        testing::ParticleArrays particles;
        ExportDef def = floatExport(dir.path(), 1);
        def.png = true;
        def.voxelSize = 0.0005; // fits the view (4000 voxels across), not the spiral's kernels
        ExportJob job(def);
        const ExportResult result = job.run([&](std::int64_t f, ParticleView& v, QString*) {
            const bool ok = spiral(f, v, particles);
            for (float& size : particles.size)
                size *= 10.0f;
            return ok;
        });
        QVERIFY(!result.ok);
        QVERIFY(result.inputRefused);
        QVERIFY2(result.error.startsWith(QLatin1String("frame 3: vdb: the particles would visit")), qPrintable(result.error));
        QCOMPARE(result.framesWritten, std::int64_t(0));
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList{QStringLiteral("manifest.json")});
    }

    void refusesBadVoxelSizesAndEmptySelections()
    {
        ExportDef def = floatExport(QStringLiteral("/nonexistent"), 1);
        def.voxelSize = -0.5;
        QVERIFY2(def.validate().startsWith(QLatin1String("export.voxelSize: must be positive")), qPrintable(def.validate()));
        def.voxelSize = 1e-6; // 2 / 1e-6 voxels across the view
        QVERIFY2(def.validate().startsWith(QLatin1String("export.voxelSize:")), qPrintable(def.validate()));
        def.vdb = false; // a voxel size without volumes is harmless here
        QVERIFY2(def.validate().isEmpty(), qPrintable(def.validate()));
        def.exr = false;
        QVERIFY2(def.validate().contains(QLatin1String("nothing to write")), qPrintable(def.validate()));
    }

    void manifestsNameOnlyFilesBesideThem()
    {
        ExportManifest m;
        m.width = m.height = 4;
        ManifestFrame f;
        f.exr = QStringLiteral("../elsewhere.exr");
        m.frames.push_back(f);
        QString error;
        QVERIFY(!ExportManifest::fromJson(m.toJson(), &error));
        QVERIFY2(error.contains(QLatin1String("frames[0].exr")), qPrintable(error));
        m.frames[0].exr.clear();
        m.frames[0].vdb = QStringLiteral("/etc/passwd");
        QVERIFY(!ExportManifest::fromJson(m.toJson(), &error));
        QVERIFY2(error.contains(QLatin1String("frames[0].vdb")), qPrintable(error));
        m.frames[0].vdb.clear();
        QJsonObject json = m.toJson();
        QVERIFY(!json.contains("voxelSize")); // only when volumes were written
        QVERIFY(ExportManifest::fromJson(json, &error));
        json["voxelSize"] = 0.0;
        QVERIFY(!ExportManifest::fromJson(json, &error));
        QVERIFY2(error.startsWith(QLatin1String("voxelSize")), qPrintable(error));
    }
};

QTEST_GUILESS_MAIN(TestExportFloatOutputs)
#include "test_export_float_outputs.moc"
