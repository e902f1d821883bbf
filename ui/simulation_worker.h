#pragma once

#include "checkpoint_cache.h"
#include "sim/scene_def.h"
#include "sprite_frame.h"
#include "sprite_frame_pool.h"

#include <QObject>
#include <QVector>
#include <atomic>
#include <memory>
#include <mutex>
#include <optional>

namespace ks::sim {
class TargetCache;
class World;
}

namespace ks::ui {

/// What the cache holds, for the status bar and the timeline's cache ticks.
struct CacheStats
{
    QVector<int> frames;
    qint64 bytes = 0;
    qint64 budget = 0;
    int interval = 0;     ///< effective K (may be a multiple of the user's K after thinning)
    int baseInterval = 0; ///< the user's K
};

/// Owns the sim::World and the checkpoint cache on the simulation thread. Requests are posted
/// from the UI thread and coalesced: only the newest wanted frame is computed, and a pending scene
/// change or a jump backwards interrupts a long simulation between frames, so the UI never waits
/// for work it no longer needs. While playing, the frame after the one shown is prepared ahead
/// (prepareFrame), so the simulation works while the UI shows, instead of waiting for the next tick.
class SimulationWorker : public QObject
{
    Q_OBJECT
public:
    SimulationWorker();
    ~SimulationWorker() override;

    /// Thread-safe: replace the scene; states from `firstAffectedStep` on are invalid.
    void postScene(const sim::SceneDef& def, std::int64_t firstAffectedStep);
    /// Thread-safe: show this frame next (replaces any not yet started request, and any frame to
    /// prepare).
    void postFrame(int frame);
    /// Thread-safe: once nothing else is asked for, compute this frame without showing it
    /// (playback's next frame); a postFrame() of it then answers at once.
    void prepareFrame(int frame);
    /// Thread-safe: cache configuration.
    void postCacheConfig(int intervalFrames, qint64 budgetBytes);
    /// Thread-safe: sort sprites back to front (alpha blending) when building frames.
    void setBackToFront(bool on) { m_backToFront = on; }
    /// Thread-safe: worker threads for World::step (results are identical for any count).
    void setThreads(int threads) { m_threads = threads; }
    /// Thread-safe: publish this keyframe's destinations with each frame (0: none).
    void setFocusKeyframe(std::uint32_t id) { m_focusKeyframe = id; }
    /// Thread-safe (set once, at construction): the target cache every World of this worker uses,
    /// for other Worlds of the same session (an export) to share.
    std::shared_ptr<sim::TargetCache> targetCache() const { return m_targets; }

signals:
    /// A frame is ready; `latencyMs` is from its request to now (what scrubbing feels like).
    void frameReady(ks::ui::SpriteFramePtr frame, double latencyMs);
    void cacheChanged(const ks::ui::CacheStats& stats);
    /// The scene was refused by the engine (the previous scene stays); message names the field.
    void sceneRejected(const QString& message);
    /// A long computation (a cold jump) is under way: at `reached` on the way from `from` to
    /// `target`, sent about every 100 ms.
    void progress(int reached, int target, int from);

private:
    void drain();
    void applyScene(sim::SceneDef def, std::int64_t firstAffectedStep);
    /// Simulates to `frame`; `show`: publishes it (frameReady), else keeps it as m_prepared.
    void computeFrame(int frame, double requestedAtMs, bool show);
    std::shared_ptr<SpriteFrame> buildFrame(int frame);
    /// The prepared frame when it is `frame` and built with the current settings, else null.
    std::shared_ptr<SpriteFrame> takePrepared(int frame);
    void publishCacheStats();
    bool sceneChangePending();

    std::mutex m_mutex; // guards the m_pending* members
    std::optional<sim::SceneDef> m_pendingScene;
    std::int64_t m_pendingInvalidation = 0;
    std::optional<int> m_pendingFrame;
    double m_pendingFrameTime = 0.0;
    std::optional<std::pair<int, qint64>> m_pendingCacheConfig;
    std::optional<int> m_pendingPrepare;
    bool m_drainQueued = false;

    std::unique_ptr<sim::World> m_world;
    CheckpointCache m_cache;
    // Sampled targets and assignments outlive each World: a cold jump after an edit that leaves a
    // keyframe's target alone does not sample (or, when the particles arrive alike, assign) again.
    const std::shared_ptr<sim::TargetCache> m_targets;
    std::atomic<bool> m_backToFront{false};
    std::atomic<int> m_threads{1};
    std::atomic<std::uint32_t> m_focusKeyframe{0};
    SpriteFramePool m_pool;
    // The frame computed ahead, with the settings it was built with; the world stands at its step.
    std::shared_ptr<SpriteFrame> m_prepared;
    bool m_preparedBackToFront = false;
    std::uint32_t m_preparedFocus = 0;
};

} // namespace ks::ui

Q_DECLARE_METATYPE(ks::ui::CacheStats)
Q_DECLARE_METATYPE(ks::ui::SpriteFramePtr)
