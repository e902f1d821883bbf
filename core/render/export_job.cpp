#include "render/export_job.h"

#include "base/interrupt.h"

#include "render/atomic_file.h"
#include "render/csv_writer.h"
#include "render/exr_passes.h"
#include "render/exr_writer.h"
#include "render/look_renderer.h"
#include "render/ply_writer.h"
#include "render/vdb_writer.h"
#include "render/video_encoder.h"
#include "sim/world.h"

#include <QDir>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <new>
#include <mutex>
#include <optional>
#include <thread>

namespace ks::render {

namespace {

/// Longest frame range one export accepts: beyond it the manifest alone would be absurd.
constexpr std::int64_t kMaxFrames = 1'000'000;
/// Frames rendered ahead of the writer: enough to keep both threads busy, bounded in memory.
constexpr std::size_t kQueueDepth = 2;
/// The in-progress manifest is rewritten at most this often (it grows with the frame list).
constexpr double kManifestIntervalSeconds = 1.0;

/// A frame's particles, copied so the simulation can move on while the writer encodes them.
struct ParticleCopy
{
    std::vector<float> x, y, z, r, g, b, a, size, vx, vy, vz;
    std::vector<std::uint32_t> id;
    std::size_t count = 0;

    explicit ParticleCopy(const ParticleView& v) : count(v.count)
    {
        auto take = [n = v.count](std::vector<float>& out, const float* in) {
            if (in)
                out.assign(in, in + n);
        };
        take(x, v.x);
        take(y, v.y);
        take(z, v.z);
        take(r, v.r);
        take(g, v.g);
        take(b, v.b);
        take(a, v.a);
        take(size, v.size);
        take(vx, v.vx);
        take(vy, v.vy);
        take(vz, v.vz);
        if (v.id)
            id.assign(v.id, v.id + v.count);
    }

