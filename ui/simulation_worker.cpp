#include "simulation_worker.h"

#include "render/particle_view.h"
#include "sim/target_cache.h"
#include "sim/validation_error.h"
#include "sim/world.h"

#include <QElapsedTimer>
#include <QMetaObject>
#include <algorithm>

namespace ks::ui {

namespace {

/// More frames than this to simulate for one request: a cold jump, with progress reports.
constexpr int kColdJumpFrames = 8;
constexpr double kProgressIntervalMs = 100.0;

/// Milliseconds on a monotonic clock shared by both threads.
double nowMs()
{
    static QElapsedTimer clock = [] {
        QElapsedTimer t;
        t.start();
        return t;
    }();
    return static_cast<double>(clock.nsecsElapsed()) / 1e6;
}

/// A checkpoint taken under an earlier version of the scene, re-labelled for the current one.
/// Valid because it predates the edit's first effect: keyframes added by the edit are still
/// pending at that step, and removed ones no longer matter.
sim::WorldState adaptState(const sim::WorldState& state, const sim::SceneDef& def)
{
    sim::WorldState out;
    out.step = state.step;
    out.particles = state.particles;
    out.keyframes.reserve(def.keyframes.size());
    for (const sim::KeyframeDef& k : def.keyframes) {
        const auto it = std::find_if(state.keyframes.begin(), state.keyframes.end(),
                                     [&](const sim::KeyframeTargets& t) { return t.keyframeId == k.id; });
        if (it != state.keyframes.end()) {
            out.keyframes.push_back(*it);
        } else {
            sim::KeyframeTargets pending;
            pending.keyframeId = k.id;
            out.keyframes.push_back(std::move(pending));
        }
    }
    for (const sim::Snapshot& s : state.snapshots)
        if (std::any_of(def.keyframes.begin(), def.keyframes.end(),
                        [&](const auto& k) { return k.id == s.keyframeId; }))
            out.snapshots.push_back(s);
    // A kept checkpoint lies before the edit's first effect, so the plausibility paths chosen so
    // far and the figures measured so far are what a straight run of the new def has there too.
    out.pathR = state.pathR;
    out.pathDx = state.pathDx;
    out.pathDy = state.pathDy;
    out.pathDz = state.pathDz;
    if (state.stats.size() == state.keyframes.size()) {
        for (const sim::KeyframeDef& k : def.keyframes) {
            const auto it = std::find_if(state.keyframes.begin(), state.keyframes.end(),
                                         [&](const sim::KeyframeTargets& t) { return t.keyframeId == k.id; });
            if (it == state.keyframes.end()) {
                out.stats.clear(); // a new keyframe: the world starts every figure over
                break;
            }
            out.stats.push_back(state.stats[static_cast<std::size_t>(it - state.keyframes.begin())]);
        }
    }
    return out;
}

/// Plausibility looks ahead: an evaluation at step e scores paths over [e, e + window) (to arrival
/// for window 0) with the forces of those steps, so an edit whose first effect is at step f also
/// changes the path choices of evaluations after f - window. The earliest step such a choice
/// could have been made, over the plausibility keyframes of `def` travelling at f.
std::int64_t lookAheadStart(const sim::SceneDef& def, std::int64_t f)
{
    std::int64_t first = f;
    for (const sim::KeyframeDef& k : def.keyframes) {
        const sim::PlausibilityDef& p = k.plausibility;
        if (!k.enabled || !p.enabled || f <= k.activation || f - k.activation > k.arrival - k.activation)
            continue;
        first = std::min(first, p.window == 0 ? k.activation : std::max(k.activation, f - p.window));
    }
    return first;
}

} // namespace

SimulationWorker::SimulationWorker() : m_targets(std::make_shared<sim::TargetCache>())
{
    qRegisterMetaType<ks::ui::CacheStats>();
    qRegisterMetaType<ks::ui::SpriteFramePtr>();
}

SimulationWorker::~SimulationWorker() = default;

void SimulationWorker::postScene(const sim::SceneDef& def, std::int64_t firstAffectedStep)
{
    std::lock_guard lock(m_mutex);
    // Several edits before the worker looks: the earliest first effect wins.
    m_pendingInvalidation =
        m_pendingScene ? std::min(m_pendingInvalidation, firstAffectedStep) : firstAffectedStep;
    m_pendingScene = def;
    if (!m_drainQueued) {
        m_drainQueued = true;
        QMetaObject::invokeMethod(this, &SimulationWorker::drain, Qt::QueuedConnection);
    }
}

void SimulationWorker::postFrame(int frame)
{
    std::lock_guard lock(m_mutex);
    m_pendingFrame = frame;
    m_pendingFrameTime = nowMs();
    m_pendingPrepare.reset();
    if (!m_drainQueued) {
        m_drainQueued = true;
        QMetaObject::invokeMethod(this, &SimulationWorker::drain, Qt::QueuedConnection);
    }
}

void SimulationWorker::prepareFrame(int frame)
{
    std::lock_guard lock(m_mutex);
    m_pendingPrepare = frame;
    if (!m_drainQueued) {
        m_drainQueued = true;
        QMetaObject::invokeMethod(this, &SimulationWorker::drain, Qt::QueuedConnection);
    }
}

void SimulationWorker::postCacheConfig(int intervalFrames, qint64 budgetBytes)
{
    std::lock_guard lock(m_mutex);
    m_pendingCacheConfig = std::make_pair(intervalFrames, budgetBytes);
    if (!m_drainQueued) {
        m_drainQueued = true;
        QMetaObject::invokeMethod(this, &SimulationWorker::drain, Qt::QueuedConnection);
    }
}

bool SimulationWorker::sceneChangePending()
{
    std::lock_guard lock(m_mutex);
    return m_pendingScene.has_value();
}

void SimulationWorker::drain()
{
    for (;;) {
        std::optional<sim::SceneDef> scene;
        std::int64_t invalidation = 0;
        std::optional<int> frame;
        double frameTime = 0.0;
        std::optional<std::pair<int, qint64>> config;
        std::optional<int> prepare;
        {
            std::lock_guard lock(m_mutex);
            if (!m_pendingScene && !m_pendingFrame && !m_pendingCacheConfig) {
                // Idle: work ahead on the frame playback will ask for next, if any.
                if (!m_pendingPrepare) {
                    m_drainQueued = false;
                    return;
                }
                prepare.swap(m_pendingPrepare);
            }
            scene.swap(m_pendingScene);
            invalidation = m_pendingInvalidation;
            frame.swap(m_pendingFrame);
            frameTime = m_pendingFrameTime;
            config.swap(m_pendingCacheConfig);
        }
        if (config) {
            if (config->first != m_cache.baseInterval())
                m_cache.setInterval(config->first);
            m_cache.setBudget(static_cast<std::size_t>(std::max<qint64>(0, config->second)));
            publishCacheStats();
        }
        if (scene)
            applyScene(std::move(*scene), invalidation);
        if (frame)
            computeFrame(*frame, frameTime, true);
        else if (prepare)
            computeFrame(*prepare, 0.0, false);
    }
}

void SimulationWorker::applyScene(sim::SceneDef def, std::int64_t firstAffectedStep)
{
    std::unique_ptr<sim::World> world;
    try {
        sim::WorldOptions options;
        options.threads = std::max(1, m_threads.load());
        options.targets = m_targets;
        world = std::make_unique<sim::World>(std::move(def), options);
    } catch (const std::exception& e) {
        emit sceneRejected(QString::fromStdString(e.what()));
        return;
    }
    const bool sameGrid = m_world && m_world->def().grid.fps == world->def().grid.fps &&
                          m_world->def().grid.substeps == world->def().grid.substeps;
    if (!sameGrid)
        m_cache.clear();
    else
        m_cache.invalidateFromStep(std::max<std::int64_t>(
            0, std::min(lookAheadStart(m_world->def(), firstAffectedStep),
                        lookAheadStart(world->def(), firstAffectedStep))));
    // Surviving checkpoints may list a different set of keyframes: re-label them once, here.
    std::vector<std::pair<int, sim::WorldState>> relabelled;
    for (int frame : m_cache.frames()) {
        int at = -1;
        const sim::WorldState* state = m_cache.nearestAtOrBefore(frame, &at);
        relabelled.emplace_back(frame, adaptState(*state, world->def()));
    }
    m_cache.clear();
    for (auto& [frame, state] : relabelled)
        m_cache.insert(frame, std::move(state));
    m_world = std::move(world);
    m_prepared.reset();
    if (m_cache.wants(0))
        m_cache.insert(0, m_world->saveState());
    publishCacheStats();
}

void SimulationWorker::computeFrame(int frame, double requestedAtMs, bool show)
{
    if (!m_world)
        return;
    m_world->setThreadCount(std::max(1, m_threads.load()));
    frame = std::max(0, frame);
    const sim::TimeGrid grid = m_world->def().grid;
    std::int64_t target = grid.frameToStep(frame);
    const std::int64_t current = m_world->currentStep();
    int checkpointFrame = -1;
    const sim::WorldState* checkpoint = m_cache.nearestAtOrBefore(frame, &checkpointFrame);
    const std::int64_t checkpointStep = checkpoint ? checkpoint->step : 0;
    if (current != target)
        m_prepared.reset(); // the world leaves the prepared frame's step
    else if (!show && m_prepared && m_prepared->frame == frame)
        return; // prepared already
    // Continue from where the world is when that is at least as close as the best checkpoint.
    if (current > target || current < checkpointStep) {
        if (checkpoint)
            m_world->restoreState(*checkpoint);
        else
            m_world->reset();
    }
    bool cacheGrew = false;
    // A jump that has to simulate many frames reports its progress, so the viewport can say what
    // it is doing instead of showing an old frame as if it were the one asked for.
    const int fromFrame = static_cast<int>(m_world->currentStep() / grid.substeps);
    const bool cold = show && frame - fromFrame > kColdJumpFrames; // a frame prepared ahead is not waited for
    double lastProgressMs = cold ? nowMs() - kProgressIntervalMs : 0.0;
    while (m_world->currentStep() < target) {
        if (cold && nowMs() - lastProgressMs >= kProgressIntervalMs) {
            lastProgressMs = nowMs();
            emit progress(static_cast<int>(m_world->currentStep() / grid.substeps), frame, fromFrame);
        }
        const std::int64_t nextFrameStep = (m_world->currentStep() / grid.substeps + 1) * grid.substeps;
        while (m_world->currentStep() < nextFrameStep)
            m_world->step();
        const int reached = static_cast<int>(m_world->currentStep() / grid.substeps);
        if (m_cache.wants(reached)) {
            m_cache.insert(reached, m_world->saveState());
            cacheGrew = true;
        }
        // Between frames: give way to newer requests instead of finishing stale work.
        if (sceneChangePending()) {
            if (cacheGrew)
                publishCacheStats();
            return;
        }
        std::lock_guard lock(m_mutex);
        if (m_pendingFrame) {
            if (*m_pendingFrame < reached)
                break; // a jump back: drain() restores a checkpoint for it
            // Further ahead (playback, or a scrub forward): keep going toward the newer frame.
            frame = *m_pendingFrame;
            requestedAtMs = m_pendingFrameTime;
            target = grid.frameToStep(frame);
            m_pendingFrame.reset();
            show = true; // asked for now: a frame being prepared becomes the one to show
        }
    }
    if (cacheGrew)
        publishCacheStats();
    if (m_world->currentStep() != target)
        return;
    if (!show) {
        m_prepared = buildFrame(frame);
        m_preparedBackToFront = m_backToFront.load();
        m_preparedFocus = m_focusKeyframe.load();
        return;
    }
    std::shared_ptr<SpriteFrame> sprites = takePrepared(frame);
    if (!sprites)
        sprites = buildFrame(frame);
    emit frameReady(std::move(sprites), nowMs() - requestedAtMs);
}

std::shared_ptr<SpriteFrame> SimulationWorker::takePrepared(int frame)
{
    std::shared_ptr<SpriteFrame> prepared = std::move(m_prepared);
    m_prepared.reset();
    if (prepared && prepared->frame == frame && m_preparedBackToFront == m_backToFront.load() &&
        m_preparedFocus == m_focusKeyframe.load())
        return prepared;
    return nullptr;
}

std::shared_ptr<SpriteFrame> SimulationWorker::buildFrame(int frame)
{
    std::shared_ptr<SpriteFrame> sprites = m_pool.acquire();
    sprites->fill(render::ParticleView::fromBuffer(m_world->particles()), frame, m_backToFront.load());
    if (const std::uint32_t focus = m_focusKeyframe.load()) {
        if (const sim::KeyframeTargets* t = m_world->keyframeTargets(focus)) {
            // At most kMaxFocusLines lines: enough to read the assignment, cheap to draw.
            constexpr std::size_t kMaxFocusLines = 4000;
            const sim::ParticleBuffer& p = m_world->particles();
            const std::size_t n = std::min(t->particles.size(), t->tx.size());
            const std::size_t stride = std::max<std::size_t>(1, n / kMaxFocusLines);
            for (std::size_t k = 0; k < n; k += stride) {
                const std::uint32_t i = t->particles[k];
                if (i >= p.size())
                    continue;
                sprites->focusFrom.emplace_back(p.x()[i], p.y()[i]);
                sprites->focusTo.emplace_back(t->tx[k], t->ty[k]);
            }
        }
    }
    for (const sim::KeyframeDef& k : m_world->def().keyframes)
        if (const sim::KeyframeDiagnostics* d = m_world->keyframeDiagnostics(k.id))
            sprites->diagnostics.push_back(*d);
    return sprites;
}

void SimulationWorker::publishCacheStats()
{
    CacheStats stats;
    for (int f : m_cache.frames())
        stats.frames.push_back(f);
    stats.bytes = static_cast<qint64>(m_cache.bytes());
    stats.budget = static_cast<qint64>(m_cache.budget());
    stats.interval = m_cache.interval();
    stats.baseInterval = m_cache.baseInterval();
    emit cacheChanged(stats);
}

} // namespace ks::ui
