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
    connect(m_worker, &SimulationWorker::progress, this, &PlaybackController::simulating);
    m_monotonic.start();
    m_thread.setObjectName(QStringLiteral("keyswarm-simulation"));
    m_thread.start();
    m_timer.setTimerType(Qt::PreciseTimer);
    // The timer only polls the clock; a short interval keeps the shown frame close to the due one.
    m_timer.setInterval(std::max(1, 1000 / (2 * m_fps)));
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
    if (std::max(1, def.grid.fps) != m_fps) {
        m_fps = std::max(1, def.grid.fps);
        m_timer.setInterval(std::max(1, 1000 / (2 * m_fps)));
        restartClock();
    }
    m_hasScene = true;
    m_worker->postScene(def, firstAffectedStep);
    m_worker->postFrame(m_current);
    m_awaiting = true;
    prepareNext();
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
    request(frame);
    if (isPlaying())
        restartClockWhenShown(); // a scrub while playing plays on from where the user put it
}

void PlaybackController::restartClockWhenShown()
{
    // A far frame may take a while: the beat starts when it is on screen, or playback would jump
    // past the frame the user chose as soon as it arrives.
    restartClock();
    m_clockAwaitsFrame = m_awaiting;
}

void PlaybackController::request(int frame)
{
    frame = std::clamp(frame, 0, m_frameCount - 1);
    const bool moved = frame != m_current;
    m_current = frame;
    if (m_hasScene) {
        m_worker->postFrame(frame);
        m_awaiting = true;
        prepareNext();
    }
    if (moved)
        emit currentFrameChanged(frame);
}

void PlaybackController::prepareNext()
{
    if (!m_hasScene || !isPlaying())
        return;
    if (m_current < playEnd())
        m_worker->prepareFrame(m_current + 1);
    else if (m_loop)
        m_worker->prepareFrame(playStart());
}

void PlaybackController::setPlayRange(int in, int out)
{
    m_in = in;
    m_out = out;
    if (isPlaying() && (m_current < playStart() || m_current > playEnd()))
        seek(playStart());
    restartClock();
}

void PlaybackController::setClock(std::function<qint64()> nowMs)
{
    m_clock = std::move(nowMs);
    restartClock();
}

qint64 PlaybackController::now() const
{
    return m_clock ? m_clock() : m_monotonic.elapsed();
}

void PlaybackController::restartClock()
{
    m_playStartMs = now();
    m_playStartFrame = m_current;
    if (isPlaying())
        emit clockRestarted(m_current);
}

void PlaybackController::play()
{
    if (m_timer.isActive())
        return;
    if (m_current < playStart() || m_current > playEnd() || (!m_loop && m_current >= playEnd()))
        request(playStart());
    restartClockWhenShown();
    m_dropped = 0;
    m_keepingUp = true;
    m_shownFps = 0.0;
    m_rateWindowStartMs = m_playStartMs;
    m_rateWindowShown = 0;
    m_lastCountedFrame = -1;
    m_rateWindowDropped = 0;
    m_rateWindowLate = 0;
    m_timer.start();
    prepareNext();
    emit playingChanged(true);
    emit playbackStatusChanged();
}

void PlaybackController::pause()
{
    if (!m_timer.isActive())
        return;
    m_timer.stop();
    m_shownFps = 0.0;
    m_keepingUp = true;
    emit playingChanged(false);
    emit playbackStatusChanged();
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

void PlaybackController::setSync(Sync sync)
{
    m_sync = sync;
    restartClock();
}

void PlaybackController::tick()
{
    // The frame due now, by the clock. While the last request is still being computed nothing new
    // is asked for (the worker would chase an ever-moving target); once it is shown, playback jumps
    // to the due frame, dropping the ones in between.
    if (m_awaiting)
        return;
    const qint64 t = now();
    int due = m_playStartFrame + static_cast<int>((t - m_playStartMs) * m_fps / 1000);
    if (due <= m_current)
        return;
    if (m_sync == Sync::EveryFrame && due > m_current + 1) {
        // Behind the beat: the next frame anyway, and the beat starts again from it, so a slow
        // stretch does not turn into a rush once the simulation is fast again.
        ++m_rateWindowLate;
        m_playStartFrame = m_current + 1;
        m_playStartMs = t;
        due = m_current + 1;
    }
    if (due > playEnd()) {
        if (!m_loop) {
            request(playEnd());
            pause();
            return;
        }
        // Wrap in time too, so a loop keeps the beat instead of restarting the clock late.
        const int span = playEnd() - playStart() + 1;
        const int past = due - playEnd() - 1;
        due = playStart() + past % span;
        m_playStartFrame = due;
        m_playStartMs = t;
    } else {
        const int skipped = due - m_current - 1;
        m_dropped += skipped;
        m_rateWindowDropped += skipped;
    }
    request(due);
}

void PlaybackController::onFrameReady(SpriteFramePtr frame, double latencyMs)
{
    m_shown = std::move(frame);
    m_lastLatency = latencyMs;
    if (m_shown && m_shown->frame == m_current) {
        m_awaiting = false;
        if (m_clockAwaitsFrame) {
            m_clockAwaitsFrame = false;
            restartClock();
        }
    }
    emit frameShown(m_shown);
    if (!isPlaying())
        return;
    // Only frames that advance playback count (a re-delivered or prepared frame is not one more
    // frame seen), and the figure never claims more than the scene's rate: playback follows the
    // clock, so a window that caught a frame early at its start is not faster than real time.
    if (!m_shown || m_shown->frame == m_lastCountedFrame)
        return;
    m_lastCountedFrame = m_shown->frame;
    ++m_rateWindowShown;
    const qint64 t = now();
    if (t - m_rateWindowStartMs >= 1000) {
        m_shownFps = std::min<double>(m_fps, m_rateWindowShown * 1000.0 / static_cast<double>(t - m_rateWindowStartMs));
        m_keepingUp = m_rateWindowDropped == 0 && m_rateWindowLate == 0;
        m_rateWindowStartMs = t;
        m_rateWindowShown = 0;
        m_rateWindowDropped = 0;
        m_rateWindowLate = 0;
        emit playbackStatusChanged();
    } else if ((m_rateWindowDropped > 0 || m_rateWindowLate > 0) && m_keepingUp) {
        m_keepingUp = false; // say so at once; the rate follows at the end of the window
        emit playbackStatusChanged();
    }
}

} // namespace ks::ui
