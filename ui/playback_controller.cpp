#include "playback_controller.h"

#include <algorithm>

namespace ks::ui {

PlaybackController::PlaybackController(QObject* parent) : QObject(parent)
{
    m_worker = new SimulationWorker;
    m_worker->moveToThread(&m_thread);
    connect(&m_thread, &QThread::finished, m_worker, &QObject::deleteLater);
    connect(m_worker, &SimulationWorker::frameReady, this, &PlaybackController::onFrameReady);
    connect(m_worker, &SimulationWorker::cacheChanged, this, [this](const CacheStats& stats) {
        m_cacheStats = stats;
        emit cacheStatsChanged(stats);
    });
    connect(m_worker, &SimulationWorker::sceneRejected, this, &PlaybackController::sceneRejected);
    m_thread.setObjectName(QStringLiteral("keyswarm-simulation"));
    m_thread.start();
    m_timer.setTimerType(Qt::PreciseTimer);
    m_timer.setInterval(1000 / m_fps);
    connect(&m_timer, &QTimer::timeout, this, &PlaybackController::tick);
}

PlaybackController::~PlaybackController()
{
    m_timer.stop();
    m_thread.quit();
    m_thread.wait();
}

void PlaybackController::setScene(const sim::SceneDef& def, std::int64_t firstAffectedStep)
{
    m_fps = std::max(1, def.grid.fps);
    m_timer.setInterval(std::max(1, 1000 / m_fps));
    m_hasScene = true;
    m_worker->postScene(def, firstAffectedStep);
    m_worker->postFrame(m_current);
    m_awaiting = true;
}

void PlaybackController::setFrameCount(int frames)
{
    m_frameCount = std::max(1, frames);
    if (m_current >= m_frameCount)
        seek(m_frameCount - 1);
}

void PlaybackController::setCacheConfig(int intervalFrames, qint64 budgetBytes)
{
    m_worker->postCacheConfig(intervalFrames, budgetBytes);
}

void PlaybackController::setBackToFront(bool on)
{
    m_worker->setBackToFront(on);
}

void PlaybackController::setThreads(int threads)
{
    m_worker->setThreads(threads);
}

void PlaybackController::setFocusKeyframe(std::uint32_t id)
{
    m_worker->setFocusKeyframe(id);
    seek(m_current);
}

void PlaybackController::seek(int frame)
{
    frame = std::clamp(frame, 0, m_frameCount - 1);
    const bool moved = frame != m_current;
    m_current = frame;
    if (m_hasScene) {
        m_worker->postFrame(frame);
        m_awaiting = true;
    }
    if (moved)
        emit currentFrameChanged(frame);
}

void PlaybackController::play()
{
    if (m_timer.isActive())
        return;
    if (!m_loop && m_current >= m_frameCount - 1)
        seek(0);
    m_timer.start();
    emit playingChanged(true);
}

void PlaybackController::pause()
{
    if (!m_timer.isActive())
        return;
    m_timer.stop();
    emit playingChanged(false);
}

void PlaybackController::togglePlay()
{
    if (isPlaying())
        pause();
    else
        play();
}

void PlaybackController::setLoop(bool loop)
{
    m_loop = loop;
}

void PlaybackController::tick()
{
    // Drop frames instead of queueing them: the playhead advances only when the last one is shown.
    if (m_awaiting)
        return;
    int next = m_current + 1;
    if (next >= m_frameCount) {
        if (!m_loop) {
            pause();
            return;
        }
        next = 0;
    }
    seek(next);
}

void PlaybackController::onFrameReady(SpriteFramePtr frame, double latencyMs)
{
    m_shown = std::move(frame);
    m_lastLatency = latencyMs;
    if (m_shown && m_shown->frame == m_current)
        m_awaiting = false;
    emit frameShown(m_shown);
}

} // namespace ks::ui
