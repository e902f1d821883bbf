#include "commands.h"

#include "document/document_error.h"
#include "document/examples.h"
#include "document/quick_scene.h"
#include "document/scene.h"
#include "document/scene_builder.h"
#include "document/scene_reader.h"
#include "document/scene_writer.h"
#include "editor_app.h"
#include "geometry/shape_error.h"
#include "importers/import_error.h"
#include "progress_reporter.h"
#include "render/export_job.h"
#include "render/export_manifest.h"
#include "render/video_encoder.h"
#include "sim/validation_error.h"
#include "sim/world.h"
#include "version.h"

#include <QDir>
#include <QFileInfo>
#include <QGuiApplication>
#include <QProcess>
#include <QThread>
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <optional>

namespace ks::app {

namespace {

void printError(const QString& text)
{
    std::fputs(("keyswarm: " + text + QLatin1Char('\n')).toLocal8Bit().constData(), stderr);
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
        printError(prefix + QString::fromStdString(e.what()));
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

/// The export a Ctrl-C cancels; the handler only does a lock-free atomic store.
std::atomic<render::ExportJob*> g_runningJob{nullptr};
static_assert(std::atomic<render::ExportJob*>::is_always_lock_free);

extern "C" void onInterrupt(int)
{
    if (render::ExportJob* job = g_runningJob.load())
        job->cancel();
    // A second Ctrl-C stops at once (the default action), for a user who will not wait for the
    // frame in flight.
    std::signal(SIGINT, SIG_DFL);
}

/// Installs the Ctrl-C handler for the lifetime of one export.
class InterruptGuard
{
public:
    explicit InterruptGuard(render::ExportJob& job)
    {
        g_runningJob.store(&job);
        std::signal(SIGINT, onInterrupt);
    }
    ~InterruptGuard()
    {
        std::signal(SIGINT, SIG_DFL);
        g_runningJob.store(nullptr);
    }
    InterruptGuard(const InterruptGuard&) = delete;
    InterruptGuard& operator=(const InterruptGuard&) = delete;
};

QString keyframeKind(sim::KeyframeKind kind)
{
    switch (kind) {
    case sim::KeyframeKind::Position:
        return QStringLiteral("position");
    case sim::KeyframeKind::Attribute:
        return QStringLiteral("attribute");
    case sim::KeyframeKind::Density:
        return QStringLiteral("density");
    }
    return QStringLiteral("position");
}

/// The export the command line asks for, over the scene's own export settings.
render::ExportDef exportDef(const doc::Scene& scene, const QString& sceneName, const OutputArgs& out,
                            int threads)
{
    render::ExportDef def;
    def.outputDir = out.outDir;
    def.png = true;
    def.ply = out.ply || scene.exportSettings.ply;
    def.csv = out.csv || scene.exportSettings.csv;
    def.videoPath = out.video;
    if (def.videoPath.isEmpty() && !scene.exportSettings.video.isEmpty())
        def.videoPath = QDir(out.outDir).filePath(scene.exportSettings.video);

    const std::int64_t lastSceneFrame = scene.settings.durationFrames - 1;
    if (out.frames) {
        if (out.frames->last > lastSceneFrame)
            throw UsageError(QStringLiteral("--frames: %1-%2 goes beyond the scene (frames 0-%3)")
                                 .arg(out.frames->first)
                                 .arg(out.frames->last)
                                 .arg(lastSceneFrame)
                                 .toStdString());
        def.firstFrame = out.frames->first;
        def.lastFrame = out.frames->last;
    } else {
        def.firstFrame = scene.exportSettings.firstFrame.value_or(0);
        def.lastFrame = std::min(scene.exportSettings.lastFrame.value_or(lastSceneFrame), lastSceneFrame);
    }

    doc::Settings settings = scene.settings;
    if (out.size) {
        settings.width = out.size->width();
        settings.height = out.size->height();
    }
    def.camera = doc::cameraOf(settings);
    def.render = doc::renderSettingsOf(settings);
    def.render.threads = threads;
    def.fps = settings.fps;

    def.generator = QStringLiteral("Keyswarm ") + versionString();
    def.sceneName = sceneName;
    def.sceneHash = render::ExportManifest::hashScene(doc::SceneWriter::write(scene));
    for (const doc::Keyframe& k : scene.keyframes) {
        render::ManifestKeyframe mk;
        mk.id = QString::number(k.id);
        mk.name = QString::fromStdString(k.name);
        mk.kind = keyframeKind(k.kind);
        mk.activationFrame = static_cast<std::int64_t>(std::llround(k.activation));
        mk.arrivalFrame = static_cast<std::int64_t>(std::llround(k.arrival));
        def.keyframes.push_back(mk);
    }
    return def;
}

/// The shared tail of render, quick and the headless default: build the engine's scene, export.
int exportScene(const doc::Scene& scene, const sim::SceneDef& simDef, const QString& sceneName,
                const OutputArgs& out)
{
    const int threads = out.threads > 0 ? out.threads : std::max(1, QThread::idealThreadCount());
    const render::ExportDef def = exportDef(scene, sceneName, out, threads);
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
    sim::WorldOptions options;
    options.threads = threads;
    sim::World world(simDef, options);

    render::ExportJob job(def);
    ProgressReporter progress(QStringLiteral("render"));
    job.setProgressCallback(
        [&progress](const render::ExportProgress& p) { progress.update(p.done, p.total, p.etaSeconds); });
    render::ExportResult result;
    {
        const InterruptGuard guard(job);
        result = job.run(world);
    }
    const QString manifest = QDir(def.outputDir).filePath(QStringLiteral("manifest.json"));
    if (result.ok) {
        progress.finish(
            QStringLiteral("%1 frames written to %2").arg(result.framesWritten).arg(def.outputDir));
        return kExitOk;
    }
    if (result.cancelled) {
        progress.finish(QStringLiteral("interrupted after %1 whole frames").arg(result.framesWritten));
        printError(QStringLiteral("interrupted: frames %1-%2 are complete; %3 says where it stopped")
                       .arg(def.firstFrame)
                       .arg(def.firstFrame + result.framesWritten - 1)
                       .arg(manifest));
        return kExitInterrupted;
    }
    progress.finish(QStringLiteral("failed after %1 frames").arg(result.framesWritten));
    printError(result.error);
    return kExitFailure;
}

int runValidate(const ValidateArgs& args)
{
    return guarded(args.file, [&] {
        const QString path = existingFile(QStringLiteral("validate"), args.file);
        const doc::Scene scene = doc::SceneReader::readFile(path);
        // Building the engine's scene imports every asset and runs the engine's own checks.
        doc::toSceneDef(scene, QFileInfo(path).absoluteDir());
        printOut(args.file + QStringLiteral(": ok"));
        return kExitOk;
    });
}

int runRender(const RenderArgs& args)
{
    return guarded(args.file, [&] {
        const QString path = existingFile(QStringLiteral("render"), args.file);
        const doc::Scene scene = doc::SceneReader::readFile(path);
        return exportScene(scene, doc::toSceneDef(scene, QFileInfo(path).absoluteDir()),
                           QFileInfo(path).fileName(), args.output);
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
        if (args.particles)
            target.particles = *args.particles;
        return kExitOk;
    });
    if (code != kExitOk)
        return code;
    where = !args.svg.isEmpty() ? args.svg : !args.image.isEmpty() ? args.image : QStringLiteral("--text");
    return guarded(where, [&] {
        const doc::Scene scene = doc::quickScene(target);
        // Imported first, so a target that cannot be formed is reported before anything is saved.
        // quickScene stores absolute asset paths, so the base folder does not matter.
        const sim::SceneDef simDef = doc::toSceneDef(scene, QDir::current());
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
                           out);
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
    QGuiApplication app(argc, argv);
    QGuiApplication::setApplicationName(QStringLiteral("keyswarm"));
    switch (commandLine.command) {
    case Command::Validate:
        return runValidate(commandLine.validate);
    case Command::Render:
        return runRender(commandLine.render);
    case Command::Quick:
        return runQuick(commandLine.quick);
    case Command::Editor:
    case Command::Help:
    case Command::Version:
        break;
    }
    return kExitFailure;
}

} // namespace ks::app
