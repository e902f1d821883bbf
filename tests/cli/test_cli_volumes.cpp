// Issue 15: `render --exr`, `--no-png`, `--vdb [--voxel-size S]` end to end: bad values are one line
// and exit 2; the files are what OpenImageIO and Blender read (both run for real when installed);
// `--from-cache` draws the same EXR and VDB bytes.

#include "cli_runner.h"
#include "render/export_manifest.h"
#include "render/ply_reader.h"

#include <QDir>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

namespace {

QStringList errLines(const CliResult& r)
{
    QStringList lines = r.err.split(QLatin1Char('\n'));
    if (!lines.isEmpty() && lines.back().isEmpty())
        lines.pop_back();
    return lines;
}

QStringList filesIn(const QString& dir, const QString& pattern)
{
    return QDir(dir).entryList({pattern}, QDir::Files, QDir::Name);
}

/// Runs `program` with `args`; its stdout, or a null string when it did not exit 0.
QString runTool(const QString& program, const QStringList& args, const QProcessEnvironment& env, int timeoutMs)
{
    QProcess process;
    process.setProcessEnvironment(env);
    process.setProcessChannelMode(QProcess::MergedChannels);
    process.start(program, args);
    if (!process.waitForFinished(timeoutMs) || process.exitStatus() != QProcess::NormalExit || process.exitCode() != 0) {
        qWarning("%s failed: %s", qPrintable(program), process.readAll().constData());
        process.kill();
        return {};
    }
    return QString::fromLocal8Bit(process.readAll());
}

// Frame 100 of letter-s: the smoke is forming the S, spread in depth by the turbulence.
const QString kFrame = QStringLiteral("100");
const QString kName = QStringLiteral("frame_0100");

} // namespace

class TestCliVolumes : public QObject
{
    Q_OBJECT

    QTemporaryDir m_tmp;
    QString m_out;

private slots:
    void initTestCase()
    {
        QVERIFY(m_tmp.isValid());
        m_out = m_tmp.filePath(QStringLiteral("out"));
        const CliResult r = runKeyswarm({QStringLiteral("render"), example(QStringLiteral("letter-s")),
                                         QStringLiteral("-o"), m_out, QStringLiteral("--size"), QStringLiteral("192x108"),
                                         QStringLiteral("--frames"), kFrame, QStringLiteral("--exr"),
                                         QStringLiteral("--vdb"), QStringLiteral("--ply"), QStringLiteral("--progress"),
                                         QStringLiteral("none")});
        KS_EXPECT_EXIT(r, 0);
    }

    void badValuesAreOneLineAndStatus2_data()
    {
        QTest::addColumn<QStringList>("options");
        QTest::addColumn<QString>("message");
        const QString vdb = QStringLiteral("--vdb");
        const QString size = QStringLiteral("--voxel-size");
        QTest::newRow("zero") << QStringList{vdb, size, QStringLiteral("0")} << "--voxel-size: expected a positive number";
        QTest::newRow("negative") << QStringList{vdb, size, QStringLiteral("-0.5")} << "--voxel-size: expected a positive number";
        QTest::newRow("word") << QStringList{vdb, size, QStringLiteral("fine")} << "--voxel-size: expected a positive number";
        QTest::newRow("nan") << QStringList{vdb, size, QStringLiteral("nan")} << "--voxel-size: expected a positive number";
        QTest::newRow("inf") << QStringList{vdb, size, QStringLiteral("inf")} << "--voxel-size: expected a positive number";
        QTest::newRow("huge") << QStringList{vdb, size, QStringLiteral("1e7")} << "--voxel-size: 1e7 is too large";
        QTest::newRow("missing") << QStringList{vdb, size} << "--voxel-size: missing value";
        // letter-s shows 3.56 x 2 scene units: 1e-5 would be 356000 voxels across.
        QTest::newRow("too fine") << QStringList{vdb, size, QStringLiteral("1e-5")}
                                  << "--voxel-size: 1e-05 makes 3.56e+05 voxels across the view";
        // Fits the view, but frame 0's smoke ball would visit 5e10 voxels: refused at that frame,
        // before anything of it is written, naming the size that fits.
        QTest::newRow("too fine for the particles")
            << QStringList{vdb, size, QStringLiteral("0.0003"), QStringLiteral("--progress"), QStringLiteral("none")}
            << "keyswarm: frame 0: vdb: the particles would visit 5.19e+10 voxels of size 0.0003 (at most 134217728); "
               "use a voxel size of 0.00729 (about 1 s a frame; 0.0023 is the smallest that fits)";
        QTest::newRow("without --vdb") << QStringList{size, QStringLiteral("0.01")}
                                       << "--voxel-size: applies to VDB volumes only (add --vdb)";
        QTest::newRow("nothing left") << QStringList{QStringLiteral("--no-png")} << "export: nothing to write";
        QTest::newRow("exr value") << QStringList{QStringLiteral("--exr=yes")} << "--exr: takes no value";
        QTest::newRow("vdb value") << QStringList{QStringLiteral("--vdb=1")} << "--vdb: takes no value";
        QTest::newRow("no-png value") << QStringList{QStringLiteral("--no-png=1")} << "--no-png: takes no value";
    }

