// VDB volumes read back with OpenVDB itself: the grids, their class and transform, the density's
// total (the particles' mass), where the voxels are, the mean colour, the bounds on the work.
#include "particle_arrays.h"
#include "render/vdb_writer.h"

#include <openvdb/io/File.h>
#include <openvdb/openvdb.h>

#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>
#include <QUuid>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace ks;
using namespace ks::render;

namespace {

Camera camera()
{
    Camera c;
    c.visibleHeight = 2.0;
    c.width = 160;
    c.height = 100; // one pixel = 0.02 scene units
    return c;
}

struct Volume
{
    openvdb::FloatGrid::Ptr density;
    openvdb::Vec3SGrid::Ptr colour;
    std::vector<std::string> names;
};

Volume readVdb(const QByteArray& bytes)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("v.vdb"));
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size())
        qFatal("cannot write %s", qPrintable(path));
    f.close();
    openvdb::initialize();
    openvdb::io::File file(QFile::encodeName(path).toStdString());
    file.open();
    Volume v;
    for (auto it = file.beginName(); it != file.endName(); ++it)
        v.names.push_back(it.gridName());
    v.density = openvdb::gridPtrCast<openvdb::FloatGrid>(file.readGrid("density"));
    v.colour = openvdb::gridPtrCast<openvdb::Vec3SGrid>(file.readGrid("Cd"));
    file.close();
    return v;
}

double totalMass(const openvdb::FloatGrid& grid)
{
    const double voxel = grid.voxelSize()[0];
    double sum = 0.0;
    for (auto it = grid.cbeginValueOn(); it; ++it)
        sum += *it;
    return sum * voxel * voxel * voxel;
}

double sphereMass(double radius, double opacity)
{
    return opacity * 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
}

} // namespace

