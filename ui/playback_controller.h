#pragma once

#include "simulation_worker.h"

#include <QObject>
#include <QThread>
#include <QTimer>

namespace ks::ui {

/// The playhead and the simulation behind it, for the UI thread. The simulation runs on its own
/// thread (SimulationWorker); this object requests frames, plays them at the scene's fps (dropping
/// frames rather than queueing when the simulation is slower), loops, and reports what is shown.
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

    /// Checkpoint every `intervalFrames` frames within `budgetBytes`.
    void setCacheConfig(int intervalFrames, qint64 budgetBytes);
    void setBackToFront(bool on);
    void setThreads(int threads);
    /// Publish this keyframe's destinations with each frame (0: none); re-shows the frame.
    void setFocusKeyframe(std::uint32_t id);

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
    void cacheStatsChanged(const ks::ui::CacheStats& stats);
    void sceneRejected(const QString& message);

private:
    void onFrameReady(SpriteFramePtr frame, double latencyMs);
    void tick();

    QThread m_thread;
    SimulationWorker* m_worker = nullptr; // lives on m_thread; deleted when the thread finishes
    QTimer m_timer;
    int m_fps = 30;
    int m_frameCount = 240;
    int m_current = 0;
    bool m_loop = true;
    bool m_awaiting = false; // a playback frame is requested and not yet delivered
    bool m_hasScene = false;
    SpriteFramePtr m_shown;
    CacheStats m_cacheStats;
    double m_lastLatency = 0.0;
};

} // namespace ks::ui
