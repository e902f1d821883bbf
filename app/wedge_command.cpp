#include "wedge_command.h"

#include "command_line.h"
#include "commands.h"
#include "quiet_stderr.h"

#include "base/interrupt.h"
#include "document/document_error.h"
#include "document/export_request.h"
#include "document/field_path.h"
#include "document/run_stats.h"
#include "document/scene_builder.h"
#include "document/scene_reader.h"
#include "document/wedge.h"
#include "geometry/shape_error.h"
#include "importers/import_error.h"
#include "render/export_job.h"
#include "render/particle_view.h"
#include "render/png_writer.h"
#include "sim/particle_buffer.h"
#include "sim/target_cache.h"
#include "sim/validation_error.h"
#include "sim/world.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QFont>
#include <QFontMetrics>
#include <QGuiApplication>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QPainter>
#include <QSaveFile>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <optional>

namespace ks::app {

namespace {

/// A wedge's score file, and the largest one read back (a gather reads a few hundred).
constexpr char kScoreFile[] = "score.json";
constexpr qint64 kMaxScoreFileBytes = 1 << 20;
constexpr char kScoreFormat[] = "keyswarm-wedge-variation";

struct BadInput
{
    QString message;
};

struct WedgeArgs
{
    QString file;
    QString outDir;
    QStringList vary;
    std::optional<FrameRange> frames;
    QSize size{160, 90};
    QString rank = QStringLiteral("plausibility");
    int threads = 1;
    std::optional<int> task; ///< --task I: variation I only (a Slurm array task)
    QString gather;          ///< --gather DIR: rank the score files of DIR
};

std::atomic<bool> g_wedgeInterrupted{false};

extern "C" void onWedgeInterrupt(int)
{
    g_wedgeInterrupted.store(true);
    base::g_interruptRequested.store(true);
    std::signal(SIGINT, SIG_DFL);
}

void printLine(const QString& text)
{
    std::fputs(("keyswarm: " + text + QLatin1Char('\n')).toLocal8Bit().constData(), stderr);
    std::fflush(stderr);
}

WedgeArgs parseArgs(int argc, char** argv)
{
    WedgeArgs args;
    for (int i = 2; i < argc; ++i) {
        QString arg = QString::fromLocal8Bit(argv[i]);
        QString value;
        bool inlineValue = false;
        if (arg.startsWith(QLatin1String("--")) && arg.contains(QLatin1Char('='))) {
            value = arg.section(QLatin1Char('='), 1);
            arg = arg.section(QLatin1Char('='), 0, 0);
            inlineValue = true;
        }
        auto next = [&]() -> QString {
            if (inlineValue)
                return value;
            if (i + 1 >= argc)
                throw BadInput{QStringLiteral("wedge: %1: needs a value").arg(arg)};
            return QString::fromLocal8Bit(argv[++i]);
        };
        if (arg == QLatin1String("-o") || arg == QLatin1String("--output"))
            args.outDir = next();
        else if (arg == QLatin1String("--vary"))
            args.vary << next();
        else if (arg == QLatin1String("--frames"))
            args.frames = parseFrameRange(arg, next());
        else if (arg == QLatin1String("--size"))
            args.size = parseSize(arg, next());
        else if (arg == QLatin1String("--rank")) {
            args.rank = next();
            if (!doc::wedgeRankOf(args.rank))
                throw BadInput{QStringLiteral("--rank: must be plausibility, smoothness or travel (got '%1')").arg(args.rank)};
        } else if (arg == QLatin1String("--threads")) {
            const QString v = next();
            bool ok = false;
            args.threads = v.toInt(&ok);
            if (!ok || args.threads < 1 || args.threads > 256)
                throw BadInput{QStringLiteral("--threads: must be a whole number in [1, 256] (got '%1')").arg(v)};
        } else if (arg == QLatin1String("--task")) {
            const QString v = next();
            bool ok = false;
            args.task = v.toInt(&ok);
            if (!ok || *args.task < 0 || *args.task >= doc::kMaxWedgeVariations)
                throw BadInput{QStringLiteral("--task: must be a variation's index, a whole number in [0, %1) (got '%2')")
                                   .arg(doc::kMaxWedgeVariations)
                                   .arg(v)};
        } else if (arg == QLatin1String("--gather")) {
            args.gather = next();
        } else if (arg == QLatin1String("--help") || arg == QLatin1String("-h")) {
            throw BadInput{QStringLiteral("help")};
        } else if (arg.startsWith(QLatin1Char('-')) && arg.size() > 1) {
            throw BadInput{QStringLiteral("wedge: unknown option %1 (see keyswarm wedge --help)").arg(arg)};
        } else if (args.file.isEmpty()) {
            args.file = arg;
        } else {
            throw BadInput{QStringLiteral("wedge: one document only (got %1 and %2)").arg(args.file, arg)};
        }
    }
    if (!args.gather.isEmpty()) {
        if (!args.file.isEmpty() || !args.vary.isEmpty() || args.task || !args.outDir.isEmpty())
            throw BadInput{QStringLiteral("wedge --gather DIR: takes no document, -o, --vary or --task (it reads DIR)")};
        return args;
    }
    if (args.file.isEmpty())
        throw BadInput{QStringLiteral("wedge: needs a document (keyswarm wedge FILE -o DIR --vary PATH=A:B:N)")};
    if (args.outDir.isEmpty())
        throw BadInput{QStringLiteral("wedge: -o DIR is required")};
    if (args.vary.isEmpty())
        throw BadInput{QStringLiteral("wedge: needs at least one --vary PATH=VALUES")};
    return args;
}

/// What every variation of one wedge shares; written into each score file, so that a gather
/// knows the wedge from its folder alone.
struct WedgeHeader
{
    QString scene; ///< the document's file name
    QString rank;
    std::int64_t first = 0;
    std::int64_t last = 0;
    QSize size;
    QJsonArray vary; ///< {path, jsonPath, values} each
    int count = 0;