class TestVdbWriter : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void writesDensityAndColourGrids()
    {
        testing::ParticleArrays p;
        p.add(-0.5f, 0.25f, 0.1f, 1.0f, 0.0f, 0.0f, 0.8f, 0.05f); // red
        p.add(0.6f, -0.3f, 0.05f, 0.0f, 0.0f, 1.0f, 0.5f, -0.1f); // blue
        const double vs = 0.01;
        QString error;
        const QByteArray bytes = encodeVdb(p.view(), RenderSettings{}, camera(), vs, &error);
        QVERIFY2(!bytes.isEmpty(), qPrintable(error));
        const Volume v = readVdb(bytes);
        std::vector<std::string> names = v.names;
        std::sort(names.begin(), names.end());
        QCOMPARE(names, (std::vector<std::string>{"Cd", "density"}));
        QVERIFY(v.density && v.colour);
        QCOMPARE(v.density->getGridClass(), openvdb::GRID_FOG_VOLUME);
        QCOMPARE(v.colour->getVectorType(), openvdb::VEC_INVARIANT);
        QCOMPARE(v.density->voxelSize()[0], vs);
        QVERIFY(v.density->transform().isLinear());
        QVERIFY(v.density->activeVoxelCount() > 0);
        QCOMPARE(v.colour->activeVoxelCount(), v.density->activeVoxelCount());

        // The density integrates to each particle's sphere volume times its opacity.
        const double want = sphereMass(0.1, 0.8) + sphereMass(0.05, 0.5);
        QVERIFY2(std::fabs(totalMass(*v.density) - want) < 1e-5 * want,
                 qPrintable(QStringLiteral("total %1, expected %2").arg(totalMass(*v.density)).arg(want)));

        // The active voxels hug the kernels: the world box holds both particles and ends within
        // one voxel of their spheres.
        const openvdb::CoordBBox box = v.density->evalActiveVoxelBoundingBox();
        const openvdb::Vec3d lo = v.density->indexToWorld(box.min());
        const openvdb::Vec3d hi = v.density->indexToWorld(box.max());
        QVERIFY(lo.x() < -0.5 - 0.09 && lo.x() > -0.5 - 0.1 - vs);
        QVERIFY(hi.x() > 0.6 + 0.04 && hi.x() < 0.6 + 0.05 + vs);
        QVERIFY(lo.y() < -0.3 - 0.04 && lo.y() > -0.3 - 0.05 - vs);
        QVERIFY(hi.y() > 0.25 + 0.09 && hi.y() < 0.25 + 0.1 + vs);
        QVERIFY(lo.z() < -0.1 && hi.z() > 0.05);

        // Colour: each particle's own where it is alone.
        auto colourAt = [&](double x, double y, double z) {
            return v.colour->tree().getValue(v.colour->transform().worldToIndexNodeCentered(openvdb::Vec3d(x, y, z)));
        };
        QVERIFY((colourAt(-0.5, 0.25, 0.05) - openvdb::Vec3s(1, 0, 0)).length() < 1e-6f);
        QVERIFY((colourAt(0.6, -0.3, -0.1) - openvdb::Vec3s(0, 0, 1)).length() < 1e-6f);
        // Peak density: the kernel's centre value, (1 - 0)^3 / its sum; roughly 6.56 a for a
        // well-resolved kernel (4/3 pi over the kernel's integral 64 pi / 315).
        const float peak = v.density->tree().getValue(
            v.density->transform().worldToIndexNodeCentered(openvdb::Vec3d(-0.5, 0.25, 0.05)));
        QVERIFY2(std::fabs(peak - 6.5625f * 0.8f) < 0.1f * 6.5625f * 0.8f, qPrintable(QString::number(peak)));
    }

    void colourIsTheDensityWeightedMean()
    {
        // Two particles at one place: the heavier (larger) one dominates in proportion to mass.
        testing::ParticleArrays p;
        p.add(0.0f, 0.0f, 0.1f, 1.0f, 0.0f, 0.0f, 1.0f);
        p.add(0.0f, 0.0f, 0.1f, 0.0f, 1.0f, 0.0f, 0.25f);
        const Volume v = readVdb(encodeVdb(p.view(), RenderSettings{}, camera(), 0.02));
        for (auto it = v.colour->cbeginValueOn(); it; ++it) {
            const openvdb::Vec3s c = *it;
            QVERIFY(std::fabs(c.x() - 0.8f) < 1e-5f);
            QVERIFY(std::fabs(c.y() - 0.2f) < 1e-5f);
            QCOMPARE(c.z(), 0.0f);
        }
    }

    void smallParticlesKeepTheirMass()
    {
        // Far smaller than a voxel, between voxel centres: the kernel widens to 1.5 voxels and the
        // particle's whole mass still lands.
        RenderSettings look;
        look.minRadiusPx = 0.0f;
        testing::ParticleArrays p;
        p.add(0.0123f, -0.0371f, 0.001f, 1.0f, 1.0f, 1.0f, 1.0f, 0.0049f);
        const Volume v = readVdb(encodeVdb(p.view(), look, camera(), 0.02));
        const double want = sphereMass(0.001, 1.0);
        QVERIFY(v.density->activeVoxelCount() >= 8);
        QVERIFY2(std::fabs(totalMass(*v.density) - want) < 1e-5 * want, qPrintable(QString::number(totalMass(*v.density))));
    }

    void radiusFollowsTheLook()
    {
        // sizeMultiplier scales the sphere; minRadiusPx (in pixels of the camera) is a floor.
        testing::ParticleArrays p;
        p.add(0.0f, 0.0f, 0.05f, 1.0f, 1.0f, 1.0f, 1.0f);
        p.add(0.5f, 0.0f, 0.0f, 1.0f, 1.0f, 1.0f, 0.5f); // size 0: drawn at the floor
        RenderSettings look;
        look.sizeMultiplier = 2.0f;
        look.minRadiusPx = 2.0f; // 0.04 scene units
        const Volume v = readVdb(encodeVdb(p.view(), look, camera(), 0.01));
        const double want = sphereMass(0.1, 1.0) + sphereMass(0.04, 0.5);
        QVERIFY2(std::fabs(totalMass(*v.density) - want) < 1e-5 * want, qPrintable(QString::number(totalMass(*v.density))));
    }

    void skipsWhatTheRendererSkips()
    {
        testing::ParticleArrays p;
        p.add(0.0f, 0.0f, 0.05f, 1.0f, 1.0f, 1.0f, 0.0f);          // transparent
        p.add(std::nanf(""), 0.0f, 0.05f, 1.0f, 1.0f, 1.0f, 1.0f); // not finite
        p.add(0.3f, 0.0f, 0.05f, 1.0f, 1.0f, 1.0f, 1.0f);
        const Volume v = readVdb(encodeVdb(p.view(), RenderSettings{}, camera(), 0.01));
        const double want = sphereMass(0.05, 1.0);
        QVERIFY(std::fabs(totalMass(*v.density) - want) < 1e-5 * want);
        QVERIFY(v.density->indexToWorld(v.density->evalActiveVoxelBoundingBox().min()).x() > 0.2);
    }

    void bytesArePureFunctionOfTheParticles()
    {
        testing::ParticleArrays p;
        for (int i = 0; i < 50; ++i)
            p.add(0.02f * i - 0.5f, 0.3f * std::sin(0.4f * i), 0.03f, 0.5f, 0.2f * (i % 5), 0.7f, 0.6f, 0.01f * i);
        const QByteArray a = encodeVdb(p.view(), RenderSettings{}, camera(), 0.01);
        const QByteArray b = encodeVdb(p.view(), RenderSettings{}, camera(), 0.01);
        QVERIFY(!a.isEmpty());
        QCOMPARE(a, b);
        // The UUID is made from the content: another frame gets another one.
        p.x[0] += 0.01f;
        const QByteArray c = encodeVdb(p.view(), RenderSettings{}, camera(), 0.01);
        const QByteArray uuidA = a.mid(21, 36), uuidC = c.mid(21, 36);
        QVERIFY2(QUuid::fromString(QString::fromLatin1(uuidA)).version() == QUuid::Sha1, uuidA.constData());
        QVERIFY(uuidA != uuidC);
    }

    void boundsTheWork()
    {
        QString error;
        testing::ParticleArrays p;
        p.add(0.0f, 0.0f, 0.5f, 1.0f, 1.0f, 1.0f, 1.0f); // (1 / 0.0005)^3 = 8e9 voxels
        QVERIFY(encodeVdb(p.view(), RenderSettings{}, camera(), 0.0005, &error).isEmpty());
        QVERIFY2(error.contains(QLatin1String("use a voxel size of ")), qPrintable(error));
        // The smallest size that fits (the kernel's box, 2 h / size + 1 voxels a side), not by far.
        const double suggested =
            error.section(QLatin1String("; "), -1).section(QLatin1String(" is the smallest"), 0, 0).toDouble();
        const double side = std::floor(2 * 0.5 / suggested) + 1;
        QVERIFY2(side * side * side <= double(kMaxVolumeVoxelVisits), qPrintable(error));
        QVERIFY2(side * side * side > 0.5 * double(kMaxVolumeVoxelVisits), qPrintable(error));
        // Issue 29: the size it recommends costs about 1 s (kRecommendedVolumeVoxelVisits visits),
        // where the smallest that fits costs ~25 s and ~4 GB.
        QVERIFY2(error.contains(QLatin1String("(about 1 s a frame;")), qPrintable(error));
        const double recommended =
            error.section(QLatin1String("use a voxel size of "), 1).section(QLatin1Char(' '), 0, 0).toDouble();
        const double rside = std::floor(2 * 0.5 / recommended) + 1;
        QVERIFY2(rside * rside * rside <= double(kRecommendedVolumeVoxelVisits), qPrintable(error));
        QVERIFY2(rside * rside * rside > 0.5 * double(kRecommendedVolumeVoxelVisits), qPrintable(error));
        // checkVolumeWork says the same without building a grid.
        QCOMPARE(checkVolumeWork(p.view(), RenderSettings{}, camera(), 0.0005), error);
        QVERIFY(checkVolumeWork(p.view(), RenderSettings{}, camera(), suggested).isEmpty());
    }

    void validatesVoxelSizes()
    {
        const Camera c = camera(); // 3.2 x 2 scene units
        QCOMPARE(defaultVoxelSize(c), 0.02);
        QVERIFY(validateVoxelSize(0.02, c, QStringLiteral("--voxel-size")).isEmpty());
        for (double bad : {0.0, -1.0, std::nan(""), HUGE_VAL}) {
            const QString message = validateVoxelSize(bad, c, QStringLiteral("--voxel-size"));
            QVERIFY2(message.startsWith(QLatin1String("--voxel-size: must be a positive number")), qPrintable(message));
        }
        // 3.2 / 1e-4 = 32000 voxels across the view: more than 16384.
        const QString tooFine = validateVoxelSize(1e-4, c, QStringLiteral("--voxel-size"));
        QVERIFY2(tooFine.contains(QLatin1String("use at least 0.000195")), qPrintable(tooFine));
        QString error;
        testing::ParticleArrays p;
        QVERIFY(encodeVdb(p.view(), RenderSettings{}, c, 1e-4, &error).isEmpty());
        QVERIFY2(error.startsWith(QLatin1String("vdb: voxel size:")), qPrintable(error));
    }

    void writesAtomically()
    {
        QTemporaryDir dir;
        testing::ParticleArrays p;
        p.add(0.0f, 0.0f, 0.05f, 1.0f, 1.0f, 1.0f, 1.0f);
        const QString path = dir.filePath(QStringLiteral("f.vdb"));
        QString error;
        QVERIFY2(writeVdb(p.view(), RenderSettings{}, camera(), 0.01, path, &error), qPrintable(error));
        QVERIFY(QFileInfo(path).size() > 0);
        const QString bad = dir.filePath(QStringLiteral("bad.vdb"));
        QVERIFY(!writeVdb(p.view(), RenderSettings{}, camera(), -1.0, bad, &error));
        QVERIFY2(error.startsWith(bad), qPrintable(error));
        QVERIFY(!QFile::exists(bad));
    }
};

QTEST_GUILESS_MAIN(TestVdbWriter)
#include "test_vdb_writer.moc"