    void badValuesAreOneLineAndStatus2()
    {
        QFETCH(QStringList, options);
        QFETCH(QString, message);
        const QString out = m_tmp.filePath(QStringLiteral("bad"));
        const CliResult r = runKeyswarm(QStringList{QStringLiteral("render"), example(QStringLiteral("letter-s")),
                                                    QStringLiteral("-o"), out, QStringLiteral("--frames"),
                                                    QStringLiteral("0")} +
                                        options);
        KS_EXPECT_EXIT(r, 2);
        QVERIFY2(errLines(r).size() == 1, qPrintable(r.err));
        QVERIFY2(r.err.contains(message), qPrintable(r.err));
        QVERIFY(filesIn(out, QStringLiteral("*.vdb")).isEmpty());
        QVERIFY(filesIn(out, QStringLiteral("*.png")).isEmpty());
    }

    void writesFilesBesideThePngs()
    {
        for (const char* ext : {"png", "exr", "vdb", "ply"})
            QVERIFY2(QFile::exists(QDir(m_out).filePath(kName + QLatin1Char('.') + QLatin1String(ext))), ext);
        const QJsonObject json =
            QJsonDocument::fromJson(readAll(QDir(m_out).filePath(QStringLiteral("manifest.json")))).object();
        const std::optional<ks::render::ExportManifest> manifest = ks::render::ExportManifest::fromJson(json);
        QVERIFY(manifest);
        QCOMPARE(manifest->frames.at(0).exr, kName + QStringLiteral(".exr"));
        QCOMPARE(manifest->frames.at(0).vdb, kName + QStringLiteral(".vdb"));
        // The default voxel: one pixel, 2 scene units / 108 pixels.
        QVERIFY(manifest->voxelSize);
        QCOMPARE(*manifest->voxelSize, 2.0 / 108.0);
    }

    void openImageIoReadsHalfRgba()
    {
        const QString oiiotool = QStandardPaths::findExecutable(QStringLiteral("oiiotool"));
        if (oiiotool.isEmpty())
            QSKIP("oiiotool (openimageio-tools) is not installed");
        const QString info = runTool(oiiotool, {QStringLiteral("--info"), QStringLiteral("-v"),
                                                QDir(m_out).filePath(kName + QStringLiteral(".exr"))},
                                     QProcessEnvironment::systemEnvironment(), 60000);
        QVERIFY(!info.isNull());
        // The beauty in half floats, then the passes (docs/command-line.md, "EXR passes").
        QVERIFY2(info.contains(QLatin1String("192 x  108, 12 channel, half/half/half/half/float/")), qPrintable(info));
        QVERIFY2(info.contains(QLatin1String("channel list: R (half), G (half), B (half), A (half), Z (float)")),
                 qPrintable(info));
    }

    void fromCacheDrawsTheSameFloatFiles()
    {
        const QString again = m_tmp.filePath(QStringLiteral("again"));
        const CliResult r = runKeyswarm({QStringLiteral("render"), QStringLiteral("--from-cache"), m_out,
                                         QStringLiteral("-o"), again, QStringLiteral("--exr"), QStringLiteral("--vdb"),
                                         QStringLiteral("--no-png"), QStringLiteral("--threads"), QStringLiteral("1"),
                                         QStringLiteral("--progress"), QStringLiteral("none")});
        KS_EXPECT_EXIT(r, 0);
        QVERIFY(filesIn(again, QStringLiteral("*.png")).isEmpty());
        for (const char* ext : {".exr", ".vdb"}) {
            const QString name = kName + QLatin1String(ext);
            const QByteArray a = readAll(QDir(m_out).filePath(name));
            QVERIFY2(!a.isEmpty(), qPrintable(name));
            QVERIFY2(a == readAll(QDir(again).filePath(name)), qPrintable(name + QStringLiteral(" differs")));
        }
    }

