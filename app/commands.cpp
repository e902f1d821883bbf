#include "commands.h"

#include "audio/audio_decoder.h"
#include "audio/audio_error.h"
#include "base/interrupt.h"
#include "document/document_error.h"
#include "document/examples.h"
#include "document/export_request.h"
#include "document/fields/common_fields.h"
#include "document/fields/settings_fields.h"
#include "document/quick_scene.h"
#include "document/run_stats.h"
#include "document/scene.h"
#include "document/scene_builder.h"
#include "document/scene_enums.h"
#include "document/scene_reader.h"
#include "document/scene_writer.h"
#include "document/sprite_asset.h"
#include "editor_app.h"
#include "farm_command.h"
#include "geometry/shape_error.h"
#include "importers/import_error.h"
#include "progress_reporter.h"
#include "quiet_stderr.h"
#include "render/cache_entry.h"
#include "render/camera_path.h"
#include "render/export_job.h"
#include "render/export_manifest.h"
#include "render/farm_plan.h"
#include "render/ply_reader.h"
#include "render/ply_writer.h"
#include "render/vdb_writer.h"
#include "render/video_encoder.h"
#include "sim/validation_error.h"
#include "sim/work_estimate.h"
#include "sim/world.h"
#include "version.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QGuiApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryFile>
#include <QThread>
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <map>
#include <optional>
#include <unistd.h>

