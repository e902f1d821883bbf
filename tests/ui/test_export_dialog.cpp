// The export dialog runs in the background with progress and writes the same frames as
// `keyswarm render` for the same settings, and shares the editor's target cache.
#include "document/examples.h"
#include "document/scene_writer.h"
#include "export_dialog.h"
#include "sim/target_cache.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QProcess>
#include <QProgressBar>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

using namespace ks;

namespace {

doc::Scene smallScene()
{
    doc::Scene scene;
    scene.settings.durationFrames = 20;
    scene.settings.width = 160;
    scene.settings.height = 90;
    doc::Source s;
    s.def.id = 1;
    s.def.name = "ball";
    s.def.count = 400;
    s.def.radius = 0.4;
    s.def.size = 0.02;
    s.def.velocityJitter = 0.5;
    scene.sources.push_back(s);
    return scene;
}

QByteArray readAll(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

/// Frame `frame` of `scene` exported by the dialog into `dir` (PNG bytes; empty when it failed).
QByteArray exportedFrame(const doc::Scene& scene, const QString& dir, int frame,
                         std::shared_ptr<sim::TargetCache> targets)
{
    ui::ExportDialog dialog(scene, doc::exampleDir(), QStringLiteral("torus.keyswarm"));
    dialog.setOutputDir(dir);
    dialog.setFrameRange(frame, frame);
    dialog.setTargetCache(std::move(targets));
    QSignalSpy finished(&dialog, &ui::ExportDialog::finished);
    if (!dialog.start() || !finished.wait(120000) || !dialog.result().ok)
        return {};
    return readAll(dir + QStringLiteral("/frame_%1.png").arg(frame, 4, 10, QLatin1Char('0')));
}

} // namespace

class TestExportDialog : public QObject
{
    Q_OBJECT

private slots:
    void exportsInTheBackgroundLikeTheCommandLine();
    void offersFloatFramesAndVolumes();
    void sharesTheEditorsTargetCache();
};

void TestExportDialog::exportsInTheBackgroundLikeTheCommandLine()
{
    QTemporaryDir tmp;
    const doc::Scene scene = smallScene();
    const QString project = tmp.filePath(QStringLiteral("small.keyswarm"));
    doc::SceneWriter::writeFile(scene, project);

    ui::ExportDialog dialog(scene, tmp.path(), QStringLiteral("small.keyswarm"));
    dialog.setOutputDir(tmp.filePath(QStringLiteral("dialog")));
    dialog.setFrameRange(0, 5);
    QSignalSpy finished(&dialog, &ui::ExportDialog::finished);
    QVERIFY(dialog.start());
    QVERIFY(dialog.isRunning());
    QVERIFY(finished.wait(60000));
    QVERIFY2(dialog.result().ok, qPrintable(dialog.result().error));
    QCOMPARE(dialog.result().framesWritten, std::int64_t(6));
    const QProgressBar* bar = dialog.findChild<QProgressBar*>();
    QVERIFY(bar);
    QCOMPARE(bar->value(), 6);

    const QString cli = qEnvironmentVariable("KEYSWARM_BINARY_DIR") + QStringLiteral("/bin/keyswarm");
    if (!QFileInfo::exists(cli))
        QSKIP("the keyswarm binary is not built in this tree; only the dialog half ran");
    QProcess render;
    render.start(cli,
                 {QStringLiteral("render"), project, QStringLiteral("-o"),
                  tmp.filePath(QStringLiteral("cli")), QStringLiteral("--frames"), QStringLiteral("0-5")});
    QVERIFY(render.waitForFinished(120000));
    QCOMPARE(render.exitCode(), 0);
    for (int f = 0; f <= 5; ++f) {
        const QString name = QStringLiteral("frame_%1.png").arg(f, 4, 10, QLatin1Char('0'));
        const QByteArray a = readAll(tmp.filePath(QStringLiteral("dialog/") + name));
        const QByteArray b = readAll(tmp.filePath(QStringLiteral("cli/") + name));
        QVERIFY2(!a.isEmpty(), qPrintable(name));
        QVERIFY2(a == b, qPrintable(name + QStringLiteral(" differs from keyswarm render")));
    }
}

void TestExportDialog::offersFloatFramesAndVolumes()
{
    QTemporaryDir tmp;
    doc::Scene scene = smallScene();
    scene.exportSettings.exr = true; // the document's choices are the dialog's defaults
    const QString project = tmp.filePath(QStringLiteral("small.keyswarm"));
    doc::SceneWriter::writeFile(scene, project);

    ui::ExportDialog dialog(scene, tmp.path(), QStringLiteral("small.keyswarm"));
    auto* png = dialog.findChild<QCheckBox*>(QStringLiteral("exportPng"));
    auto* exr = dialog.findChild<QCheckBox*>(QStringLiteral("exportExr"));
    auto* vdb = dialog.findChild<QCheckBox*>(QStringLiteral("exportVdb"));
    auto* voxel = dialog.findChild<QDoubleSpinBox*>(QStringLiteral("exportVoxelSize"));
    QVERIFY(png && exr && vdb && voxel);
    QVERIFY(png->isChecked());
    QVERIFY(exr->isChecked());
    QVERIFY(!vdb->isChecked());
    QVERIFY(!voxel->isEnabled()); // only with volumes
    QCOMPARE(voxel->text(), QStringLiteral("one pixel"));
    QCOMPARE(dialog.exportDef().voxelSize, 0.0);

    QTest::mouseClick(png, Qt::LeftButton);
    QTest::mouseClick(vdb, Qt::LeftButton);
    QVERIFY(voxel->isEnabled());
    voxel->setValue(0.05);
    const render::ExportDef def = dialog.exportDef();
    QVERIFY(!def.png);
    QVERIFY(def.exr);
    QVERIFY(def.vdb);
    QCOMPARE(def.voxelSize, 0.05);

    dialog.setOutputDir(tmp.filePath(QStringLiteral("dialog")));
    dialog.setFrameRange(2, 3);
    QSignalSpy finished(&dialog, &ui::ExportDialog::finished);
    QVERIFY(dialog.start());
    QVERIFY(finished.wait(60000));
    QVERIFY2(dialog.result().ok, qPrintable(dialog.result().error));

    const QString cli = qEnvironmentVariable("KEYSWARM_BINARY_DIR") + QStringLiteral("/bin/keyswarm");
    if (!QFileInfo::exists(cli))
        QSKIP("the keyswarm binary is not built in this tree; only the dialog half ran");
    QProcess render;
    render.start(cli, {QStringLiteral("render"), project, QStringLiteral("-o"), tmp.filePath(QStringLiteral("cli")),
                       QStringLiteral("--frames"), QStringLiteral("2-3"), QStringLiteral("--no-png"),
                       QStringLiteral("--vdb"), QStringLiteral("--voxel-size"), QStringLiteral("0.05")});
    QVERIFY(render.waitForFinished(120000));
    QCOMPARE(render.exitCode(), 0);
    for (const QString& name : {QStringLiteral("frame_0002.exr"), QStringLiteral("frame_0003.vdb")}) {
        const QByteArray a = readAll(tmp.filePath(QStringLiteral("dialog/") + name));
        QVERIFY2(!a.isEmpty(), qPrintable(name));
        QVERIFY2(a == readAll(tmp.filePath(QStringLiteral("cli/") + name)),
                 qPrintable(name + QStringLiteral(" differs from keyswarm render")));
    }
    QVERIFY(!QFile::exists(tmp.filePath(QStringLiteral("dialog/frame_0002.png"))));
}

void TestExportDialog::sharesTheEditorsTargetCache()
{
    // The torus example's mesh target activates at frame 55: an export past it samples the mesh and
    // assigns once; a second export with the same cache (the editor's, in the app) finds both, and
    // every export writes the same frame as one without a cache.
    QTemporaryDir tmp;
    doc::Scene scene = doc::exampleScene(QStringLiteral("torus"));
    scene.settings.width = 160;
    scene.settings.height = 90;
    const int frame = 56;
    const QByteArray plain = exportedFrame(scene, tmp.filePath(QStringLiteral("plain")), frame, nullptr);
    QVERIFY(!plain.isEmpty());
    auto cache = std::make_shared<sim::TargetCache>();
    QVERIFY(exportedFrame(scene, tmp.filePath(QStringLiteral("first")), frame, cache) == plain);
    QCOMPARE(cache->stats().meshSampleMisses, std::size_t{1});
    QCOMPARE(cache->stats().meshSampleHits, std::size_t{0});
    QVERIFY(exportedFrame(scene, tmp.filePath(QStringLiteral("second")), frame, cache) == plain);
    QCOMPARE(cache->stats().meshSampleHits, std::size_t{1});
    QCOMPARE(cache->stats().assign3dHits, std::size_t{1});
    QCOMPARE(cache->stats().meshSampleMisses, std::size_t{1});
}

QTEST_MAIN(TestExportDialog)
#include "test_export_dialog.moc"