    void write(QJsonObject& o) const
    {
        o["scene"] = scene;
        o["rank"] = rank;
        o["frames"] = QJsonArray{static_cast<double>(first), static_cast<double>(last)};
        o["size"] = QJsonArray{size.width(), size.height()};
        o["vary"] = vary;
        o["count"] = count;
    }
    static WedgeHeader read(const QJsonObject& o)
    {
        WedgeHeader h;
        h.scene = o["scene"].toString();
        h.rank = o["rank"].toString();
        h.first = static_cast<std::int64_t>(o["frames"][0].toDouble(-1));
        h.last = static_cast<std::int64_t>(o["frames"][1].toDouble(-1));
        h.size = QSize(o["size"][0].toInt(), o["size"][1].toInt());
        h.vary = o["vary"].toArray();
        h.count = o["count"].toInt();
        return h;
    }
    bool operator==(const WedgeHeader&) const = default;
};

/// One variation's result, as its score file holds it.
struct Variation
{
    int index = 0;
    QJsonObject values;
    QString label;
    QString folder;
    QString thumbnail;
    doc::WedgeScores scores;

    QJsonObject toJson() const
    {
        return QJsonObject{{QStringLiteral("index"), index},          {QStringLiteral("values"), values},
                           {QStringLiteral("label"), label},          {QStringLiteral("folder"), folder},
                           {QStringLiteral("thumbnail"), thumbnail},  {QStringLiteral("scores"), scores.toJson()}};
    }
};

QJsonValue optional(const std::optional<double>& v)
{
    return v ? QJsonValue(*v) : QJsonValue(QJsonValue::Null);
}

void writeJson(const QString& path, const QJsonObject& root)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(QJsonDocument(root).toJson(QJsonDocument::Indented)) < 0 ||
        !file.commit())
        throw std::runtime_error(QStringLiteral("%1: %2").arg(file.fileName(), file.errorString()).toStdString());
}