namespace ks::app {

namespace {

/// A cache's manifest.json: far above what 1M frames take (~200 bytes each).
constexpr qint64 kMaxManifestBytes = 1LL << 30;
/// A cache PLY: the largest vertex count with its header.
constexpr qint64 kMaxPlyBytes =
    static_cast<qint64>(render::PlyReader::kMaxVertices) * render::PlyWriter::kVertexBytes + 4096;

/// `text` with every control character spelled as an escape (a key may hold a NUL or a newline), so
/// an error is always exactly one line and never cut short.
QString oneLine(const QString& text)
{
    QString line;
    line.reserve(text.size());
    for (const QChar c : text) {
        if (c == QLatin1Char('\n'))
            line += QLatin1String("\\n");
        else if (c == QLatin1Char('\r'))
            line += QLatin1String("\\r");
        else if (c == QLatin1Char('\t'))
            line += QLatin1String("\\t");
        else if (c.unicode() < 0x20 || c.unicode() == 0x7f || c.category() == QChar::Separator_Line ||
                 c.category() == QChar::Separator_Paragraph)
            line += QStringLiteral("\\u%1").arg(c.unicode(), 4, 16, QLatin1Char('0'));
        else
            line += c;
    }
    return line;
}

void printError(const QString& text)
{
    std::fputs(("keyswarm: " + oneLine(text) + QLatin1Char('\n')).toLocal8Bit().constData(), stderr);
    std::fflush(stderr);
}

void printOut(const QString& text)
{
    std::fputs((text + QLatin1Char('\n')).toLocal8Bit().constData(), stdout);
    std::fflush(stdout);
}

/// Bad input found while preparing a command: one line, exit 2.
struct InputError
{
    QString message;
};

/// Runs `body`, turning every kind of bad-input exception into a one-line message prefixed with
/// `where` (the file), and returns the exit code.
template <typename Body> int guarded(const QString& where, Body&& body)
{
    const QString prefix = where.isEmpty() ? QString() : where + QStringLiteral(": ");
    try {
        return body();
    } catch (const InputError& e) {
        printError(e.message);
    } catch (const UsageError& e) {
        // An option that only the document shows to be wrong (--frames beyond its end).
        printError(prefix + QString::fromStdString(e.what()));
    } catch (const doc::DocumentError& e) {
        // From the QStrings, not what(): a key may hold a NUL, which would end a C string.
        printError(prefix + (e.path().isEmpty() ? e.message() : e.path() + QStringLiteral(": ") + e.message()));
    } catch (const sim::ValidationError& e) {
        printError(prefix + QString::fromStdString(e.what()));
    } catch (const importers::ImportError& e) {
        printError(prefix + QString::fromStdString(e.what()));
    } catch (const geometry::ShapeError& e) {
        printError(prefix + QString::fromStdString(e.what()));
    }
    return kExitBadInput;
}

QString existingFile(const QString& option, const QString& path)
{
    const QFileInfo info(path);
    if (!info.exists())
        throw InputError{QStringLiteral("%1: %2: no such file").arg(option, path)};
    if (!info.isFile() || !info.isReadable())
        throw InputError{QStringLiteral("%1: %2: not a readable file").arg(option, path)};
    return info.absoluteFilePath();
}

/// The export Ctrl-C (SIGINT) or SIGTERM (kill, a farm's scancel or time limit) cancels, and the
/// signal that came; the handler only does lock-free atomic stores.
std::atomic<render::ExportJob*> g_runningJob{nullptr};
std::atomic<int> g_signal{SIGINT};
static_assert(std::atomic<render::ExportJob*>::is_always_lock_free && std::atomic<int>::is_always_lock_free);

/// 128 + the signal, as shells report it: 130 for Ctrl-C, 143 for SIGTERM.
int interruptedExitCode()
{
    return kExitSignalBase + g_signal.load();
}

extern "C" void onInterrupt(int signal)
{
    g_signal.store(signal);
    if (render::ExportJob* job = g_runningJob.load()) {
        job->cancel();
        base::g_interruptRequested.store(true); // stops a pre-roll, a sampling or an assignment too
        // A second one stops at once (the default action), for a user who will not wait for the
        // frame in flight.
        std::signal(signal, SIG_DFL);
        return;
    }
    // Before or after an export (reading, importing, sampling) nothing is half-written: every file
    // goes through QSaveFile, so leaving at once is safe. write(2) and _exit(2) are async-signal-safe.
    static constexpr char kInterrupted[] = "keyswarm: interrupted\n";
    static constexpr char kTerminated[] = "keyswarm: terminated\n";
    const bool term = signal == SIGTERM;
    [[maybe_unused]] const ssize_t written = ::write(QuietStderr::realStderr(), term ? kTerminated : kInterrupted,
                                                     term ? sizeof kTerminated - 1 : sizeof kInterrupted - 1);
    ::_exit(kExitSignalBase + signal);
}

void installInterruptHandlers()
{
    std::signal(SIGINT, onInterrupt);
    std::signal(SIGTERM, onInterrupt);
}

/// Points the Ctrl-C handler at one export for its lifetime.
class InterruptGuard
{
public:
    explicit InterruptGuard(render::ExportJob& job) { g_runningJob.store(&job); }
    ~InterruptGuard()
    {
        g_runningJob.store(nullptr);
        installInterruptHandlers();
    }
    InterruptGuard(const InterruptGuard&) = delete;
    InterruptGuard& operator=(const InterruptGuard&) = delete;
};

ProgressReporter::Style reporterStyle(ProgressStyle style)
{
    switch (style) {
    case ProgressStyle::Json:
        return ProgressReporter::Style::Json;
    case ProgressStyle::None:
        return ProgressReporter::Style::Silent;
    case ProgressStyle::Auto:
        break;
    }
    return ProgressReporter::Style::Human;
}

int threadsOf(const OutputArgs& out)
{
    return out.threads > 0 ? out.threads : std::max(1, QThread::idealThreadCount());
}

/// Refuses an export that cannot run (bad settings, absurd frame, no ffmpeg, no output folder)
/// before anything is simulated or written.
void checkExport(const render::ExportDef& def, const QString& sceneName)
{
    if (const QString problem = def.validate(); !problem.isEmpty())
        throw InputError{problem};
    if (static_cast<std::int64_t>(def.camera.width) * def.camera.height > kMaxFramePixels)
        throw InputError{QStringLiteral("%1: settings: a %2x%3 frame is too large to render (at most %4 "
                                        "megapixels; use --size)")
                             .arg(sceneName)
                             .arg(def.camera.width)
                             .arg(def.camera.height)
                             .arg(kMaxFramePixels / (1024 * 1024))};
    if (!def.videoPath.isEmpty() && render::VideoEncoder::findFfmpeg(def.ffmpeg).isEmpty())
        throw InputError{QStringLiteral("--video: %1: ffmpeg is not installed; it is needed for MP4/GIF "
                                        "previews (the PNG frames do not need it)")
                             .arg(def.videoPath)};
    if (!QDir().mkpath(def.outputDir))
        throw InputError{QStringLiteral("-o: %1: cannot create the folder").arg(def.outputDir)};
    // A folder that exists but takes no files (read-only mount, another user's, immutable) is the
    // same kind of mistake as one that cannot be created: found here, before anything is simulated.
    QTemporaryFile probe(QDir(def.outputDir).filePath(QStringLiteral(".keyswarm-probe-XXXXXX")));
    if (!probe.open())
        throw InputError{QStringLiteral("-o: %1: cannot write into the folder (%2)")
                             .arg(def.outputDir, probe.errorString())};
}

/// `--voxel-size` means something only for VDB output, and must fit the view; said with the option's
/// name (ExportDef::validate would name the document's field).
void checkVolumeOptions(const render::ExportDef& def, const OutputArgs& out)
{
    if (out.voxelSize && !def.vdb)
        throw UsageError("--voxel-size: applies to VDB volumes only (add --vdb)");
    if (out.voxelSize && def.vdb)
        if (const QString problem = render::validateVoxelSize(*out.voxelSize, def.camera, QStringLiteral("--voxel-size"));
            !problem.isEmpty())
            throw UsageError(problem.toStdString());
}

/// Runs one export with frames from `source` and reports progress and the outcome. A failing
/// source sets `*badInput` when its input (a cache file) is at fault: that ends with status 2.
int runJob(const render::ExportDef& def, const OutputArgs& out, const render::ExportJob::FrameSource& source,
           const bool* badInput = nullptr)
{
    render::ExportJob job(def);
    ProgressReporter progress(QStringLiteral("render"), stderr, reporterStyle(out.progress));
    job.setProgressCallback([&progress](const render::ExportProgress& p) {
        progress.frameDone(p.frame, p.done, p.total, p.elapsedSeconds, p.etaSeconds);
    });
    render::ExportResult result;
    {
        const InterruptGuard guard(job);
        result = job.run(source);
    }
    ProgressSummary summary;
    summary.done = result.framesWritten;
    summary.total = def.lastFrame - def.firstFrame + 1;
    // A chunk's manifest is manifest-A-B.json: name the file that was written.
    const QString manifest = QDir(def.outputDir).filePath(def.manifestName);
    if (result.ok) {
        summary.text = QStringLiteral("%1 frames written to %2").arg(result.framesWritten).arg(def.outputDir);
        progress.finish(summary);
        return kExitOk;
    }
    if (result.cancelled) {
        summary.text = QStringLiteral("interrupted after %1 whole frames").arg(result.framesWritten);
        summary.status = QStringLiteral("interrupted");
        summary.exitCode = interruptedExitCode();
        progress.finish(summary);
        printError(QStringLiteral("interrupted: frames %1-%2 are complete; %3 says where it stopped")
                       .arg(def.firstFrame)
                       .arg(def.firstFrame + result.framesWritten - 1)
                       .arg(manifest));
        return interruptedExitCode();
    }
    summary.text = QStringLiteral("failed after %1 frames").arg(result.framesWritten);
    summary.status = QStringLiteral("failed");
    summary.exitCode = (badInput && *badInput) || result.inputRefused ? kExitBadInput : kExitFailure;
    progress.finish(summary);
    printError(result.error);
    return summary.exitCode;
}

/// `--stats`: every keyframe's diagnostics from the run, as one JSON document on stdout.
void printStats(const doc::Scene& scene, const QString& sceneName, const render::ExportDef& def,
                const sim::World& world)
{
    const QJsonArray keyframes = doc::keyframeStats(scene, world);
    QJsonObject stats;
    stats["scene"] = sceneName;
    stats[doc::export_fields::firstFrame.info.key] = static_cast<double>(def.firstFrame);
    stats[doc::export_fields::lastFrame.info.key] = static_cast<double>(def.lastFrame);
    stats["keyframes"] = keyframes;
    std::fputs(QJsonDocument(stats).toJson(QJsonDocument::Indented).constData(), stdout);
    std::fflush(stdout);
}

/// The shared tail of render, quick and the headless default: build the engine's scene, export.
int exportScene(const doc::Scene& scene, const sim::SceneDef& simDef, const QString& sceneName,
                const OutputArgs& out, bool stats = false, const QDir& baseDir = QDir())
{
    doc::ExportRequest request;
    request.baseDir = baseDir; // where relative assets (soundtrack, sprite picture) are
    request.outputDir = out.outDir;
    if (out.frames) {
        const std::int64_t lastSceneFrame = scene.settings.durationFrames - 1;
        if (out.frames->last > lastSceneFrame)
            throw UsageError(QStringLiteral("--frames: %1-%2 goes beyond the scene (frames 0-%3)")
                                 .arg(out.frames->first)
                                 .arg(out.frames->last)
                                 .arg(lastSceneFrame)
                                 .toStdString());
        request.firstFrame = out.frames->first;
        request.lastFrame = out.frames->last;
    }
    if (out.size)
        request.size = *out.size;
    // The options add outputs to what the document asks for; they never take one away.
    if (out.ply)
        request.ply = true;
    if (out.csv)
        request.csv = true;
    if (out.exr)
        request.exr = true;
    if (out.vdb)
        request.vdb = true;
    if (out.noPng)
        request.png = false;
    if (out.voxelSize)
        request.voxelSize = *out.voxelSize;
    if (!out.video.isEmpty())
        request.videoPath = out.video;
    request.threads = threadsOf(out);
    request.sceneName = sceneName;
    const render::ExportDef def = doc::exportDefOf(scene, request);
    checkVolumeOptions(def, out);
    checkExport(def, sceneName);

    sim::WorldOptions options;
    options.threads = request.threads;
    sim::World world(simDef, options);
    const sim::TimeGrid grid = world.def().grid;
    const int code =
        runJob(def, out, [&world, grid](std::int64_t frame, render::ParticleView& view, QString*) {
            world.advanceTo(grid.frameToStep(frame));
            view = render::ParticleView::fromBuffer(world.particles());
            return true;
        });
    if (code == kExitOk && stats)
        printStats(scene, sceneName, def, world);
    return code;
}

/// The soundtrack a cache's manifest recorded (issue 28; a relative name is taken against the
/// cache's folder), checked when an .mp4 will carry it: a missing or damaged sound is the cache's
/// input error (status 2), before any frame is drawn.
QString cacheSoundtrack(const render::ExportManifest& cache, const QDir& cacheDir, const QString& video,
                        const QString& manifestPath)
{
    if (cache.audioFile.isEmpty())
        return {};
    const QString file = QFileInfo(cache.audioFile).isAbsolute() ? cache.audioFile : cacheDir.filePath(cache.audioFile);
    if (video.endsWith(QLatin1String(".mp4"), Qt::CaseInsensitive)) {
        try {
            audio::probeAudio(file);
        } catch (const audio::AudioError& e) {
            throw InputError{QStringLiteral("%1: audio.file: %2").arg(manifestPath, QString::fromUtf8(e.what()))};
        }
    }
    return file;
}

/// `render --from-cache DIR`: the frames drawn again from the PLY files and the camera and look
/// that DIR/manifest.json recorded, without the document or the simulation.
int renderFromCache(const RenderArgs& args)
{
    const OutputArgs& out = args.output;
    const QDir cacheDir(args.fromCache);
    const QString manifestPath = cacheDir.filePath(QStringLiteral("manifest.json"));
    if (!QFileInfo(args.fromCache).isDir())
        throw InputError{QStringLiteral("--from-cache: %1: no such folder").arg(args.fromCache)};
    QString reason;
    // The manifest and every PLY are entries of the cache: regular files inside its folder, never a
    // FIFO (which would block for ever) or a link that leads out.
    const std::optional<QByteArray> manifestBytes =
        render::CacheEntry::read(args.fromCache, QStringLiteral("manifest.json"), kMaxManifestBytes, &reason);
    if (!manifestBytes)
        throw InputError{QStringLiteral("%1: cannot read: %2 (is %3 an export folder written with --ply?)")
                             .arg(manifestPath, reason, args.fromCache)};
    QJsonParseError parseError;
    const QJsonDocument json = QJsonDocument::fromJson(*manifestBytes, &parseError);
    if (json.isNull())
        throw InputError{QStringLiteral("%1: not a JSON object (%2 at byte %3)")
                             .arg(manifestPath, parseError.errorString())
                             .arg(parseError.offset)};
    if (!json.isObject())
        throw InputError{QStringLiteral("%1: not a JSON object but an array (an export manifest is one "
                                        "object with \"format\": \"keyswarm-export\")")
                             .arg(manifestPath)};
    QString error;
    const std::optional<render::ExportManifest> cache =
        render::ExportManifest::fromJson(json.object(), &error);
    if (!cache)
        throw InputError{QStringLiteral("%1: %2").arg(manifestPath, error)};
    if (!cache->camera || !cache->look)
        throw InputError{QStringLiteral("%1: records no camera and render settings (written by an older "
                                        "Keyswarm); render the document again with --ply")
                             .arg(manifestPath)};
    std::map<std::int64_t, render::ManifestFrame> frames;
    for (const render::ManifestFrame& f : cache->frames)
        if (!f.ply.isEmpty())
            frames[f.frame] = f;
    if (frames.empty())
        throw InputError{QStringLiteral("%1: lists no PLY files (render the document with --ply to make a "
                                        "cache)")
                             .arg(manifestPath)};
    const std::int64_t first = out.frames ? out.frames->first : frames.begin()->first;
    const std::int64_t last = out.frames ? out.frames->last : frames.rbegin()->first;
    // Every file is checked before anything is drawn (present, and as long as its header and the
    // manifest's particle count say), so a broken cache fails at once, not after hours.
    for (std::int64_t f = first; f <= last; ++f) {
        const auto it = frames.find(f);
        if (it == frames.end())
            throw InputError{QStringLiteral("%1: frame %2 is not in the cache (it has frames %3-%4%5)")
                                 .arg(manifestPath)
                                 .arg(f)
                                 .arg(frames.begin()->first)
                                 .arg(frames.rbegin()->first)
                                 .arg(cache->complete ? QString()
                                                      : QStringLiteral(", written by an export "
                                                                       "that stopped early"))};
        const std::optional<render::CacheEntry> entry =
            render::CacheEntry::check(args.fromCache, it->second.ply, &reason);
        if (!entry)
            throw InputError{QStringLiteral("%1: %2 (listed in %3)")
                                 .arg(cacheDir.filePath(it->second.ply), reason, manifestPath)};
        const QString& path = entry->path;
        const qint64 expected =
            render::PlyWriter::header(it->second.particleCount).size() +
            static_cast<qint64>(it->second.particleCount) * render::PlyWriter::kVertexBytes;
        if (entry->size != expected)
            throw InputError{QStringLiteral("%1: %2 bytes, but %3 particles take %4 bytes (truncated, or not "
                                            "the file the manifest lists)")
                                 .arg(path)
                                 .arg(entry->size)
                                 .arg(it->second.particleCount)
                                 .arg(expected)};
    }
    // Canonical paths: "-o link-to-cache" or "-o cache/." must not get past this either.
    const QString outCanonical = QFileInfo(out.outDir).canonicalFilePath();
    if (!outCanonical.isEmpty() && outCanonical == QFileInfo(args.fromCache).canonicalFilePath())
        throw InputError{QStringLiteral("-o: %1 is the cache folder itself; its manifest.json would be "
                                        "overwritten (choose another folder)")
                             .arg(out.outDir)};

    render::ExportDef def;
    def.outputDir = out.outDir;
    def.firstFrame = first;
    def.lastFrame = last;
    def.png = !out.noPng;
    def.ply = out.ply;
    def.csv = out.csv;
    def.exr = out.exr;
    def.vdb = out.vdb;
    // The cache's own voxel size when it wrote volumes, so chunks drawn from it match them.
    def.voxelSize = out.voxelSize.value_or(cache->voxelSize.value_or(0.0));
    def.videoPath = out.video;
    def.camera = *cache->camera;
    // A moving camera: the cache's record of the document's move (motion blur then sees the same
    // camera between frames); a cache without one recorded each frame's view, which become keys
    // (a key's frame is exactly that view).
    if (!cache->cameraMotion.empty() && def.camera.view3d)
        def.cameraMotion = cache->cameraMotion;
    else if (def.camera.view3d) {
        std::vector<render::CameraKey> views;
        for (const auto& [frame, entry] : frames)
            if (entry.view3d)
                views.push_back(render::CameraKey::of(*entry.view3d, frame));
        def.cameraMotion = render::cameraMotionOf(views);
    }
    def.render = *cache->look;
    def.render.threads = threadsOf(out);
    def.fps = cache->fps;
    def.generator = QStringLiteral("Keyswarm ") + versionString();
    def.sceneName = cache->scene;
    def.sceneHash = cache->sceneHash;
    def.keyframes = cache->keyframes;
    // The sound of a render from the document: the same file, offset and gain, so frames A..B
    // start it at the same time.
    def.audioFile = cacheSoundtrack(*cache, cacheDir, out.video, manifestPath);
    def.audioOffsetFrames = cache->audioOffsetFrames;
    def.audioGain = cache->audioGain;
    if (args.chunkManifest) {
        def.manifestName = render::chunkManifestName({first, last});
        def.frameDigits = render::ExportJob::frameDigits(frames.rbegin()->first);
    }
    checkVolumeOptions(def, out);
    checkExport(def, manifestPath);

    bool badCache = false;
    std::optional<render::CachedParticles> current;
    const auto source = [&](std::int64_t frame, render::ParticleView& view, QString* sourceError) {
        const render::ManifestFrame& entry = frames.at(frame);
        const QString path = cacheDir.filePath(entry.ply);
        QString problem;
        const std::optional<QByteArray> bytes = render::CacheEntry::read(
            args.fromCache, entry.ply, kMaxPlyBytes, &problem);
        current = bytes ? render::PlyReader::decode(*bytes, &problem) : std::nullopt;
        if (!current)
            *sourceError = path + QStringLiteral(": ") + problem;
        if (current && current->count() != entry.particleCount) {
            *sourceError = QStringLiteral("%1: holds %2 particles, %3 says %4")
                               .arg(path)
                               .arg(current->count())
                               .arg(manifestPath)
                               .arg(entry.particleCount);
            current.reset();
        }
        if (!current) {
            badCache = true;
            return false;
        }
        view = current->view();
        return true;
    };
    return runJob(def, out, source, &badCache);
}

/// What the importers left out (an SVG's embedded images, area outside its viewBox, ...): one
/// line each on stderr, "note: logo.svg: ...". Notes never change the exit code.
void printNotes(const QStringList& notes)
{
    for (const QString& note : notes)
        std::fputs(("note: " + oneLine(note) + QLatin1Char('\n')).toLocal8Bit().constData(), stderr);
    std::fflush(stderr);
}

int runValidate(const ValidateArgs& args)
{
    return guarded(args.file, [&] {
        const QString path = existingFile(QStringLiteral("validate"), args.file);
        std::string warning;
        QStringList notes;
        {
            const QuietStderr quiet;
            const doc::Scene scene = doc::SceneReader::readFile(path);
            // Building the engine's scene imports every asset and runs the engine's own checks.
            warning = sim::workWarning(
                sim::estimateWork(doc::toSceneDef(scene, QFileInfo(path).absoluteDir(), &notes)));
            doc::loadSpriteImage(scene.settings, QFileInfo(path).absoluteDir()); // the look's picture too
        }
        printNotes(notes);
        // Valid but costly (issue 29): one line on stderr, still exit 0.
        if (!warning.empty())
            printError(QStringLiteral("warning: %1: %2").arg(args.file, QString::fromStdString(warning)));
        printOut(args.file + QStringLiteral(": ok"));
        return kExitOk;
    });
}

int runRender(const RenderArgs& args)
{
    if (!args.fromCache.isEmpty())
        return guarded(QString(), [&] { return renderFromCache(args); });
    return guarded(args.file, [&] {
        const QString path = existingFile(QStringLiteral("render"), args.file);
        std::optional<doc::Scene> scene;
        std::optional<sim::SceneDef> simDef;
        QStringList notes;
        {
            const QuietStderr quiet;
            scene = doc::SceneReader::readFile(path);
            simDef = doc::toSceneDef(*scene, QFileInfo(path).absoluteDir(), &notes);
        }
        printNotes(notes);
        return exportScene(*scene, *simDef, QFileInfo(path).fileName(), args.output, args.stats,
                           QFileInfo(path).absoluteDir());
    });
}

int runQuick(const QuickArgs& args)
{
    doc::QuickTarget target;
    QString where;
    int code = guarded(QString(), [&] {
        target.text = args.text;
        if (!args.font.isEmpty()) {
            const QString lower = args.font.toLower();
            if (lower.endsWith(QLatin1String(".ttf")) || lower.endsWith(QLatin1String(".otf")) ||
                lower.endsWith(QLatin1String(".ttc")))
                target.fontFile = existingFile(QStringLiteral("--font"), args.font);
            else
                target.fontFamily = args.font;
        }
        if (!args.svg.isEmpty())
            target.svgFile = existingFile(QStringLiteral("--svg"), args.svg);
        if (!args.image.isEmpty())
            target.imageFile = existingFile(QStringLiteral("--image"), args.image);
        if (!args.mesh.isEmpty())
            target.meshFile = existingFile(QStringLiteral("--mesh"), args.mesh);
        if (args.fill == QLatin1String("volume"))
            target.meshFill = geometry::MeshFill::Volume;
        if (args.depth) {
            target.depth = *args.depth;
            if (args.fill == QLatin1String("surface"))
                target.extrusionFill = geometry::MeshFill::Surface;
        }
        if (args.particles)
            target.particles = *args.particles;
        return kExitOk;
    });
    if (code != kExitOk)
        return code;
    where = !args.svg.isEmpty() ? args.svg : !args.image.isEmpty() ? args.image : !args.mesh.isEmpty() ? args.mesh
                                                                                          : QStringLiteral("--text");
    return guarded(where, [&] {
        std::optional<doc::Scene> built;
        std::optional<sim::SceneDef> builtDef;
        QStringList notes;
        try {
            const QuietStderr quiet;
            built = doc::quickScene(target);
            // Imported first, so a target that cannot be formed is reported before anything is
            // saved. quickScene stores absolute asset paths, so the base folder does not matter.
            builtDef = doc::toSceneDef(*built, QDir::current(), &notes);
        } catch (const doc::DocumentError& e) {
            // The target is quick's one shape: its JSON path means nothing without a document,
            // and the file is already named once in front (`where`), not a second time.
            if (!e.path().startsWith(QLatin1String("shapes[0]")))
                throw;
            QString message = e.message();
            for (const QString& name : {where, QFileInfo(where).absoluteFilePath()})
                if (message.startsWith(name + QStringLiteral(": "))) {
                    message = message.mid(name.size() + 2);
                    break;
                }
            throw InputError{where + QStringLiteral(": ") + message};
        }
        printNotes(notes);
        const doc::Scene& scene = *built;
        const sim::SceneDef& simDef = *builtDef;
        if (!args.save.isEmpty()) {
            doc::SceneWriter::writeFile(scene, args.save);
            std::fputs(
                QStringLiteral("quick: saved the scene to %1\n").arg(args.save).toLocal8Bit().constData(),
                stderr);
        }
        return exportScene(scene, simDef, QStringLiteral("quick"), args.output);
    });
}

/// `keyswarm` alone without an editor or a display: the default scene rendered to ./out/.
int runDefaultHeadless(const QString& why)
{
    std::fputs(QStringLiteral("keyswarm: %1; rendering the default scene (howdy) to ./out/ instead\n")
                   .arg(why)
                   .toLocal8Bit()
                   .constData(),
               stderr);
    return guarded(QStringLiteral("howdy"), [&] {
        const doc::Scene scene = doc::exampleScene(QStringLiteral("howdy"));
        OutputArgs out;
        out.outDir = QStringLiteral("out");
        return exportScene(scene, doc::toSceneDef(scene, doc::exampleDir()), QStringLiteral("howdy.keyswarm"),
                           out, false, doc::exampleDir().path());
    });
}

} // namespace

namespace {

/// Why the editor cannot start here, or empty when it can.
QString editorUnavailableReason()
{
    const QByteArray platform = qgetenv("QT_QPA_PLATFORM");
    if (platform.startsWith("offscreen") || platform.startsWith("minimal"))
        return QStringLiteral("QT_QPA_PLATFORM=%1 shows no window").arg(QString::fromLocal8Bit(platform));
    if (platform.isEmpty() && qEnvironmentVariableIsEmpty("DISPLAY") &&
        qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY"))
        return QStringLiteral("there is no display (DISPLAY and WAYLAND_DISPLAY are unset)");
    // A display that is named but unreachable makes Qt abort while creating the application, which
    // cannot be caught in this process: a child tries it first.
    QProcess probe;
    probe.setStandardOutputFile(QProcess::nullDevice());
    probe.setStandardErrorFile(QProcess::nullDevice());
    probe.start(QStringLiteral("/proc/self/exe"), {QString::fromLatin1(kProbeDisplayArgument)});
    if (!probe.waitForFinished(30000) || probe.exitStatus() != QProcess::NormalExit ||
        probe.exitCode() != 0) {
        probe.kill();
        probe.waitForFinished(1000);
        return QStringLiteral("the display cannot be opened (%1)")
            .arg(QString::fromLocal8Bit(platform.isEmpty() ? qgetenv("DISPLAY") : platform));
    }
    return {};
}

int runEditorCommand(const CommandLine& commandLine, int& argc, char** argv)
{
    const QString file = commandLine.editorFile;
    if (!file.isEmpty() && !QFileInfo(file).isFile()) {
        printError(QStringLiteral("%1: no such file").arg(file));
        return kExitBadInput;
    }
    const QString why = editorUnavailableReason();
    if (why.isEmpty())
        return ui::runEditor(argc, argv, file.isEmpty() ? QString() : QFileInfo(file).absoluteFilePath());
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QGuiApplication app(argc, argv);
    QGuiApplication::setApplicationName(QStringLiteral("keyswarm"));
    if (!file.isEmpty()) {
        printError(
            QStringLiteral("%1: cannot open the editor: %2; use 'keyswarm render %1 -o DIR' to render it")
                .arg(file, why));
        return kExitFailure;
    }
    return runDefaultHeadless(why);
}

} // namespace

int run(const CommandLine& commandLine, int& argc, char** argv)
{
    if (commandLine.command == Command::Editor)
        return runEditorCommand(commandLine, argc, argv);
    // From the first moment: an import or a validation can take a while, and Ctrl-C must end it.
    installInterruptHandlers();
    QGuiApplication app(argc, argv);
    QGuiApplication::setApplicationName(QStringLiteral("keyswarm"));
    switch (commandLine.command) {
    case Command::Validate:
        return runValidate(commandLine.validate);
    case Command::Render:
        return runRender(commandLine.render);
    case Command::Quick:
        return runQuick(commandLine.quick);
    case Command::Farm:
        return runFarm(commandLine.farm);
    case Command::Editor:
    case Command::Help:
    case Command::Version:
        break;
    }
    return kExitFailure;
}

} // namespace ks::app
