#include "farm_command.h"

#include "commands.h"
#include "document/document_error.h"
#include "document/export_request.h"
#include "document/scene.h"
#include "document/scene_builder.h"
#include "document/scene_reader.h"
#include "geometry/shape_error.h"
#include "importers/import_error.h"
#include "quiet_stderr.h"
#include "render/atomic_file.h"
#include "render/cache_entry.h"
#include "render/chunk_merge.h"
#include "render/export_manifest.h"
#include "render/farm_plan.h"
#include "sim/validation_error.h"
#include "slurm_scripts.h"
#include "wedge_command.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <cstdio>

namespace ks::app {

namespace {

/// Slurm's default MaxArraySize is 1001: array indices 0..1000.
constexpr std::int64_t kMaxArrayTasks = 1001;
constexpr int kSbatchTimeoutMs = 120000;
/// The cache's manifest.json (as render --from-cache reads it).
constexpr qint64 kMaxManifestBytes = 1LL << 30;

/// A refusal of the command: one line on stderr, and the exit code.
struct FarmError
{
    QString message;
    int exitCode = kExitBadInput;
};

void printLine(std::FILE* stream, const QString& text)
{
    std::fputs((text + QLatin1Char('\n')).toLocal8Bit().constData(), stream);
    std::fflush(stream);
}

/// The document read and checked (assets imported, the engine's own checks), and the export
/// range its render would use.
struct CheckedDocument
{
    QString path; ///< absolute
    std::int64_t first = 0;
    std::int64_t last = 0;
    std::int64_t lastSceneFrame = 0;
};

CheckedDocument checkDocument(const FarmArgs& args)
{
    const QFileInfo info(args.file);
    if (!info.isFile())
        throw FarmError{QStringLiteral("farm slurm: %1: no such file").arg(args.file)};
    CheckedDocument checked;
    checked.path = info.absoluteFilePath();
    const QString prefix = args.file + QStringLiteral(": ");
    try {
        const QuietStderr quiet;
        const doc::Scene scene = doc::SceneReader::readFile(checked.path);
        doc::toSceneDef(scene, info.absoluteDir());
        doc::ExportRequest request;
        request.outputDir = args.dir;
        request.size = args.size;
        request.baseDir = info.absoluteDir(); // relative assets (sprite picture, soundtrack)
        const render::ExportDef def = doc::exportDefOf(scene, request);
        // What the simulation job would refuse, refused here, before anything waits in a queue.
        if (const QString problem = def.validate(); !problem.isEmpty())
            throw FarmError{prefix + problem};
        if (static_cast<std::int64_t>(def.camera.width) * def.camera.height > kMaxFramePixels)
            throw FarmError{prefix +
                            QStringLiteral("settings: a %1x%2 frame is too large to render (at most %3 "
                                           "megapixels; use --size)")
                                .arg(def.camera.width)
                                .arg(def.camera.height)
                                .arg(kMaxFramePixels / (1024 * 1024))};
        checked.first = def.firstFrame;
        checked.last = def.lastFrame;
        checked.lastSceneFrame = scene.settings.durationFrames - 1;
    } catch (const doc::DocumentError& e) {
        throw FarmError{prefix +
                        (e.path().isEmpty() ? e.message() : e.path() + QStringLiteral(": ") + e.message())};
    } catch (const sim::ValidationError& e) {
        throw FarmError{prefix + QString::fromStdString(e.what())};
    } catch (const importers::ImportError& e) {
        throw FarmError{prefix + QString::fromStdString(e.what())};
    } catch (const geometry::ShapeError& e) {
        throw FarmError{prefix + QString::fromStdString(e.what())};
    }
    if (args.frames) {
        if (args.frames->last > checked.lastSceneFrame)
            throw FarmError{QStringLiteral("%1: --frames: %2-%3 goes beyond the scene (frames 0-%4)")
                                .arg(args.file)
                                .arg(args.frames->first)
                                .arg(args.frames->last)
                                .arg(checked.lastSceneFrame)};
        checked.first = args.frames->first;
        checked.last = args.frames->last;
    }
    return checked;
}

/// A job name squeue can show: the document's base name with anything unusual as '_'.
QString jobNameOf(const QString& document)
{
    static const QRegularExpression unusual(QStringLiteral("[^A-Za-z0-9._-]"));
    return QFileInfo(document).completeBaseName().replace(unusual, QStringLiteral("_"));
}

SlurmScriptDef scriptDefOf(const FarmArgs& args)
{
    const CheckedDocument document = checkDocument(args);
    SlurmScriptDef def;
    def.keyswarm = QCoreApplication::applicationFilePath();
    def.document = document.path;
    def.dir = QDir::cleanPath(QFileInfo(args.dir).absoluteFilePath());
    // The folder goes into the #SBATCH --chdir and --output lines, which sbatch reads, not bash: a
    // '#' there ends the path (the logs would land beside the folder, over a file of that name), a
    // quote or '\\' is sbatch's own syntax, '%' a file name pattern, a newline another line.
    if (const QString bad = sbatchUnsafeCharacter(def.dir); !bad.isEmpty())
        throw FarmError{QStringLiteral("-o: %1: Slurm's #SBATCH lines cannot hold a path with %2 (nor spaces, "
                                       "control characters, %, #, quotes or \\); choose another folder")
                            .arg(def.dir, bad)};
    for (const char* sub : {render::kFarmCacheFolder, render::kFarmFramesFolder}) {
        const QString taken = QDir(def.dir).filePath(QLatin1String(sub));
        if (QFileInfo::exists(taken))
            throw FarmError{
                QStringLiteral("-o: %1 already exists (from an earlier farm render?); choose a new "
                               "folder or remove it")
                    .arg(taken)};
    }
    def.jobName = jobNameOf(document.path);
    def.partition = args.partition;
    def.threads = args.threads;
    def.first = document.first;
    def.last = document.last;
    def.size = args.size;
    def.chunks = render::planChunks({document.first, document.last, args.chunk});
    if (static_cast<std::int64_t>(def.chunks.size()) > kMaxArrayTasks) {
        const std::int64_t frames = document.last - document.first + 1;
        throw FarmError{QStringLiteral("--chunk: %1 frames in chunks of %2 make %3 array tasks, more than "
                                       "Slurm's default MaxArraySize allows (%4); use --chunk %5 or more")
                            .arg(frames)
                            .arg(args.chunk)
                            .arg(def.chunks.size())
                            .arg(kMaxArrayTasks)
                            .arg((frames + kMaxArrayTasks - 1) / kMaxArrayTasks)};
    }
    return def;
}

void writeScripts(const QString& dir, const std::vector<SlurmScript>& scripts)
{
    if (!QDir().mkpath(slurmLogFolder(dir)))
        throw FarmError{QStringLiteral("-o: %1: cannot create the folder").arg(slurmLogFolder(dir))};
    for (const SlurmScript& script : scripts) {
        const QString path = QDir(slurmFolder(dir)).filePath(script.fileName);
        QString error;
        if (!render::writeFileAtomically(path, script.text.toUtf8(), &error))
            throw FarmError{error};
        QFile::setPermissions(path,
                              QFile::permissions(path) | QFile::ExeOwner | QFile::ExeGroup | QFile::ExeOther);
    }
}

/// Submits `script` with sbatch and returns its job id.
QString submit(const QString& sbatch, const QString& script, const QString& dependsOn,
               const QStringList& submitted)
{
    QStringList arguments{QStringLiteral("--parsable")};
    if (!dependsOn.isEmpty())
        arguments << QStringLiteral("--dependency=afterok:") + dependsOn;
    arguments << script;
    QProcess process;
    process.start(sbatch, arguments);
    const bool finished = process.waitForFinished(kSbatchTimeoutMs);
    if (!finished)
        process.kill();
    const QString out = QString::fromLocal8Bit(process.readAllStandardOutput()).trimmed();
    const QString err = QString::fromLocal8Bit(process.readAllStandardError()).trimmed();
    // --parsable prints "ID" or "ID;CLUSTER".
    static const QRegularExpression id(QStringLiteral("^([0-9]+)(;\\S+)?$"));
    const QRegularExpressionMatch m = id.match(out.section(QLatin1Char('\n'), -1));
    if (finished && process.exitStatus() == QProcess::NormalExit && process.exitCode() == 0 && m.hasMatch())
        return m.captured(1);
    QString why = err.section(QLatin1Char('\n'), 0, 0);
    if (why.isEmpty())
        why = finished ? QStringLiteral("printed no job id (%1)").arg(out) : QStringLiteral("timed out");
    QString message = QStringLiteral("farm slurm: sbatch %1: %2").arg(script, why);
    if (!submitted.isEmpty())
        message += QStringLiteral(" (already submitted: %1; cancel them with 'scancel %1')")
                       .arg(submitted.join(QLatin1Char(' ')));
    throw FarmError{message, kExitFailure};
}

/// --dry-run: every script under its path, written nowhere.
int printScripts(const QDir& folder, const std::vector<SlurmScript>& scripts)
{
    QString text;
    for (const SlurmScript& script : scripts)
        text += QStringLiteral("==> %1 <==\n%2\n").arg(folder.filePath(script.fileName), script.text);
    std::fputs(text.toLocal8Bit().constData(), stdout);
    std::fflush(stdout);
    return kExitOk;
}

/// `farm slurm --wedge`: the wedge checked as `keyswarm wedge` checks it, then its array and
/// gather scripts written, printed or submitted.
int runSlurmWedge(const FarmArgs& args, const QString& sbatch)
{
    if (!QFileInfo(args.file).isFile())
        throw FarmError{QStringLiteral("farm slurm: %1: no such file").arg(args.file)};
    SlurmWedgeDef def;
    def.size = args.size.value_or(QSize(160, 90));
    QString error;
    def.variations = checkWedge(args.file, args.vary, args.frames, def.size, args.rank, &error);
    if (def.variations < 0)
        throw FarmError{error};
    def.keyswarm = QCoreApplication::applicationFilePath();
    def.document = QFileInfo(args.file).absoluteFilePath();
    def.dir = QDir::cleanPath(QFileInfo(args.dir).absoluteFilePath());
    if (const QString bad = sbatchUnsafeCharacter(def.dir); !bad.isEmpty())
        throw FarmError{QStringLiteral("-o: %1: Slurm's #SBATCH lines cannot hold a path with %2 (nor spaces, "
                                       "control characters, %, #, quotes or \\); choose another folder")
                            .arg(def.dir, bad)};
    for (const QString& sub : {QStringLiteral("v000"), QStringLiteral("wedge.json")}) {
        const QString taken = QDir(def.dir).filePath(sub);
        if (QFileInfo::exists(taken))
            throw FarmError{QStringLiteral("-o: %1 already exists (from an earlier wedge?); choose a new folder or "
                                           "remove it")
                                .arg(taken)};
    }
    def.jobName = jobNameOf(def.document);
    def.partition = args.partition;
    def.threads = args.threads;
    def.vary = args.vary;
    if (args.frames) {
        def.first = args.frames->first;
        def.last = args.frames->last;
    }
    def.rank = args.rank;
    const std::vector<SlurmScript> scripts = slurmWedgeScripts(def);
    const QDir folder(slurmFolder(def.dir));
    if (args.mode == FarmArgs::Mode::DryRun)
        return printScripts(folder, scripts);
    writeScripts(def.dir, scripts);
    const QString wedge = folder.filePath(scripts[0].fileName);
    const QString gather = folder.filePath(scripts[1].fileName);
    if (args.mode == FarmArgs::Mode::Write) {
        printLine(stdout, QStringLiteral("farm slurm: wrote %1 (%2 array tasks, one per variation) and %3")
                              .arg(wedge)
                              .arg(def.variations)
                              .arg(gather));
        printLine(stdout, QStringLiteral("submit them with --submit, or with:"));
        printLine(stdout, QStringLiteral("  wedge=$(sbatch --parsable %1)").arg(shellQuoted(wedge)));
        printLine(stdout, QStringLiteral("  sbatch --dependency=afterok:${wedge%%;*} %1").arg(shellQuoted(gather)));
        return kExitOk;
    }
    QStringList ids;
    ids << submit(sbatch, wedge, QString(), ids);
    ids << submit(sbatch, gather, ids.back(), ids);
    if (args.json) {
        QJsonObject jobs;
        jobs[QStringLiteral("wedge")] = ids[0].toLongLong();
        jobs[QStringLiteral("gather")] = ids[1].toLongLong();
        printLine(stdout, QString::fromUtf8(QJsonDocument(jobs).toJson(QJsonDocument::Compact)));
    } else {
        printLine(stdout, QStringLiteral("wedge ") + ids[0]);
        printLine(stdout, QStringLiteral("gather ") + ids[1]);
    }
    return kExitOk;
}

int runSlurm(const FarmArgs& args)
{
    QString sbatch;
    if (args.mode == FarmArgs::Mode::Submit) {
        sbatch = QStandardPaths::findExecutable(QStringLiteral("sbatch"));
        if (sbatch.isEmpty())
            throw FarmError{QStringLiteral("farm slurm: --submit: sbatch is not on PATH (is Slurm installed "
                                           "here?); without --submit the scripts are written for you to "
                                           "submit where it is")};
    }
    if (args.wedge)
        return runSlurmWedge(args, sbatch);
    const SlurmScriptDef def = scriptDefOf(args);
    const std::vector<SlurmScript> scripts = slurmScripts(def);
    const QDir folder(slurmFolder(def.dir));
    if (args.mode == FarmArgs::Mode::DryRun)
        return printScripts(folder, scripts);
    writeScripts(def.dir, scripts);
    const QString simulate = folder.filePath(scripts[0].fileName);
    const QString render = folder.filePath(scripts[1].fileName);
    const QString finish = folder.filePath(scripts[2].fileName);
    if (args.mode == FarmArgs::Mode::Write) {
        printLine(stdout, QStringLiteral("farm slurm: wrote %1, %2 (%3 array tasks for frames %4-%5) and %6")
                              .arg(simulate, render)
                              .arg(def.chunks.size())
                              .arg(def.first)
                              .arg(def.last)
                              .arg(finish));
        printLine(stdout, QStringLiteral("submit them with --submit, or with:"));
        printLine(stdout, QStringLiteral("  simulate=$(sbatch --parsable %1)").arg(shellQuoted(simulate)));
        printLine(stdout,
                  QStringLiteral("  render=$(sbatch --parsable --dependency=afterok:${simulate%%;*} %1)")
                      .arg(shellQuoted(render)));
        printLine(stdout,
                  QStringLiteral("  sbatch --dependency=afterok:${render%%;*} %1").arg(shellQuoted(finish)));
        return kExitOk;
    }
    QStringList ids;
    ids << submit(sbatch, simulate, QString(), ids);
    ids << submit(sbatch, render, ids.back(), ids);
    ids << submit(sbatch, finish, ids.back(), ids);
    if (args.json) {
        QJsonObject jobs;
        jobs[QStringLiteral("simulate")] = ids[0].toLongLong();
        jobs[QStringLiteral("render")] = ids[1].toLongLong();
        jobs[QStringLiteral("finish")] = ids[2].toLongLong();
        printLine(stdout, QString::fromUtf8(QJsonDocument(jobs).toJson(QJsonDocument::Compact)));
    } else {
        printLine(stdout, QStringLiteral("simulate ") + ids[0]);
        printLine(stdout, QStringLiteral("render ") + ids[1]);
        printLine(stdout, QStringLiteral("finish ") + ids[2]);
    }
    return kExitOk;
}

int runFinish(const FarmArgs& args)
{
    const QDir dir(args.dir);
    const QString cacheDir = dir.filePath(QLatin1String(render::kFarmCacheFolder));
    const QString framesDir = dir.filePath(QLatin1String(render::kFarmFramesFolder));
    const QString cachePath = QDir(cacheDir).filePath(QStringLiteral("manifest.json"));
    // Only a regular file inside cache/: a FIFO would hold the finish job for ever.
    QString reason;
    const std::optional<QByteArray> bytes =
        render::CacheEntry::read(cacheDir, QStringLiteral("manifest.json"), kMaxManifestBytes, &reason);
    if (!bytes)
        throw FarmError{QStringLiteral("farm finish: %1: cannot read: %2 (is %3 a farm folder that 'farm slurm' "
                                       "wrote, and did its simulation job run?)")
                            .arg(cachePath, reason, args.dir)};
    const QJsonDocument json = QJsonDocument::fromJson(*bytes);
    QString error;
    const std::optional<render::ExportManifest> cache =
        json.isObject() ? render::ExportManifest::fromJson(json.object(), &error) : std::nullopt;
    if (!cache)
        throw FarmError{QStringLiteral("%1: %2").arg(
            cachePath, json.isObject() ? error : QStringLiteral("not a JSON object"))};
    std::optional<render::ExportManifest> merged;
    {
        // libpng reports a damaged file on stderr by itself; the one line below says it better.
        const QuietStderr quiet;
        merged = render::mergeChunkManifests(cachePath, *cache, framesDir, &error);
    }
    if (!merged)
        throw FarmError{error};
    const QString manifestPath = QDir(framesDir).filePath(QStringLiteral("manifest.json"));
    if (!merged->write(manifestPath, &error))
        throw FarmError{error, kExitFailure};
    printLine(stdout, QStringLiteral("farm finish: frames %1-%2 are whole in %3; wrote %4")
                          .arg(merged->firstFrame)
                          .arg(merged->lastFrame)
                          .arg(framesDir, manifestPath));
    return kExitOk;
}

} // namespace

int runFarm(const FarmArgs& args)
{
    try {
        return args.action == FarmArgs::Action::Finish ? runFinish(args) : runSlurm(args);
    } catch (const FarmError& e) {
        QString line = e.message;
        line.replace(QLatin1Char('\n'), QLatin1String("\\n"));
        printLine(stderr, QStringLiteral("keyswarm: ") + line);
        return e.exitCode;
    }
}

} // namespace ks::app