/// Runs one variation: its frames rendered into its folder; scores from the engine's diagnostics.
void runVariation(const doc::Scene& scene, const QDir& baseDir, const WedgeArgs& args, std::int64_t first,
                  std::int64_t last, const std::shared_ptr<sim::TargetCache>& cache, Variation& out)
{
    sim::SceneDef def;
    {
        const QuietStderr quiet;
        def = doc::toSceneDef(scene, baseDir);
    }
    doc::ExportRequest request;
    request.outputDir = QDir(args.outDir).filePath(out.folder);
    request.firstFrame = first;
    request.lastFrame = last;
    request.size = args.size;
    request.png = true;
    request.ply = false;
    request.csv = false;
    request.exr = false;
    request.vdb = false;
    request.videoPath = QString();
    request.threads = args.threads;
    request.sceneName = QFileInfo(args.file).fileName();
    const render::ExportDef exportDef = doc::exportDefOf(scene, request);
    if (const QString problem = exportDef.validate(); !problem.isEmpty())
        throw BadInput{problem};
    if (!QDir().mkpath(exportDef.outputDir))
        throw BadInput{QStringLiteral("-o: %1: cannot create the folder").arg(exportDef.outputDir)};

    sim::WorldOptions options;
    options.threads = args.threads;
    options.targets = cache;
    sim::World world(def, options);
    const sim::TimeGrid grid = world.def().grid;
    doc::WedgeScorer scorer;
    render::ExportJob job(exportDef);
    bool interrupted = false;
    render::ExportResult result;
    try {
        result = job.run([&](std::int64_t frame, render::ParticleView& view, QString* error) {
            if (g_wedgeInterrupted.load()) {
                interrupted = true;
                *error = QStringLiteral("interrupted");
                return false;
            }
            world.advanceTo(grid.frameToStep(frame));
            scorer.addFrame(world.particles());
            view = render::ParticleView::fromBuffer(world.particles());
            return true;
        });
    } catch (const base::Interrupted&) {
        interrupted = true;
    }
    if (interrupted)
        throw base::Interrupted();
    if (!result.ok)
        throw std::runtime_error(result.error.toStdString());
    out.scores = scorer.finish(world, scene);
}

QImage contactSheet(const std::vector<Variation>& ranked, const WedgeHeader& header, const QString& dir,
                    const doc::WedgeRank rank)
{
    const int n = static_cast<int>(ranked.size());
    const int columns = std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n)))));
    const int rows = (n + columns - 1) / columns;
    const int pad = 6;
    QFont font(QStringLiteral("DejaVu Sans"));
    font.setPixelSize(11);
    const QFontMetrics metrics(font);
    const int line = metrics.height();
    // Wide enough for the rank and score line; the values line is elided to it.
    int textW = 0;
    for (std::size_t i = 0; i < ranked.size(); ++i)
        textW = std::max(textW, metrics.horizontalAdvance(QStringLiteral("#%1  %2 0.0000").arg(i + 1).arg(header.rank)));
    const int cellW = std::max({header.size.width(), textW + 4, 150}) + pad;
    const int cellH = header.size.height() + 2 * line + pad + 2;
    QImage sheet(columns * cellW + pad, rows * cellH + pad, QImage::Format_RGB32);
    sheet.fill(QColor(32, 32, 36));
    QPainter painter(&sheet);
    painter.setFont(font);
    for (int i = 0; i < n; ++i) {
        const Variation& v = ranked[static_cast<std::size_t>(i)];
        const int x = pad + (i % columns) * cellW;
        const int y = pad + (i / columns) * cellH;
        const QImage thumb(QDir(dir).filePath(v.thumbnail));
        if (!thumb.isNull())
            painter.drawImage(QPoint(x, y), thumb);
        painter.setPen(QColor(235, 235, 235));
        const std::optional<double> s = v.scores.score(rank);
        const QString score = s ? QString::number(*s, 'f', 4) : QStringLiteral("n/a");
        painter.drawText(QRect(x, y + header.size.height() + 2, cellW - pad, line), Qt::AlignLeft | Qt::AlignVCenter,
                         QStringLiteral("#%1  %2 %3").arg(i + 1).arg(header.rank, score));
        painter.setPen(QColor(170, 170, 180));
        painter.drawText(QRect(x, y + header.size.height() + 2 + line, cellW - pad, line),
                         Qt::AlignLeft | Qt::AlignVCenter, metrics.elidedText(v.label, Qt::ElideRight, cellW - pad));
    }
    painter.end();
    return sheet;
}

