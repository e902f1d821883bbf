// The final-look preview's stop (render::RenderStop): a LookRenderer render with a heavy look
// (volumetric with a light, motion blur, glow) stopped from another thread at a stop point of its
// first, middle or last passes ends at once, with no picture; the same renderer's next render is
// whole; and a render that is never stopped, with a live stop or none (ExportJob's way), gives the
// same bytes. No timing: the probe RenderStop runs at every stop point counts them and blocks the
// render where the test stops it.
#include "render/look_renderer.h"
#include "render/render_stop.h"

#include <QTest>
#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <random>
#include <thread>
#include <vector>

using namespace ks::render;

namespace {

/// A ball of moving particles, as arrays.
struct Cloud
{
    std::vector<float> x, y, z, r, g, b, a, size, vx, vy, vz;
    std::vector<std::uint32_t> id;

    explicit Cloud(std::size_t n)
    {
        std::mt19937 rng(7);
        std::uniform_real_distribution<float> u(-1.0f, 1.0f);
        for (std::size_t i = 0; i < n; ++i) {
            float px, py, pz;
            do {
                px = u(rng);
                py = u(rng);
                pz = u(rng);
            } while (px * px + py * py + pz * pz > 1.0f);
            x.push_back(px);
            y.push_back(py);
            z.push_back(pz);
            r.push_back(0.9f);
            g.push_back(0.6f + 0.3f * py);
            b.push_back(0.4f);
            a.push_back(0.5f);
            size.push_back(0.02f);
            vx.push_back(2.0f * py);
            vy.push_back(-2.0f * px);
            vz.push_back(0.0f);
            id.push_back(static_cast<std::uint32_t>(i));
        }
    }

    ParticleView view() const
    {
        ParticleView v;
        v.x = x.data();
        v.y = y.data();
        v.z = z.data();
        v.r = r.data();
        v.g = g.data();
        v.b = b.data();
        v.a = a.data();
        v.size = size.data();
        v.vx = vx.data();
        v.vy = vy.data();
        v.vz = vz.data();
        v.id = id.data();
        v.count = x.size();
        return v;
    }
};

constexpr int kThreads = 2;

/// Volumetric, lit from the upper left, 4-sample motion blur and a glow, 480x270 on 2 threads.
ExportDef heavyLook()
{
    ExportDef def;
    def.camera.width = 480;
    def.camera.height = 270;
    def.camera.visibleHeight = 2.4;
    def.render.shading = Shading::Volumetric;
    def.render.blend = BlendMode::Alpha;
    Light light;
    light.direction = {1.0, -1.0, -0.5};
    light.intensity = 2.0;
    def.render.lights = {light};
    def.render.ambient = {0.05f, 0.05f, 0.05f};
    def.render.attenuationMapSize = 256;
    def.render.threads = kThreads;
    def.render.motionBlur.shutterDegrees = 180.0f;
    def.render.motionBlur.samples = 4;
    def.render.glow.threshold = 0.3f;
    def.render.glow.radius = 6.0f;
    def.render.glow.intensity = 1.0f;
    return def;
}

QByteArray bytesOf(const QImage& image)
{
    return QByteArray(reinterpret_cast<const char*>(image.constBits()), image.sizeInBytes());
}

/// A stop source with a probe that counts the stop points and, at point `blockAt` (1-based),
/// hands over to the test's thread and waits until it has requested the stop.
struct Stopper
{
    std::stop_source source;
    std::atomic<int> points{0};
    std::atomic<int> pointsAfterStop{0};
    int blockAt = 0; // 0: never
    std::mutex mutex;
    std::condition_variable wake;
    bool reached = false; // point blockAt was reached
    bool stopped = false; // the test requested the stop

    RenderStop stop()
    {
        return RenderStop(source.get_token(), [this] {
            const int point = ++points;
            if (source.stop_requested()) {
                ++pointsAfterStop;
                return;
            }
            if (point != blockAt)
                return;
            std::unique_lock lock(mutex);
            reached = true;
            wake.notify_all();
            wake.wait_for(lock, std::chrono::minutes(2), [this] { return stopped; }); // a bound, no timing
        });
    }

    /// On the test's thread: waits for point blockAt, then stops the render.
    bool stopWhenReached()
    {
        std::unique_lock lock(mutex);
        if (!wake.wait_for(lock, std::chrono::minutes(2), [this] { return reached; }))
            return false;
        source.request_stop();
        stopped = true;
        wake.notify_all();
        return true;
    }
};

} // namespace

