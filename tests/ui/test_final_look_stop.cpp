// The final-look preview keeps up with the artist's hand: with a heavy look (volumetric, a light,
// motion blur, glow at 1920x1080), frame A's render in flight is stopped when frame B is asked
// for (FramePreview::request), when the paused playhead moves on to B (FinalLook::setFrame) or the
// look is edited, so the preview ends showing B (or the edited look) and A's render is abandoned,
// not drawn to its end. Playing, a render in flight is never stopped for the next frame (the
// preview would starve). No timing: the renders are counted (FramePreview::finishedRenders,
// abandonedRenders) and A's render is held at one of its stop points (setStopPointHook) while the
// test asks for B, so it is surely in flight.
#include "final_look.h"
#include "frame_preview.h"

#include <QSignalSpy>
#include <QtTest>
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <random>

using namespace ks;

namespace {

constexpr qint64 kFrameA = 4;
constexpr qint64 kFrameB = 5;

/// A swirling ball of `n` particles at `frame`.
ui::SpriteFramePtr ball(qint64 frame, std::size_t n = 100000)
{
    auto out = std::make_shared<ui::SpriteFrame>();
    out->frame = frame;
    std::mt19937 rng(static_cast<unsigned>(frame));
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (std::size_t i = 0; i < n; ++i) {
        ui::SpriteInstance s;
        do {
            s.x = u(rng);
            s.y = u(rng);
            s.z = u(rng);
        } while (s.x * s.x + s.y * s.y + s.z * s.z > 1.0f);
        s.radius = 0.015f;
        s.r = 0.9f;
        s.g = 0.7f;
        s.b = 0.5f;
        s.a = 0.5f;
        out->sprites.push_back(s);
        out->motion.push_back({static_cast<std::uint32_t>(i), 2.0f * s.y, -2.0f * s.x, 0.0f});
    }
    return out;
}

render::ExportDef heavyLook()
{
    render::ExportDef def;
    def.camera.width = 1920;
    def.camera.height = 1080;
    def.camera.visibleHeight = 2.4;
    def.render.shading = render::Shading::Volumetric;
    def.render.blend = render::BlendMode::Alpha;
    render::Light light;
    light.direction = {1.0, -1.0, -0.5};
    light.intensity = 2.0;
    def.render.lights = {light};
    def.render.ambient = {0.05f, 0.05f, 0.05f};
    def.render.threads = 2;
    def.render.motionBlur.shutterDegrees = 180.0f;
    def.render.motionBlur.samples = 8;
    def.render.glow.threshold = 0.3f;
    def.render.glow.radius = 8.0f;
    def.render.glow.intensity = 1.0f;
    return def;
}

/// Holds the render of one frame at its `holdAt`-th stop point until released.
struct Gate
{
    qint64 frame = kFrameA;
    int holdAt = 3;
    std::atomic<int> points{0};
    std::mutex mutex;
    std::condition_variable wake;
    bool held = false;
    bool released = false;

    std::function<void(qint64)> hook()
    {
        return [this](qint64 drawn) {
            if (drawn != frame || ++points != holdAt)
                return;
            std::unique_lock lock(mutex);
            held = true;
            wake.notify_all();
            wake.wait_for(lock, std::chrono::minutes(2), [this] { return released; }); // a bound, no timing
        };
    }
    bool isHeld()
    {
        std::lock_guard lock(mutex);
        return held;
    }
    void release()
    {
        std::lock_guard lock(mutex);
        released = true;
        wake.notify_all();
    }
};

} // namespace

class TestFinalLookStop : public QObject
{
    Q_OBJECT