/// DIR/wedge.json (best first) and DIR/contact_sheet.png from every variation's result: what a
/// local wedge ends with, and what a gather of its Slurm array's score files does.
void writeRanking(const WedgeHeader& header, const std::vector<Variation>& variations, const QString& dir)
{
    const doc::WedgeRank rank = doc::wedgeRankOf(header.rank).value_or(doc::WedgeRank::Plausibility);
    std::vector<std::optional<double>> scores;
    for (const Variation& v : variations)
        scores.push_back(v.scores.score(rank));
    std::vector<Variation> ranked;
    for (const std::size_t i : doc::wedgeRanking(scores))
        ranked.push_back(variations[i]);

    QJsonArray list;
    for (std::size_t r = 0; r < ranked.size(); ++r) {
        const Variation& v = ranked[r];
        QJsonObject o;
        o["rank"] = static_cast<int>(r + 1);
        o["index"] = v.index;
        o["values"] = v.values;
        o["score"] = optional(v.scores.score(rank));
        o["scores"] = v.scores.toJson();
        o["folder"] = v.folder;
        o["thumbnail"] = v.thumbnail;
        list.append(o);
    }
    QJsonObject root;
    root["format"] = QStringLiteral("keyswarm-wedge");
    root["scene"] = header.scene;
    root["rank"] = header.rank;
    root["frames"] = QJsonArray{static_cast<double>(header.first), static_cast<double>(header.last)};
    root["size"] = QJsonArray{header.size.width(), header.size.height()};
    root["vary"] = header.vary;
    root["variations"] = list;

    QString error;
    if (!render::writePng(contactSheet(ranked, header, dir, rank), QDir(dir).filePath(QStringLiteral("contact_sheet.png")),
                          &error))
        throw std::runtime_error(error.toStdString());
    writeJson(QDir(dir).filePath(QStringLiteral("wedge.json")), root);
    std::fputs(QStringLiteral("wedge: %1 variations ranked by %2 in %3\n")
                   .arg(ranked.size())
                   .arg(header.rank, QDir(dir).filePath(QStringLiteral("wedge.json")))
                   .toLocal8Bit()
                   .constData(),
               stderr);
}

void writeScoreFile(const WedgeHeader& header, const Variation& v, const QString& dir)
{
    QJsonObject root;
    root["format"] = QLatin1String(kScoreFormat);
    header.write(root);
    root["variation"] = v.toJson();
    writeJson(QDir(QDir(dir).filePath(v.folder)).filePath(QLatin1String(kScoreFile)), root);
}

/// Reads the wedge a --gather folder holds; BadInput naming the file for a missing or foreign one.
QJsonObject readScoreFile(const QString& path)
{
    const QFileInfo info(path);
    if (!info.isFile())
        throw BadInput{QStringLiteral("wedge --gather: %1: no such file (did its variation's task run and finish?)").arg(path)};
    if (info.size() > kMaxScoreFileBytes)
        throw BadInput{QStringLiteral("wedge --gather: %1: larger than a score file can be").arg(path)};
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        throw BadInput{QStringLiteral("wedge --gather: %1: %2").arg(path, file.errorString())};
    QJsonParseError parseError;
    const QJsonDocument json = QJsonDocument::fromJson(file.read(kMaxScoreFileBytes), &parseError);
    if (!json.isObject() || json.object()["format"].toString() != QLatin1String(kScoreFormat))
        throw BadInput{QStringLiteral("wedge --gather: %1: not a wedge variation's score file").arg(path)};
    return json.object();
}

