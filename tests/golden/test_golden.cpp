// Golden-image tests (STYLE §7): each bundled example is simulated and rendered by the export
// path at chosen frames (before, during and after its keyframes) and compared with the stored
// PNG. Rendering is deterministic, so on the machine that made the goldens the bytes match;
// the tolerance leaves room for another compiler or libm moving a few particles by a hair.

#include "document/examples.h"
#include "document/scene.h"
#include "document/scene_builder.h"
#include "render/depth_of_field.h"
#include "render/motion_blur.h"
#include "render/png_writer.h"
#include "render/splat_renderer.h"
#include "sim/world.h"

#include <QDir>
#include <QFile>
#include <QImage>
#include <QTest>

#include <cmath>
#include <cstdlib>

using namespace ks;

namespace {

/// Goldens are rendered at a quarter of the 1280x720 frame: small files, same framing.
constexpr int kGoldenWidth = 320;

/// Worst tolerated difference: mean absolute channel error, and the share of pixels off by more
/// than kLoudDifference in some channel.
constexpr double kMaxMeanError = 1.0;
constexpr double kMaxLoudShare = 0.005;
constexpr int kLoudDifference = 24;

struct Comparison
{
    double meanError = 0.0;
    double loudShare = 0.0;
    QImage diff; ///< |actual - expected| * 4, for a human
};

Comparison compare(const QImage& actualIn, const QImage& expectedIn)
{
    const QImage actual = actualIn.convertToFormat(QImage::Format_RGBA8888);
    const QImage expected = expectedIn.convertToFormat(QImage::Format_RGBA8888);
    Comparison c;
    c.diff = QImage(actual.size(), QImage::Format_RGBX8888);
    double sum = 0.0;
    qint64 loud = 0;
    for (int y = 0; y < actual.height(); ++y) {
        const uchar* a = actual.constScanLine(y);
        const uchar* e = expected.constScanLine(y);
        uchar* d = c.diff.scanLine(y);
        for (int x = 0; x < actual.width(); ++x) {
            int worst = 0;
            for (int ch = 0; ch < 4; ++ch) {
                const int delta = std::abs(int(a[4 * x + ch]) - int(e[4 * x + ch]));
                sum += delta;
                worst = std::max(worst, delta);
                d[4 * x + ch] = ch == 3 ? 255 : uchar(std::min(255, delta * 4));
            }
            loud += worst > kLoudDifference;
        }
    }
    const double pixels = double(actual.width()) * actual.height();
    c.meanError = sum / (pixels * 4.0);
    c.loudShare = double(loud) / pixels;
    return c;
}

QString goldenDir()
{
    return QDir(qEnvironmentVariable("KEYSWARM_SOURCE_DIR", QStringLiteral(KEYSWARM_GOLDEN_SOURCE_DIR)))
        .filePath(QStringLiteral("tests/golden"));
}

} // namespace