class TestRenderStop : public QObject
{
    Q_OBJECT

    Cloud m_cloud{150000};
    ExportDef m_look = heavyLook();
    static constexpr std::int64_t kFrame = 3;

private slots:
    void theDefaultStopNeverStopsAndAsksNothing()
    {
        QVERIFY(!RenderStop().requested());
        int probed = 0;
        std::stop_source source;
        const RenderStop live(source.get_token(), [&probed] { ++probed; });
        QVERIFY(!live.requested());
        QCOMPARE(probed, 1);
        source.request_stop();
        QVERIFY(live.requested());
        QCOMPARE(probed, 2);
    }

    void anUnstoppedRenderIsTheSameBytesWithOrWithoutAStop()
    {
        LookRenderer plain;
        QString error;
        const QImage reference = plain.render(m_look, m_cloud.view(), kFrame, &error);
        QVERIFY2(!reference.isNull(), qPrintable(error));

        Stopper stopper;
        LookRenderer live;
        const QImage withStop = live.render(m_look, m_cloud.view(), kFrame, &error, stopper.stop());
        QVERIFY2(!withStop.isNull(), qPrintable(error));
        QCOMPARE(bytesOf(withStop), bytesOf(reference));
        // Stop points all through it: at least one before each of the 17 bands and each glow run
        // of 64 rows (135 rows a thread, twice).
        qInfo("%d stop points in one render", stopper.points.load());
        QVERIFY2(stopper.points.load() >= 17 + 12, qPrintable(QString::number(stopper.points.load())));

        ExportDef oneThread = m_look;
        oneThread.render.threads = 1;
        LookRenderer single;
        QCOMPARE(bytesOf(single.render(oneThread, m_cloud.view(), kFrame, &error)), bytesOf(reference));
    }

    void aStopFromAnotherThreadEndsTheRenderAtOnceWithNoPicture_data()
    {
        QTest::addColumn<double>("at"); // where in the render, as a fraction of its stop points
        QTest::newRow("first point") << 0.0;
        QTest::newRow("light map") << 0.1;
        QTest::newRow("a quarter") << 0.25;
        QTest::newRow("half way") << 0.5;
        QTest::newRow("three quarters") << 0.75;
        QTest::newRow("last point") << 1.0;
    }

    void aStopFromAnotherThreadEndsTheRenderAtOnceWithNoPicture()
    {
        QFETCH(double, at);
        LookRenderer renderer;
        QString error;
        const QImage reference = renderer.render(m_look, m_cloud.view(), kFrame, &error);
        QVERIFY2(!reference.isNull(), qPrintable(error));
        Stopper counter;
        QVERIFY(!renderer.render(m_look, m_cloud.view(), kFrame, &error, counter.stop()).isNull());
        const int total = counter.points.load();

        Stopper stopper;
        stopper.blockAt = std::clamp(static_cast<int>(at * total), 1, total);
        QImage stopped;
        QString stoppedError;
        std::thread worker([&] {
            stopped = renderer.render(m_look, m_cloud.view(), kFrame, &stoppedError, stopper.stop());
        });
        const bool handedOver = stopper.stopWhenReached();
        worker.join();
        QVERIFY(handedOver);
        QVERIFY(stopped.isNull());
        QCOMPARE(stoppedError, QString::fromLatin1(RenderStop::message()));
        // Promptly: the blocked point sees the stop, the other render thread at most its next
        // point, and nothing runs after (the other thread may go on while the first one waits).
        qInfo("stopped at point %d of %d; %d points after the stop", stopper.blockAt, total,
              stopper.pointsAfterStop.load());
        QVERIFY2(stopper.pointsAfterStop.load() <= kThreads - 1,
                 qPrintable(QString::number(stopper.pointsAfterStop.load())));

        // The renderer's buffers were left unfinished: its next frame is whole all the same.
        QCOMPARE(bytesOf(renderer.render(m_look, m_cloud.view(), kFrame, &error)), bytesOf(reference));
    }

    void aStopBeforeTheRenderStartsDrawsNothing()
    {
        Stopper stopper;
        stopper.source.request_stop();
        LookRenderer renderer;
        QString error;
        QVERIFY(renderer.render(m_look, m_cloud.view(), kFrame, &error, stopper.stop()).isNull());
        QCOMPARE(error, QString::fromLatin1(RenderStop::message()));
        QCOMPARE(stopper.points.load(), 1);
    }
};

QTEST_GUILESS_MAIN(TestRenderStop)
#include "test_render_stop.moc"