int runGather(const QString& dir)
{
    const QString firstPath = QDir(QDir(dir).filePath(QStringLiteral("v000"))).filePath(QLatin1String(kScoreFile));
    const WedgeHeader header = WedgeHeader::read(readScoreFile(firstPath));
    if (header.count < 1 || header.count > doc::kMaxWedgeVariations || !doc::wedgeRankOf(header.rank) ||
        header.size.isEmpty())
        throw BadInput{QStringLiteral("wedge --gather: %1: not a wedge variation's score file").arg(firstPath)};
    std::vector<Variation> variations;
    for (int i = 0; i < header.count; ++i) {
        const QString folder = QStringLiteral("v%1").arg(i, 3, 10, QLatin1Char('0'));
        const QString path = QDir(QDir(dir).filePath(folder)).filePath(QLatin1String(kScoreFile));
        const QJsonObject root = readScoreFile(path);
        if (!(WedgeHeader::read(root) == header))
            throw BadInput{QStringLiteral("wedge --gather: %1: from another wedge than %2 (another document, "
                                          "vary, frames, size or rank)")
                               .arg(path, firstPath)};
        const QJsonObject o = root["variation"].toObject();
        Variation v;
        v.index = o["index"].toInt(-1);
        v.values = o["values"].toObject();
        v.label = o["label"].toString();
        v.folder = o["folder"].toString();
        v.thumbnail = o["thumbnail"].toString();
        v.scores = doc::WedgeScores::fromJson(o["scores"].toObject());
        if (v.index != i || v.folder != folder || !v.thumbnail.startsWith(folder + QLatin1Char('/')) ||
            v.thumbnail.contains(QLatin1String("..")))
            throw BadInput{QStringLiteral("wedge --gather: %1: variation.index: expected %2 in folder %3").arg(path).arg(i).arg(folder)};
        variations.push_back(v);
    }
    writeRanking(header, variations, dir);
    return kExitOk;
}

/// A wedge checked and laid out, before anything runs or is written.
struct PreparedWedge
{
    QFileInfo info;
    WedgeHeader header;
    std::vector<doc::Scene> scenes;
    std::vector<Variation> variations;
};