    ParticleView view() const
    {
        auto ptr = [this](const std::vector<float>& a) { return a.empty() && count ? nullptr : a.data(); };
        ParticleView v;
        v.x = ptr(x);
        v.y = ptr(y);
        v.z = ptr(z);
        v.r = ptr(r);
        v.g = ptr(g);
        v.b = ptr(b);
        v.a = ptr(a);
        v.size = ptr(size);
        v.vx = ptr(vx);
        v.vy = ptr(vy);
        v.vz = ptr(vz);
        v.id = id.empty() ? nullptr : id.data();
        v.count = count;
        return v;
    }
};

struct FrameWork
{
    std::int64_t frame = 0;
    QImage image;
    std::vector<float> linear; // premultiplied linear RGBA for the EXR, when one is written
    ExrPasses passes;          // the EXR's depth, motion and emission
    std::optional<ParticleCopy> particles;
    std::uint64_t particleCount = 0;
};

/// The hand-off between the producing thread and the writer: a bounded FIFO.
class WorkQueue
{
public:
    void push(FrameWork work)
    {
        std::unique_lock lock(m_mutex);
        m_notFull.wait(lock, [this] { return m_items.size() < kQueueDepth; });
        m_items.push_back(std::move(work));
        m_notEmpty.notify_one();
    }
    bool pop(FrameWork& out)
    {
        std::unique_lock lock(m_mutex);
        m_notEmpty.wait(lock, [this] { return !m_items.empty() || m_closed; });
        if (m_items.empty())
            return false;
        out = std::move(m_items.front());
        m_items.pop_front();
        m_notFull.notify_one();
        return true;
    }
    void close()
    {
        std::lock_guard lock(m_mutex);
        m_closed = true;
        m_notEmpty.notify_all();
    }

private:
    std::mutex m_mutex;
    std::condition_variable m_notFull, m_notEmpty;
    std::deque<FrameWork> m_items;
    bool m_closed = false;
};

double secondsSince(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

} // namespace

QString ExportDef::validate() const
{
    if (outputDir.isEmpty())
        return QStringLiteral("export.outputDir: must not be empty");
    if (lastFrame < firstFrame)
        return QStringLiteral("export.frames: last frame %1 is before first frame %2").arg(lastFrame).arg(firstFrame);
    if (firstFrame < 0)
        return QStringLiteral("export.frames: first frame %1 is negative").arg(firstFrame);
    if (lastFrame - firstFrame + 1 > kMaxFrames)
        return QStringLiteral("export.frames: %1 frames is more than the limit of %2")
            .arg(lastFrame - firstFrame + 1).arg(kMaxFrames);
    if (!png && !ply && !csv && !exr && !vdb && videoPath.isEmpty())
        return QStringLiteral("export: nothing to write (no PNG, EXR, VDB, PLY, CSV or video selected)");
    if (fps < 1 || fps > 1000)
        return QStringLiteral("export.fps: %1 is outside 1..1000").arg(fps);
    if (QString problem = camera.validate(); !problem.isEmpty())
        return problem;
    if (!cameraMotion.empty()) {
        if (!camera.view3d)
            return QStringLiteral("camera motion: a moving camera needs a 3D camera");
        for (std::int64_t f = firstFrame; f <= lastFrame; ++f)
            if (QString problem = cameraAt(f).validate(); !problem.isEmpty())
                return QStringLiteral("frame %1: %2").arg(f).arg(problem);
    }
    if (!(voxelSize >= 0.0))
        return QStringLiteral("export.voxelSize: must be positive (or 0 for one pixel), got %1").arg(voxelSize);
    if (vdb)
        if (QString problem = validateVoxelSize(effectiveVoxelSize(), camera, QStringLiteral("export.voxelSize"));
            !problem.isEmpty())
            return problem;
    return render.validate();
}

Camera ExportDef::cameraAt(std::int64_t frame) const
{
    return cameraAtTime(static_cast<double>(frame));
}

Camera ExportDef::cameraAtTime(double frame) const
{
    Camera c = camera;
    if (c.view3d && !cameraMotion.empty())
        c.view3d = cameraMotion.at(*c.view3d, frame);
    return c;
}

RenderSettings ExportDef::renderAt(std::int64_t frame) const
{
    RenderSettings r = render;
    const double t = static_cast<double>(frame);
    r.sprite.time = fps > 0 ? t / fps : 0.0; // what the sprite's spin turns by
    if (exposureCurve)
        r.exposure = static_cast<float>(std::max(exposureCurve->evaluate1(t), 0.0));
    if (sizeMultiplierCurve)
        r.sizeMultiplier = static_cast<float>(std::max(sizeMultiplierCurve->evaluate1(t), 0.0));
    return r;
}

double ExportDef::effectiveVoxelSize() const
{
    return voxelSize > 0.0 ? voxelSize : defaultVoxelSize(camera);
}

ExportJob::ExportJob(ExportDef def) : m_def(std::move(def)) {}

QString ExportJob::fileName(std::int64_t frame, const char* ext) const
{
    const int digits = m_def.frameDigits > 0 ? m_def.frameDigits : frameDigits(m_def.lastFrame);
    return QStringLiteral("%1%2.%3").arg(m_def.filePrefix).arg(frame, digits, 10, QLatin1Char('0')).arg(QLatin1String(ext));
}

int ExportJob::frameDigits(std::int64_t lastFrame)
{
    return std::max(4, static_cast<int>(QString::number(lastFrame).size()));
}

ExportResult ExportJob::run(sim::World& world)
{
    const sim::TimeGrid grid = world.def().grid;
    return run([this, &world, grid](std::int64_t frame, ParticleView& view, QString*) {
        // Step by step, so that cancel() stops a long pre-roll (frame 200 of a range 200-202 is
        // 200 frames of steps) between two steps, not after it.
        const std::int64_t target = grid.frameToStep(frame);
        if (target < world.currentStep())
            world.reset();
        while (world.currentStep() < target) {
            if (isCancelled())
                return false;
            world.step();
        }
        view = ParticleView::fromBuffer(world.particles());
        return true;
    });
}

ExportResult ExportJob::run(const FrameSource& source)
{
    const auto start = std::chrono::steady_clock::now();
    ExportResult result;
    if (QString problem = m_def.validate(); !problem.isEmpty()) {
        result.error = problem;
        return result;
    }
    const QDir dir(m_def.outputDir);
    if (!QDir().mkpath(m_def.outputDir)) {
        result.error = QStringLiteral("cannot create output folder '%1'").arg(QDir::toNativeSeparators(m_def.outputDir));
        return result;
    }

    ExportManifest manifest;
    manifest.generator = m_def.generator;
    manifest.scene = m_def.sceneName;
    manifest.sceneHash = m_def.sceneHash;
    manifest.fps = m_def.fps;
    manifest.width = m_def.camera.width;
    manifest.height = m_def.camera.height;
    manifest.firstFrame = m_def.firstFrame;
    manifest.lastFrame = m_def.lastFrame;
    manifest.keyframes = m_def.keyframes;
    manifest.camera = m_def.camera;
    manifest.look = m_def.render;
    manifest.look->threads = 0; // how many threads drew a frame does not change it
    manifest.cameraMotion = m_def.cameraMotion;
    // The soundtrack, video or not: a render from this folder's PLY cache muxes it (issue 28).
    manifest.audioFile = m_def.audioFile;
    manifest.audioOffsetFrames = m_def.audioOffsetFrames;
    manifest.audioGain = m_def.audioGain;
    if (m_def.vdb)
        manifest.voxelSize = m_def.effectiveVoxelSize();
    manifest.stoppedAtFrame = m_def.firstFrame;
    manifest.stopReason = QStringLiteral("in progress");
    const QString manifestPath = dir.filePath(m_def.manifestName);
    if (m_def.writeManifest && !manifest.write(manifestPath, &result.error))
        return result;

    // State shared with the writer thread, under `mutex` unless atomic.
    std::mutex mutex;
    std::atomic<bool> writerFailed{false};
    QString writerError;
    std::atomic<std::int64_t> done{0};
    // Frames the writer finished, with the time they landed, until the job thread reports them.
    std::vector<std::pair<std::int64_t, double>> written;
    bool allProduced = false;
    bool videoFinished = false;
    WorkQueue queue;

    std::thread writer([&] {
        const bool wantVideo = !m_def.videoPath.isEmpty();
        VideoEncoder video;
        auto fail = [&](const QString& message) {
            std::lock_guard lock(mutex);
            if (!writerFailed.load()) {
                writerError = message;
                writerFailed.store(true);
            }
        };
        if (wantVideo) {
            VideoDef vdef;
            vdef.path = m_def.videoPath;
            vdef.width = m_def.camera.width;
            vdef.height = m_def.camera.height;
            vdef.fps = m_def.fps;
            vdef.ffmpeg = m_def.ffmpeg;
            vdef.audioPath = m_def.audioFile;
            vdef.audioStart = static_cast<double>(m_def.firstFrame - m_def.audioOffsetFrames) / m_def.fps;
            vdef.audioGain = m_def.audioGain;
            vdef.frames = m_def.lastFrame - m_def.firstFrame + 1;
            QString error;
            if (!video.start(vdef, &error))
                fail(error);
        }
        auto lastManifest = std::chrono::steady_clock::now();
        FrameWork work;
        while (queue.pop(work)) {
            if (writerFailed.load())
                continue; // drain so the producer never blocks
            ManifestFrame entry;
            entry.frame = work.frame;
            if (!m_def.cameraMotion.empty())
                entry.view3d = m_def.cameraAt(work.frame).view3d;
            entry.particleCount = work.particleCount;
            QString error;
            bool ok = true;
            if (ok && m_def.png) {
                entry.png = fileName(work.frame, "png");
                ok = writePng(work.image, dir.filePath(entry.png), &error, m_def.pngCompression);
            }
            if (ok && m_def.ply) {
                entry.ply = fileName(work.frame, "ply");
                ok = PlyWriter::write(work.particles->view(), dir.filePath(entry.ply), &error);
            }
            if (ok && m_def.csv) {
                entry.csv = fileName(work.frame, "csv");
                ok = CsvWriter::write(work.particles->view(), dir.filePath(entry.csv), &error);
            }
            if (ok && m_def.exr) {
                entry.exr = fileName(work.frame, "exr");
                ok = writeExr(work.linear.data(), m_def.camera.width, m_def.camera.height, dir.filePath(entry.exr),
                              &error, &work.passes);
            }
            if (ok && m_def.vdb) {
                entry.vdb = fileName(work.frame, "vdb");
                ok = writeVdb(work.particles->view(), m_def.renderAt(work.frame), m_def.camera, m_def.effectiveVoxelSize(),
                              dir.filePath(entry.vdb), &error);
            }
            if (ok && wantVideo)
                ok = video.addFrame(work.image, &error);
            if (!ok) {
                fail(error);
                continue;
            }
            ExportManifest snapshot;
            {
                std::lock_guard lock(mutex);
                manifest.frames.push_back(entry);
                manifest.particleCount = entry.particleCount;
                manifest.stoppedAtFrame = work.frame + 1;
                written.emplace_back(work.frame, secondsSince(start));
                if (m_def.writeManifest && secondsSince(lastManifest) > kManifestIntervalSeconds)
                    snapshot = manifest;
            }
            done.fetch_add(1);
            if (!snapshot.frames.empty()) {
                lastManifest = std::chrono::steady_clock::now();
                if (!snapshot.write(manifestPath, &error))
                    fail(error);
            }
        }
        if (wantVideo) {
            bool finishIt;
            {
                std::lock_guard lock(mutex);
                finishIt = allProduced && !writerFailed.load();
            }
            QString error;
            if (finishIt && video.finish(&error)) {
                std::lock_guard lock(mutex);
                videoFinished = true;
            } else {
                video.cancel();
                if (finishIt)
                    fail(error);
            }
        }
    });

    LookRenderer renderer;
    const bool needImage = m_def.png || m_def.exr || !m_def.videoPath.isEmpty();
    const bool needParticles = m_def.ply || m_def.csv || m_def.vdb;
    const std::int64_t total = m_def.lastFrame - m_def.firstFrame + 1;
    // Progress is reported once per frame on disk, in order, on this thread: `done` counts whole
    // frames (the first report says 1, not 0), and the ETA extrapolates from their pace.
    std::int64_t reported = 0;
    auto reportWritten = [&] {
        std::vector<std::pair<std::int64_t, double>> landed;
        {
            std::lock_guard lock(mutex);
            landed.swap(written);
        }
        if (!m_progress)
            return;
        for (const auto& [writtenFrame, seconds] : landed) {
            ++reported;
            ExportProgress progress;
            progress.frame = writtenFrame;
            progress.done = reported;
            progress.total = total;
            progress.elapsedSeconds = seconds;
            progress.etaSeconds = seconds / static_cast<double>(reported) * static_cast<double>(total - reported);
            m_progress(progress);
        }
    };
    QString producerError;
    bool inputRefused = false;
    std::int64_t frame = m_def.firstFrame;
    // Nothing may escape this loop while the writer runs (a joinable std::thread must be joined):
    // an exception from the frame source becomes the export's error.
    auto produce = [&](std::int64_t f, ParticleView& view) {
        try {
            return source(f, view, &producerError);
        } catch (const base::Interrupted&) {
            cancel(); // the stage stopped for the process's interrupt: nothing of it is written
            return false;
        } catch (const std::exception& e) {
            producerError = QStringLiteral("frame %1: %2").arg(f).arg(QString::fromUtf8(e.what()));
        } catch (...) {
            producerError = QStringLiteral("frame %1: unknown failure").arg(f);
        }
        return false;
    };
    for (; frame <= m_def.lastFrame; ++frame) {
        if (isCancelled() || writerFailed.load())
            break;
        ParticleView view;
        const bool produced = produce(frame, view);
        // A cancel that came while the frame was simulated (a pre-roll, a keyframe's sampling or
        // assignment) stops here: the frame is neither drawn nor written.
        if (isCancelled())
            break;
        if (!produced) {
            if (producerError.isEmpty())
                producerError = QStringLiteral("frame %1: no particles").arg(frame);
            break;
        }
        if (!view.complete()) {
            producerError = QStringLiteral("frame %1: particle arrays are incomplete").arg(frame);
            break;
        }
        // Checked here, before the frame is drawn: an export refused for its input ends with
        // every file of the frames before it and none of this one.
        if (m_def.vdb) {
            if (QString problem = checkVolumeWork(view, m_def.render, m_def.camera, m_def.effectiveVoxelSize());
                !problem.isEmpty()) {
                producerError = QStringLiteral("frame %1: %2").arg(frame).arg(problem);
                inputRefused = true;
                break;
            }
        }
        FrameWork work;
        work.frame = frame;
        work.particleCount = view.count;
        if (needImage) {
            work.image = renderer.render(m_def, view, frame, &producerError);
            if (work.image.isNull())
                break;
            if (m_def.exr) {
                try {
                    work.linear = renderer.splat().linearFrame();
                    // The passes of the frame's own particles (not the motion blur's samples).
                    const Camera frameCamera = m_def.cameraAt(frame);
                    const Camera nextCamera = m_def.cameraAtTime(static_cast<double>(frame) + 1.0);
                    work.passes = ExrPasses::compute(view, frameCamera, nextCamera, m_def.render, m_def.fps,
                                                     renderer.splat().accumulation());
                } catch (const std::bad_alloc&) {
                    producerError = QStringLiteral("frame %1: out of memory for the EXR pixels").arg(frame);
                    break;
                }
            }
        }
        if (needParticles) {
            try {
                work.particles.emplace(view);
            } catch (const std::bad_alloc&) {
                producerError = QStringLiteral("frame %1: out of memory copying %2 particles").arg(frame).arg(view.count);
                break;
            }
        }
        queue.push(std::move(work));
        reportWritten();
    }
    {
        std::lock_guard lock(mutex);
        allProduced = frame > m_def.lastFrame;
    }
    queue.close();
    writer.join();
    reportWritten();

    result.framesWritten = done.load();
    result.cancelled = isCancelled() && result.framesWritten < total;
    if (!producerError.isEmpty()) {
        result.error = producerError;
        result.inputRefused = inputRefused;
    }
    else if (writerFailed.load())
        result.error = writerError;
    result.ok = result.error.isEmpty() && result.framesWritten == total;
    if (!result.ok && result.error.isEmpty() && result.cancelled)
        result.error = QStringLiteral("cancelled");

    manifest.complete = result.ok;
    if (videoFinished)
        manifest.video = QDir(m_def.outputDir).relativeFilePath(m_def.videoPath);
    if (result.ok) {
        manifest.stoppedAtFrame.reset();
        manifest.stopReason.clear();
    } else {
        manifest.stoppedAtFrame = m_def.firstFrame + result.framesWritten;
        manifest.stopReason = result.cancelled ? QStringLiteral("cancelled") : result.error;
    }
    QString manifestError;
    if (m_def.writeManifest && !manifest.write(manifestPath, &manifestError) && result.ok) {
        result.ok = false;
        result.error = manifestError;
    }
    result.seconds = secondsSince(start);
    return result;
}

} // namespace ks::render