class TestGolden : public QObject
{
    Q_OBJECT

private slots:
    void example_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<QList<int>>("frames");
        // Free smoke, mid-flight, formed (arrival), and after the release or colour change.
        QTest::newRow("howdy") << "howdy" << QList<int>{0, 90, 140, 210};
        QTest::newRow("letter-s") << "letter-s" << QList<int>{0, 105, 180};
        QTest::newRow("image-morph") << "image-morph" << QList<int>{0, 30, 165};
        QTest::newRow("torus") << "torus" << QList<int>{0, 90, 130};
    }

    void example()
    {
        QFETCH(QString, name);
        QFETCH(QList<int>, frames);
        const doc::Scene scene = doc::exampleScene(name);
        sim::World world(doc::toSceneDef(scene, doc::exampleDir()), sim::WorldOptions{2});
        render::Camera camera = doc::cameraOf(scene.settings);
        camera.height = camera.height * kGoldenWidth / camera.width;
        camera.width = kGoldenWidth;
        render::RenderSettings settings = doc::renderSettingsOf(scene.settings);
        settings.threads = 2;
        render::SplatRenderer renderer(settings);
        // The look effects that work on particles, as the export runs them (ExportJob): motion
        // blur (the howdy example's smoke) and depth of field.
        render::MotionBlur blur;
        render::DepthOfField lens;
        const bool regenerate = qEnvironmentVariableIntValue("KEYSWARM_REGENERATE_GOLDEN") != 0;
        const QDir dir(QDir(goldenDir()).filePath(name));

        for (int frame : frames) {
            world.advanceTo(world.def().grid.frameToStep(frame));
            QString error;
            const render::ParticleView drawn =
                lens.apply(blur.expand(render::ParticleView::fromBuffer(world.particles()), settings.motionBlur,
                                       scene.settings.fps, frame, camera, {}),
                           settings.depthOfField, camera, settings);
            const QImage actual = renderer.render(drawn, camera, &error);
            QVERIFY2(!actual.isNull(), qPrintable(error));
            const QString file = dir.filePath(QStringLiteral("frame_%1.png").arg(frame, 4, 10, QLatin1Char('0')));
            if (regenerate) {
                QDir().mkpath(dir.path());
                QVERIFY2(render::writePng(actual, file, &error, 9), qPrintable(error));
                continue;
            }
            const QImage expected(file);
            QVERIFY2(!expected.isNull(),
                     qPrintable(QStringLiteral("%1 missing: run with KEYSWARM_REGENERATE_GOLDEN=1").arg(file)));
            QCOMPARE(actual.size(), expected.size());
            const Comparison c = compare(actual, expected);
            if (c.meanError > kMaxMeanError || c.loudShare > kMaxLoudShare) {
                // Leave the evidence beside the test binary.
                const QString stem = QStringLiteral("golden_%1_%2").arg(name).arg(frame);
                render::writePng(actual, stem + "_actual.png");
                render::writePng(c.diff, stem + "_diff.png");
            }
            QVERIFY2(c.meanError <= kMaxMeanError,
                     qPrintable(QStringLiteral("%1 frame %2: mean error %3").arg(name).arg(frame).arg(c.meanError)));
            QVERIFY2(c.loudShare <= kMaxLoudShare,
                     qPrintable(QStringLiteral("%1 frame %2: %3% of pixels differ by more than %4")
                                    .arg(name).arg(frame).arg(100.0 * c.loudShare).arg(kLoudDifference)));
        }
    }

    void toleranceCatchesRealChanges()
    {
        // The tolerance must not swallow a visible change: the formed "Howdy" moved by 2 px fails.
        const QImage golden(QDir(goldenDir()).filePath(QStringLiteral("howdy/frame_0140.png")));
        if (golden.isNull())
            QSKIP("goldens not generated yet");
        const QImage shifted = golden.copy(2, 0, golden.width(), golden.height());
        const Comparison c = compare(shifted, golden);
        QVERIFY(c.meanError > kMaxMeanError || c.loudShare > kMaxLoudShare);
        const Comparison same = compare(golden, golden);
        QCOMPARE(same.meanError, 0.0);
    }

    void goldensAreNotBlank()
    {
        // A golden that shows nothing would pass vacuously: the formed frames must show particles.
        for (const QString& file : {QStringLiteral("howdy/frame_0140.png"), QStringLiteral("letter-s/frame_0105.png"),
                                    QStringLiteral("image-morph/frame_0165.png")}) {
            const QImage image(QDir(goldenDir()).filePath(file));
            if (image.isNull())
                QSKIP("goldens not generated yet");
            const QImage rgba = image.convertToFormat(QImage::Format_RGBA8888);
            qint64 lit = 0;
            for (int y = 0; y < rgba.height(); ++y)
                for (int x = 0; x < rgba.width(); ++x)
                    lit += rgba.constScanLine(y)[4 * x + 1] > 40;
            QVERIFY2(lit > rgba.width() * rgba.height() / 100, qPrintable(file));
        }
    }
};

QTEST_MAIN(TestGolden)
#include "test_golden.moc"