PreparedWedge prepareWedge(const WedgeArgs& args)
{
    PreparedWedge prepared;
    const QFileInfo info(args.file);
    prepared.info = info;
    if (!info.isFile())
        throw BadInput{QStringLiteral("wedge: %1: no such file").arg(args.file)};
    doc::Scene scene;
    {
        const QuietStderr quiet;
        scene = doc::SceneReader::readFile(info.absoluteFilePath());
    }
    std::vector<doc::WedgeVary> varies;
    int combinations = 0;
    try {
        for (const QString& spec : args.vary)
            varies.push_back(doc::parseWedgeVary(spec, scene));
        combinations = doc::wedgeCombinationCount(varies);
    } catch (const doc::WedgeError& e) {
        throw BadInput{QStringLiteral("--vary: ") + e.message()};
    }
    const std::int64_t lastSceneFrame = scene.settings.durationFrames - 1;
    const std::int64_t first = args.frames ? args.frames->first : 0;
    const std::int64_t last = args.frames ? args.frames->last : lastSceneFrame;
    if (last > lastSceneFrame)
        throw BadInput{QStringLiteral("--frames: %1-%2 goes beyond the scene (frames 0-%3)").arg(first).arg(last).arg(lastSceneFrame)};
    if (args.task && *args.task >= combinations)
        throw BadInput{QStringLiteral("--task: %1: the wedge has variations 0-%2").arg(*args.task).arg(combinations - 1)};

    // Every combination's document first, so a value out of range is refused before anything runs.
    std::vector<doc::Scene> scenes;
    std::vector<Variation> variations;
    for (int c = 0; c < combinations; ++c) {
        doc::WedgeVariation w;
        try {
            w = doc::wedgeVariation(scene, varies, c);
        } catch (const doc::WedgeError& e) {
            throw BadInput{QStringLiteral("--vary ") + e.message()};
        }
        Variation v;
        v.index = c;
        v.values = w.values;
        v.label = w.label;
        v.folder = w.folder;
        render::ExportDef naming;
        naming.lastFrame = last;
        v.thumbnail = v.folder + QLatin1Char('/') +
                      render::ExportJob(naming).fileName(doc::wedgeThumbnailFrame(w.scene, first, last), "png");
        scenes.push_back(std::move(w.scene));
        variations.push_back(v);
    }
    if (args.rank == QLatin1String("plausibility") && !doc::wedgeTestsPlausibility(scene))
        throw BadInput{QStringLiteral("--rank plausibility: %1 tests no keyframe's plausibility (set a keyframe's "
                                      "plausibility.enabled, or rank by smoothness or travel)")
                           .arg(args.file)};
    WedgeHeader& header = prepared.header;
    header.scene = info.fileName();
    header.rank = args.rank;
    header.first = first;
    header.last = last;
    header.size = args.size;
    for (const doc::WedgeVary& v : varies)
        header.vary.append(QJsonObject{{QStringLiteral("path"), v.path},
                                       {QStringLiteral("jsonPath"), v.field.jsonPath},
                                       {QStringLiteral("values"), v.values}});
    header.count = combinations;
    prepared.scenes = std::move(scenes);
    prepared.variations = std::move(variations);
    return prepared;
}

int runWedge(const WedgeArgs& args)
{
    PreparedWedge prepared = prepareWedge(args);
    const QFileInfo& info = prepared.info;
    const WedgeHeader& header = prepared.header;
    std::vector<Variation>& variations = prepared.variations;
    const std::vector<doc::Scene>& scenes = prepared.scenes;
    const std::int64_t first = header.first;
    const std::int64_t last = header.last;
    if (!QDir().mkpath(args.outDir))
        throw BadInput{QStringLiteral("-o: %1: cannot create the folder").arg(args.outDir)};

    const doc::WedgeRank rank = *doc::wedgeRankOf(args.rank);
    auto cache = std::make_shared<sim::TargetCache>();
    for (std::size_t i = 0; i < variations.size(); ++i) {
        if (args.task && static_cast<int>(i) != *args.task)
            continue;
        Variation& v = variations[i];
        runVariation(scenes[i], info.absoluteDir(), args, first, last, cache, v);
        writeScoreFile(header, v, args.outDir);
        const std::optional<double> score = v.scores.score(rank);
        std::fputs(QStringLiteral("wedge: %1/%2 %3: %4 %5\n")
                       .arg(i + 1)
                       .arg(variations.size())
                       .arg(v.label, args.rank, score ? QString::number(*score, 'f', 4) : QStringLiteral("n/a"))
                       .toLocal8Bit()
                       .constData(),
                   stderr);
    }
    if (!args.task)
        writeRanking(header, variations, args.outDir);
    return kExitOk;
}

} // namespace

