#pragma once

#include "simulation_worker.h"

#include <QElapsedTimer>
#include <QObject>
#include <QThread>
#include <QTimer>
#include <algorithm>
#include <functional>

namespace ks::ui {

/// The playhead and the simulation behind it, for the UI thread. The simulation runs on its own
/// thread (SimulationWorker); this object requests frames and plays them in real time: the frame
/// shown is the one the clock says (start frame + elapsed x fps), so when the simulation is slower
/// than the scene's fps frames are dropped, never played slow, and `keepingUp()` says so. Or, with
/// Sync::EveryFrame (Blender's "Play Every Frame"), every frame in turn, never faster than the fps:
/// a slow simulation plays slow, each frame it computes shown, where dropping would ask for frames
/// ever further ahead and show few. It loops over the in/out play range (the whole scene when
/// unset) and reports what is shown.
class PlaybackController : public QObject
{
    Q_OBJECT
public:
    explicit PlaybackController(QObject* parent = nullptr);
    ~PlaybackController() override;

    /// Replace the scene. `firstAffectedStep` is the first step the change can alter (0 for a new
    /// document); cached frames before it are kept. Re-shows the current frame.
    void setScene(const sim::SceneDef& def, std::int64_t firstAffectedStep = 0);
    /// Frames are 0 .. frameCount-1.
    void setFrameCount(int frames);
    int frameCount() const { return m_frameCount; }
    int fps() const { return m_fps; }

    int currentFrame() const { return m_current; }
    bool isPlaying() const { return m_timer.isActive(); }
    bool loops() const { return m_loop; }
    /// The last frame the worker delivered (may lag the playhead while it computes).
    SpriteFramePtr shownFrame() const { return m_shown; }
    const CacheStats& cacheStats() const { return m_cacheStats; }
    /// Latency of the last delivered frame, request to delivery, ms.
    double lastLatencyMs() const { return m_lastLatency; }
    /// While playing: false when frames were dropped (Sync::RealTime) or shown late
    /// (Sync::EveryFrame) over the last second.
    bool keepingUp() const { return m_keepingUp; }
    /// Frames shown per second while playing, over the last second (0 when paused).
    double shownFps() const { return m_shownFps; }
    /// Frames skipped to stay in real time since play() started.
    int droppedFrames() const { return m_dropped; }
    enum class Sync
    {
        RealTime,   ///< the frame the clock says: frames dropped when the simulation is slow
        EveryFrame, ///< every frame in turn, at most fps per second: slow when the simulation is
    };
    void setSync(Sync sync);
    Sync sync() const { return m_sync; }
    /// Loop over [in, out] (inclusive); -1/-1: the whole scene.
    void setPlayRange(int in, int out);
    int playStart() const { return m_in >= 0 ? std::min(m_in, m_frameCount - 1) : 0; }
    int playEnd() const { return m_out >= 0 ? std::min(m_out, m_frameCount - 1) : m_frameCount - 1; }
    /// The milliseconds clock playback follows (tests drive a fake one); default: monotonic.
    void setClock(std::function<qint64()> nowMs);

    /// Checkpoint every `intervalFrames` frames within `budgetBytes`.
    void setCacheConfig(int intervalFrames, qint64 budgetBytes);
    void setBackToFront(bool on);
    void setThreads(int threads);
    /// Publish this keyframe's destinations with each frame (0: none); re-shows the frame.
    void setFocusKeyframe(std::uint32_t id);
    /// The simulation's target cache (SimulationWorker::targetCache).
    std::shared_ptr<sim::TargetCache> targetCache() const { return m_worker->targetCache(); }

public slots:
    /// Move the playhead and request that frame.
    void seek(int frame);
    void play();
    void pause();
    void togglePlay();
    void setLoop(bool loop);
    void stepForward() { seek(m_current + 1); }
    void stepBackward() { seek(m_current - 1); }
    void goToStart() { seek(0); }
    void goToEnd() { seek(m_frameCount - 1); }

signals:
    void currentFrameChanged(int frame);
    void frameShown(ks::ui::SpriteFramePtr frame);
    void playingChanged(bool playing);
    /// While playing, the beat starts again: `frame` is due now (the soundtrack re-cues to it).
    void clockRestarted(int frame);
    void cacheStatsChanged(const ks::ui::CacheStats& stats);
    void sceneRejected(const QString& message);
    /// Playing state, shown fps or keeping-up changed (the viewport overlay follows).
    void playbackStatusChanged();
    /// A frame far from any cached state is being simulated: `reached` of `target`, from `from`.
    void simulating(int reached, int target, int from);

private:
    void onFrameReady(SpriteFramePtr frame, double latencyMs);
    void tick();
    /// Moves the playhead and asks for the frame, leaving the play clock alone; while playing, the
    /// worker prepares the frame after it.
    void request(int frame);
    /// While playing: asks the worker to compute the frame after the current one ahead of time.
    void prepareNext();
    void restartClock();
    /// restartClock(), and again once the frame asked for is delivered if it is still computing.
    void restartClockWhenShown();
    qint64 now() const;

    QThread m_thread;
    SimulationWorker* m_worker = nullptr; // lives on m_thread; deleted when the thread finishes
    QTimer m_timer;
    int m_fps = 30;
    int m_frameCount = 240;
    int m_current = 0;
    bool m_loop = true;
    Sync m_sync = Sync::RealTime;
    int m_rateWindowLate = 0; // EveryFrame: frames shown after their beat in the rate window
    bool m_awaiting = false; // a playback frame is requested and not yet delivered
    bool m_hasScene = false;
    SpriteFramePtr m_shown;
    CacheStats m_cacheStats;
    double m_lastLatency = 0.0;
    int m_in = -1;
    int m_out = -1;
    std::function<qint64()> m_clock; // empty: m_monotonic
    QElapsedTimer m_monotonic;
    qint64 m_playStartMs = 0; // clock time at which m_playStartFrame was due
    int m_playStartFrame = 0;
    bool m_clockAwaitsFrame = false;
    int m_dropped = 0;
    bool m_keepingUp = true;
    double m_shownFps = 0.0;
    qint64 m_rateWindowStartMs = 0; // shownFps / keepingUp are measured over ~1 s windows
    int m_rateWindowShown = 0;
    int m_lastCountedFrame = -1; // the last frame counted in the rate window
    int m_rateWindowDropped = 0;
};

} // namespace ks::ui