    ui::SpriteFramePtr m_a = ball(kFrameA);
    ui::SpriteFramePtr m_b = ball(kFrameB);

private slots:
    void aNewerRequestStopsTheRenderInFlight()
    {
        ui::FramePreview preview;
        Gate gate;
        preview.setStopPointHook(gate.hook());
        QSignalSpy ready(&preview, &ui::FramePreview::ready);
        QSignalSpy abandoned(&preview, &ui::FramePreview::abandoned);
        QSignalSpy failed(&preview, &ui::FramePreview::failed);

        preview.request({heavyLook(), m_a, false});
        QTRY_VERIFY_WITH_TIMEOUT(gate.isHeld(), 60000); // A is being drawn
        preview.request({heavyLook(), m_b, false});      // at once: B supersedes it
        gate.release();

        QTRY_VERIFY_WITH_TIMEOUT(!ready.isEmpty(), 120000);
        QTRY_VERIFY_WITH_TIMEOUT(!preview.busy(), 120000);
        QCoreApplication::processEvents();
        QCOMPARE(ready.size(), 1);
        QCOMPARE(ready.first().at(1).toLongLong(), kFrameB);
        const QImage shown = ready.first().at(0).value<QImage>();
        QCOMPARE(shown.size(), QSize(1920, 1080));
        QVERIFY(failed.isEmpty());
        QCOMPARE(abandoned.size(), 1);
        QCOMPARE(abandoned.first().at(0).toLongLong(), kFrameA);
        QCOMPARE(preview.finishedRenders(), 1); // B alone: A was not drawn to its end
        QCOMPARE(preview.abandonedRenders(), 1);
    }

    void movingThePausedPlayheadStopsTheOldFrame()
    {
        ui::FinalLook look;
        Gate gate;
        look.preview()->setStopPointHook(gate.hook());
        look.setLook(heavyLook());
        look.setTargetSize(QSize(1920, 1080));
        look.setFrame(m_a);
        QTRY_VERIFY_WITH_TIMEOUT(gate.isHeld(), 60000); // settled on A, A is being drawn
        look.setFrame(m_b);                             // the artist scrubs on
        gate.release();

        QTRY_VERIFY_WITH_TIMEOUT(!look.image().isNull(), 120000);
        QCOMPARE(look.status(), QStringLiteral("final look"));
        QCOMPARE(look.image().size(), QSize(1920, 1080));
        QVERIFY(!look.imageIsReduced());
        QTRY_VERIFY_WITH_TIMEOUT(!look.preview()->busy(), 120000);
        QCOMPARE(look.preview()->finishedRenders(), 1); // B's
        QCOMPARE(look.preview()->abandonedRenders(), 1); // A's
    }

    void editingTheLookStopsTheRenderInFlight()
    {
        ui::FinalLook look;
        Gate gate;
        look.preview()->setStopPointHook(gate.hook());
        look.setLook(heavyLook());
        look.setTargetSize(QSize(1920, 1080));
        look.setFrame(m_a);
        QTRY_VERIFY_WITH_TIMEOUT(gate.isHeld(), 60000);
        render::ExportDef edited = heavyLook();
        edited.render.background = {0.0f, 0.0f, 1.0f, 1.0f}; // a blue sky
        look.setLook(edited);
        gate.release();

        QTRY_VERIFY_WITH_TIMEOUT(!look.image().isNull(), 120000);
        QCOMPARE(look.image().pixelColor(0, 0), QColor(0, 0, 255)); // the edited look's picture
        QTRY_VERIFY_WITH_TIMEOUT(!look.preview()->busy(), 120000);
        QCOMPARE(look.preview()->finishedRenders(), 1);
        QCOMPARE(look.preview()->abandonedRenders(), 1);
    }

    void playingNeverStopsTheRenderInFlight()
    {
        ui::FinalLook look;
        Gate gate;
        look.preview()->setStopPointHook(gate.hook());
        look.setLook(heavyLook());
        look.setTargetSize(QSize(1920, 1080));
        look.setPlaying(true);
        look.setFrame(m_a);
        QTRY_VERIFY_WITH_TIMEOUT(gate.isHeld(), 60000);
        look.setFrame(m_b); // the next frame comes while A is drawn: A is still shown first
        gate.release();

        QTRY_VERIFY_WITH_TIMEOUT(look.preview()->finishedRenders() == 2 && !look.preview()->busy(), 120000);
        QTRY_COMPARE_WITH_TIMEOUT(look.status(), QStringLiteral("final look (reduced)"), 60000);
        QVERIFY(look.imageIsReduced());
        QCOMPARE(look.image().size(), QSize(960, 540));
        QCOMPARE(look.preview()->abandonedRenders(), 0);
    }
};

QTEST_MAIN(TestFinalLookStop)
#include "test_final_look_stop.moc"