int checkWedge(const QString& file, const QStringList& vary, const std::optional<FrameRange>& frames, const QSize& size,
               const QString& rank, QString* error)
{
    WedgeArgs args;
    args.file = file;
    args.vary = vary;
    args.frames = frames;
    args.size = size;
    args.rank = rank;
    const QString prefix = file + QStringLiteral(": ");
    try {
        if (!doc::wedgeRankOf(rank))
            throw BadInput{QStringLiteral("--rank: must be plausibility, smoothness or travel (got '%1')").arg(rank)};
        return prepareWedge(args).header.count;
    } catch (const BadInput& e) {
        *error = e.message;
    } catch (const doc::DocumentError& e) {
        *error = prefix + (e.path().isEmpty() ? e.message() : e.path() + QStringLiteral(": ") + e.message());
    } catch (const sim::ValidationError& e) {
        *error = prefix + QString::fromStdString(e.what());
    } catch (const importers::ImportError& e) {
        *error = prefix + QString::fromStdString(e.what());
    } catch (const geometry::ShapeError& e) {
        *error = prefix + QString::fromStdString(e.what());
    }
    return -1;
}

const char* wedgeHelp()
{
    return "usage: keyswarm wedge FILE -o DIR --vary PATH=VALUES [--vary ...] [--frames A-B] [--size WxH]\n"
           "                      [--rank plausibility|smoothness|travel] [--threads N] [--task I]\n"
           "       keyswarm wedge --gather DIR\n"
           "Renders every combination of the varied fields at a preview size (default 160x90), scores each\n"
           "with the engine's diagnostics and writes DIR/wedge.json (best first) and DIR/contact_sheet.png.\n"
           "Each variation's frames and DIR/vNNN/score.json go to DIR/vNNN.\n"
           "  PATH    forces[turbulence].strength, keyframes[6].arrival, settings.look.exposure, seed\n"
           "  VALUES  A:B:N (N values from A to B), A:B (whole numbers A..B), X,Y,Z (a list)\n"
           "  --rank  plausibility: mean g of the tested paths (needs plausibility on a keyframe);\n"
           "          smoothness: 1 / (1 + the worst 99th-percentile |dv|/|v|); travel: 1 / (1 + mean path length)\n"
           "  --task I          run variation I only (0-based; a Slurm array task): DIR/vNNN and its\n"
           "                    score.json, no ranking\n"
           "  --gather DIR      rank the score files of DIR/v000... into DIR/wedge.json and the contact\n"
           "                    sheet, exactly as the wedge that ran them all would (farm slurm --wedge)\n";
}

int runWedgeCommand(int argc, char** argv)
{
    WedgeArgs args;
    try {
        args = parseArgs(argc, argv);
    } catch (const BadInput& e) {
        if (e.message == QLatin1String("help")) {
            std::fputs(wedgeHelp(), stdout);
            return kExitOk;
        }
        printLine(e.message);
        return kExitBadInput;
    } catch (const UsageError& e) {
        printLine(QString::fromStdString(e.what()));
        return kExitBadInput;
    }
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QGuiApplication app(argc, argv);
    std::signal(SIGINT, onWedgeInterrupt);
    std::signal(SIGTERM, onWedgeInterrupt);
    const QString prefix = args.file + QStringLiteral(": ");
    try {
        return args.gather.isEmpty() ? runWedge(args) : runGather(args.gather);
    } catch (const BadInput& e) {
        printLine(e.message);
    } catch (const doc::DocumentError& e) {
        printLine(prefix + (e.path().isEmpty() ? e.message() : e.path() + QStringLiteral(": ") + e.message()));
    } catch (const sim::ValidationError& e) {
        printLine(prefix + QString::fromStdString(e.what()));
    } catch (const importers::ImportError& e) {
        printLine(prefix + QString::fromStdString(e.what()));
    } catch (const geometry::ShapeError& e) {
        printLine(prefix + QString::fromStdString(e.what()));
    } catch (const base::Interrupted&) {
        printLine(QStringLiteral("interrupted"));
        return kExitSignalBase + SIGINT;
    } catch (const std::runtime_error& e) {
        printLine(QString::fromStdString(e.what()));
        return kExitFailure;
    }
    return kExitBadInput;
}

} // namespace ks::app