    void blenderImportsTheVolume()
    {
        const QString blender = QStringLiteral("/usr/bin/blender");
        if (!QFileInfo(blender).isExecutable())
            QSKIP("Blender is not installed (/usr/bin/blender)");
        QTemporaryDir home;
        QProcessEnvironment env = headlessEnvironment();
        env.insert(QStringLiteral("HOME"), home.path());
        // Blender's own OpenVDB reader, as File > Import > OpenVDB uses it (the operator needs a
        // window; the data API is the same loader).
        const QString script = QStringLiteral(
            "import bpy, sys\n"
            "path = sys.argv[sys.argv.index('--') + 1]\n"
            "volume = bpy.data.volumes.new('keyswarm')\n"
            "volume.filepath = path\n"
            "print('KS_LOADED', volume.grids.load(), volume.grids.error_message)\n"
            "print('KS_GRIDS', ' '.join(sorted(g.name + ':' + g.data_type for g in volume.grids)))\n"
            "obj = bpy.data.objects.new('keyswarm', volume)\n"
            "bpy.context.scene.collection.objects.link(obj)\n"
            "ev = obj.evaluated_get(bpy.context.evaluated_depsgraph_get())\n"
            "box = [tuple(c) for c in ev.bound_box]\n"
            "print('KS_BOX', *[repr(f(c[i] for c in box)) for f in (min, max) for i in range(3)])\n");
        const QString out = runTool(blender,
                                    {QStringLiteral("-b"), QStringLiteral("--factory-startup"),
                                     QStringLiteral("--python-exit-code"), QStringLiteral("1"),
                                     QStringLiteral("--python-expr"), script, QStringLiteral("--"),
                                     QDir(m_out).filePath(kName + QStringLiteral(".vdb"))},
                                    env, 110000);
        QVERIFY(!out.isNull());
        QVERIFY2(out.contains(QLatin1String("KS_LOADED True")), qPrintable(out));
        QVERIFY2(out.contains(QLatin1String("KS_GRIDS Cd:VECTOR_FLOAT density:FLOAT")), qPrintable(out));
        const QRegularExpressionMatch m = QRegularExpression(QStringLiteral("KS_BOX (.*)")).match(out);
        QVERIFY2(m.hasMatch(), qPrintable(out));
        const QStringList parts = m.captured(1).trimmed().split(QLatin1Char(' '));
        QCOMPARE(parts.size(), 6);
        double lo[3], hi[3];
        for (int i = 0; i < 3; ++i) {
            lo[i] = parts[i].toDouble();
            hi[i] = parts[i + 3].toDouble();
            QVERIFY2(hi[i] > lo[i], qPrintable(m.captured(0)));
        }
        // The box holds every visible particle of the frame (the PLY beside it), and is not much more.
        QString error;
        const auto particles = ks::render::PlyReader::read(QDir(m_out).filePath(kName + QStringLiteral(".ply")), &error);
        QVERIFY2(particles, qPrintable(error));
        const ks::render::ParticleView v = particles->view();
        QVERIFY(v.count > 1000);
        double seenLo[3] = {1e9, 1e9, 1e9}, seenHi[3] = {-1e9, -1e9, -1e9};
        for (std::size_t i = 0; i < v.count; ++i) {
            if (!(v.a[i] > 0.0f))
                continue;
            const double p[3] = {v.x[i], v.y[i], v.z[i]};
            for (int k = 0; k < 3; ++k) {
                QVERIFY2(p[k] >= lo[k] && p[k] <= hi[k],
                         qPrintable(QStringLiteral("particle %1 axis %2 at %3 outside %4..%5")
                                        .arg(i).arg(k).arg(p[k]).arg(lo[k]).arg(hi[k])));
                seenLo[k] = std::min(seenLo[k], p[k]);
                seenHi[k] = std::max(seenHi[k], p[k]);
            }
        }
        for (int k = 0; k < 3; ++k)
            QVERIFY2(lo[k] > seenLo[k] - 0.2 && hi[k] < seenHi[k] + 0.2, qPrintable(m.captured(0)));
    }
};

QTEST_GUILESS_MAIN(TestCliVolumes)
#include "test_cli_volumes.moc"
