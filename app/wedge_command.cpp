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

/// At most this many combinations: a wedge is a contact sheet, not a farm job.
constexpr int kMaxVariations = 400;
/// At most this many values in one --vary.
constexpr int kMaxValues = 100;

struct BadInput
{
    QString message;
};

struct Vary
{
    QString path;
    QJsonArray values;
    doc::FieldAddress field;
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
            if (args.rank != QLatin1String("plausibility") && args.rank != QLatin1String("smoothness")
                && args.rank != QLatin1String("travel"))
                throw BadInput{QStringLiteral("--rank: must be plausibility, smoothness or travel (got '%1')").arg(args.rank)};
        } else if (arg == QLatin1String("--threads")) {
            const QString v = next();
            bool ok = false;
            args.threads = v.toInt(&ok);
            if (!ok || args.threads < 1 || args.threads > 256)
                throw BadInput{QStringLiteral("--threads: must be a whole number in [1, 256] (got '%1')").arg(v)};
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
    if (args.file.isEmpty())
        throw BadInput{QStringLiteral("wedge: needs a document (keyswarm wedge FILE -o DIR --vary PATH=A:B:N)")};
    if (args.outDir.isEmpty())
        throw BadInput{QStringLiteral("wedge: -o DIR is required")};
    if (args.vary.isEmpty())
        throw BadInput{QStringLiteral("wedge: needs at least one --vary PATH=VALUES")};
    return args;
}

QJsonValue parseScalar(const QString& text)
{
    bool ok = false;
    const qlonglong i = text.toLongLong(&ok);
    if (ok)
        return static_cast<qint64>(i);
    const double d = text.toDouble(&ok);
    if (ok)
        return d;
    if (text == QLatin1String("true") || text == QLatin1String("false"))
        return text == QLatin1String("true");
    return text;
}

/// "PATH=a:b:n" (n values evenly from a to b), "PATH=a:b" (the whole numbers from a to b), or
/// "PATH=x,y,z".
Vary parseVary(const QString& spec, const doc::Scene& scene)
{
    const qsizetype eq = spec.indexOf(QLatin1Char('='));
    if (eq <= 0)
        throw BadInput{QStringLiteral("--vary: %1: expected PATH=A:B:N or PATH=X,Y,Z (e.g. forces[turbulence].strength=0.5:2:4)").arg(spec)};
    Vary v;
    v.path = spec.left(eq).trimmed();
    const QString values = spec.mid(eq + 1).trimmed();
    try {
        v.field = doc::resolveFieldPath(scene, v.path);
    } catch (const doc::DocumentError& e) {
        throw BadInput{QStringLiteral("--vary: %1").arg(QString::fromStdString(e.what()))};
    }
    const QStringList range = values.split(QLatin1Char(':'));
    if (range.size() == 2 || range.size() == 3) {
        bool okA = false;
        bool okB = false;
        const double a = range[0].toDouble(&okA);
        const double b = range[1].toDouble(&okB);
        if (!okA || !okB || !std::isfinite(a) || !std::isfinite(b))
            throw BadInput{QStringLiteral("--vary: %1: %2 is not a range of numbers (A:B:N)").arg(v.path, values)};
        if (range.size() == 2) {
            if (a != std::floor(a) || b != std::floor(b) || b < a)
                throw BadInput{QStringLiteral("--vary: %1: %2: A:B counts whole numbers up from A to B; give a count "
                                              "for others (A:B:N)")
                                   .arg(v.path, values)};
            if (b - a + 1 > kMaxValues)
                throw BadInput{QStringLiteral("--vary: %1: %2 is more than %3 values").arg(v.path, values).arg(kMaxValues)};
            for (double x = a; x <= b; x += 1)
                v.values.append(static_cast<qint64>(x));
        } else {
            bool okN = false;
            const int n = range[2].toInt(&okN);
            if (!okN || n < 1 || n > kMaxValues)
                throw BadInput{QStringLiteral("--vary: %1: %2: the count N must be a whole number in [1, %3]")
                                   .arg(v.path, values)
                                   .arg(kMaxValues)};
            for (int i = 0; i < n; ++i)
                v.values.append(n == 1 ? a : a + (b - a) * i / (n - 1));
        }
    } else {
        for (const QString& x : values.split(QLatin1Char(',')))
            v.values.append(parseScalar(x.trimmed()));
    }
    return v;
}

QString valueText(const QJsonValue& v)
{
    if (v.isString())
        return v.toString();
    if (v.isDouble() && v.toVariant().typeId() != QMetaType::LongLong)
        return QString::number(v.toDouble(), 'g', 6);
    return QString::fromUtf8(QJsonDocument(QJsonArray{v}).toJson(QJsonDocument::Compact)).mid(1).chopped(1);
}

/// The last item of a dotted path ("strength" of forces[turbulence].strength), for labels.
QString shortName(const QString& path)
{
    return path.section(QLatin1Char('.'), -1);
}

struct Variation
{
    int index = 0;
    QJsonObject values;
    QString label;
    QString folder;
    QString thumbnail;
    std::optional<double> plausibility;
    std::optional<double> smoothness;
    std::optional<double> travel;
    std::optional<double> score;
    double velocityChangeP99 = 0.0;
    double meanTravel = 0.0;
};

QJsonValue optional(const std::optional<double>& v)
{
    return v ? QJsonValue(*v) : QJsonValue(QJsonValue::Null);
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
    // Travel: each particle's path length over the frames, summed in particle order.
    std::vector<float> px, py, pz;
    double travel = 0.0;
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
            const sim::ParticleBuffer& p = world.particles();
            const std::size_t shared = std::min(px.size(), p.size());
            for (std::size_t i = 0; i < shared; ++i) {
                const double dx = p.x[i] - px[i];
                const double dy = p.y[i] - py[i];
                const double dz = p.z[i] - pz[i];
                travel += std::sqrt(dx * dx + dy * dy + dz * dz);
            }
            px.assign(p.x.begin(), p.x.end());
            py.assign(p.y.begin(), p.y.end());
            pz.assign(p.z.begin(), p.z.end());
            view = render::ParticleView::fromBuffer(p);
            return true;
        });
    } catch (const base::Interrupted&) {
        interrupted = true;
    }
    if (interrupted)
        throw base::Interrupted();
    if (!result.ok)
        throw std::runtime_error(result.error.toStdString());

    double sumG = 0.0;
    int plausible = 0;
    double worstP99 = -1.0;
    for (const doc::Keyframe& k : scene.keyframes) {
        const sim::KeyframeDiagnostics* d = world.keyframeDiagnostics(k.id);
        if (!d)
            continue;
        if (d->evaluations > 0) {
            sumG += d->meanG;
            ++plausible;
        }
        if (d->velocitySamples > 0)
            worstP99 = std::max(worstP99, d->velocityChangeP99);
    }
    if (plausible > 0)
        out.plausibility = sumG / plausible;
    if (worstP99 >= 0) {
        out.velocityChangeP99 = worstP99;
        out.smoothness = 1.0 / (1.0 + worstP99);
    }
    const std::size_t n = world.particles().size();
    if (n > 0) {
        out.meanTravel = travel / static_cast<double>(n);
        out.travel = 1.0 / (1.0 + out.meanTravel);
    }
    out.score = args.rank == QLatin1String("plausibility") ? out.plausibility
              : args.rank == QLatin1String("smoothness")   ? out.smoothness
                                                           : out.travel;
}

/// The frame a thumbnail shows: the last position keyframe's arrival inside the range, else the
/// range's last frame.
std::int64_t thumbnailFrame(const doc::Scene& scene, std::int64_t first, std::int64_t last)
{
    std::int64_t frame = -1;
    for (const doc::Keyframe& k : scene.keyframes)
        if (k.kind == sim::KeyframeKind::Position || k.kind == sim::KeyframeKind::Density) {
            const auto arrival = static_cast<std::int64_t>(std::llround(k.arrival));
            if (arrival >= first && arrival <= last)
                frame = std::max(frame, arrival);
        }
    return frame < 0 ? last : frame;
}

QImage contactSheet(const std::vector<Variation>& ranked, const WedgeArgs& args)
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
        textW = std::max(textW, metrics.horizontalAdvance(QStringLiteral("#%1  %2 0.0000").arg(i + 1).arg(args.rank)));
    const int cellW = std::max({args.size.width(), textW + 4, 150}) + pad;
    const int cellH = args.size.height() + 2 * line + pad + 2;
    QImage sheet(columns * cellW + pad, rows * cellH + pad, QImage::Format_RGB32);
    sheet.fill(QColor(32, 32, 36));
    QPainter painter(&sheet);
    painter.setFont(font);
    for (int i = 0; i < n; ++i) {
        const Variation& v = ranked[static_cast<std::size_t>(i)];
        const int x = pad + (i % columns) * cellW;
        const int y = pad + (i / columns) * cellH;
        const QImage thumb(QDir(args.outDir).filePath(v.thumbnail));
        if (!thumb.isNull())
            painter.drawImage(QPoint(x, y), thumb);
        painter.setPen(QColor(235, 235, 235));
        const QString score = v.score ? QString::number(*v.score, 'f', 4) : QStringLiteral("n/a");
        painter.drawText(QRect(x, y + args.size.height() + 2, cellW - pad, line), Qt::AlignLeft | Qt::AlignVCenter,
                         QStringLiteral("#%1  %2 %3").arg(i + 1).arg(args.rank, score));
        painter.setPen(QColor(170, 170, 180));
        painter.drawText(QRect(x, y + args.size.height() + 2 + line, cellW - pad, line), Qt::AlignLeft | Qt::AlignVCenter,
                         metrics.elidedText(v.label, Qt::ElideRight, cellW - pad));
    }
    painter.end();
    return sheet;
}

int runWedge(const WedgeArgs& args)
{
    const QFileInfo info(args.file);
    if (!info.isFile())
        throw BadInput{QStringLiteral("wedge: %1: no such file").arg(args.file)};
    doc::Scene scene;
    {
        const QuietStderr quiet;
        scene = doc::SceneReader::readFile(info.absoluteFilePath());
    }
    std::vector<Vary> varies;
    for (const QString& spec : args.vary)
        varies.push_back(parseVary(spec, scene));
    long long combinations = 1;
    for (const Vary& v : varies) {
        combinations *= v.values.size();
        if (combinations > kMaxVariations)
            throw BadInput{QStringLiteral("--vary: more than %1 combinations; vary fewer values").arg(kMaxVariations)};
    }
    const std::int64_t lastSceneFrame = scene.settings.durationFrames - 1;
    const std::int64_t first = args.frames ? args.frames->first : 0;
    const std::int64_t last = args.frames ? args.frames->last : lastSceneFrame;
    if (last > lastSceneFrame)
        throw BadInput{QStringLiteral("--frames: %1-%2 goes beyond the scene (frames 0-%3)").arg(first).arg(last).arg(lastSceneFrame)};

    // Every combination's document first, so a value out of range is refused before anything runs.
    std::vector<doc::Scene> scenes;
    std::vector<Variation> variations;
    for (long long c = 0; c < combinations; ++c) {
        doc::Scene s = scene;
        Variation v;
        v.index = static_cast<int>(c);
        long long rest = c;
        QStringList label;
        for (std::size_t k = varies.size(); k-- > 0;) {
            const Vary& vary = varies[k];
            const QJsonValue value = vary.values.at(static_cast<qsizetype>(rest % vary.values.size()));
            rest /= vary.values.size();
            try {
                doc::setFieldJson(s, vary.field.kind, vary.field.id, *vary.field.field, value);
            } catch (const doc::DocumentError& e) {
                throw BadInput{QStringLiteral("--vary %1=%2: %3").arg(vary.path, valueText(value), QString::fromStdString(e.what()))};
            }
            v.values.insert(vary.path, value);
            label.prepend(shortName(vary.path) + QLatin1Char('=') + valueText(value));
        }
        v.label = label.join(QLatin1Char(' '));
        v.folder = QStringLiteral("v%1").arg(c, 3, 10, QLatin1Char('0'));
        render::ExportDef naming;
        naming.lastFrame = last;
        v.thumbnail = v.folder + QLatin1Char('/') + render::ExportJob(naming).fileName(thumbnailFrame(s, first, last), "png");
        scenes.push_back(std::move(s));
        variations.push_back(v);
    }
    if (args.rank == QLatin1String("plausibility") &&
        std::none_of(scene.keyframes.begin(), scene.keyframes.end(), [](const doc::Keyframe& k) { return k.plausibility.enabled; }))
        throw BadInput{QStringLiteral("--rank plausibility: %1 tests no keyframe's plausibility (set a keyframe's "
                                      "plausibility.enabled, or rank by smoothness or travel)")
                           .arg(args.file)};
    if (!QDir().mkpath(args.outDir))
        throw BadInput{QStringLiteral("-o: %1: cannot create the folder").arg(args.outDir)};

    auto cache = std::make_shared<sim::TargetCache>();
    for (std::size_t i = 0; i < variations.size(); ++i) {
        Variation& v = variations[i];
        runVariation(scenes[i], info.absoluteDir(), args, first, last, cache, v);
        std::fputs(QStringLiteral("wedge: %1/%2 %3: %4 %5\n")
                       .arg(i + 1)
                       .arg(variations.size())
                       .arg(v.label, args.rank, v.score ? QString::number(*v.score, 'f', 4) : QStringLiteral("n/a"))
                       .toLocal8Bit()
                       .constData(),
                   stderr);
    }
    std::vector<Variation> ranked = variations;
    std::stable_sort(ranked.begin(), ranked.end(), [](const Variation& a, const Variation& b) {
        if (a.score.has_value() != b.score.has_value())
            return a.score.has_value();
        return a.score && *a.score > *b.score;
    });

    QJsonArray list;
    for (std::size_t r = 0; r < ranked.size(); ++r) {
        const Variation& v = ranked[r];
        QJsonObject scores;
        scores["plausibility"] = optional(v.plausibility);
        scores["smoothness"] = optional(v.smoothness);
        scores["travel"] = optional(v.travel);
        scores["velocityChangeP99"] = v.velocityChangeP99;
        scores["meanTravel"] = v.meanTravel;
        QJsonObject o;
        o["rank"] = static_cast<int>(r + 1);
        o["index"] = v.index;
        o["values"] = v.values;
        o["score"] = optional(v.score);
        o["scores"] = scores;
        o["folder"] = v.folder;
        o["thumbnail"] = v.thumbnail;
        list.append(o);
    }
    QJsonObject root;
    root["format"] = QStringLiteral("keyswarm-wedge");
    root["scene"] = info.fileName();
    root["rank"] = args.rank;
    root["frames"] = QJsonArray{static_cast<double>(first), static_cast<double>(last)};
    root["size"] = QJsonArray{args.size.width(), args.size.height()};
    QJsonArray vary;
    for (const Vary& v : varies)
        vary.append(QJsonObject{{QStringLiteral("path"), v.path}, {QStringLiteral("jsonPath"), v.field.jsonPath},
                                {QStringLiteral("values"), v.values}});
    root["vary"] = vary;
    root["variations"] = list;

    QString error;
    if (!render::writePng(contactSheet(ranked, args), QDir(args.outDir).filePath(QStringLiteral("contact_sheet.png")), &error))
        throw std::runtime_error(error.toStdString());
    QSaveFile file(QDir(args.outDir).filePath(QStringLiteral("wedge.json")));
    if (!file.open(QIODevice::WriteOnly) || file.write(QJsonDocument(root).toJson(QJsonDocument::Indented)) < 0 ||
        !file.commit())
        throw std::runtime_error(QStringLiteral("%1: %2").arg(file.fileName(), file.errorString()).toStdString());
    std::fputs(QStringLiteral("wedge: %1 variations ranked by %2 in %3\n")
                   .arg(ranked.size())
                   .arg(args.rank, QDir(args.outDir).filePath(QStringLiteral("wedge.json")))
                   .toLocal8Bit()
                   .constData(),
               stderr);
    return kExitOk;
}

} // namespace

const char* wedgeHelp()
{
    return "usage: keyswarm wedge FILE -o DIR --vary PATH=VALUES [--vary ...] [--frames A-B] [--size WxH]\n"
           "                      [--rank plausibility|smoothness|travel] [--threads N]\n"
           "Renders every combination of the varied fields at a preview size (default 160x90), scores each\n"
           "with the engine's diagnostics and writes DIR/wedge.json (best first) and DIR/contact_sheet.png.\n"
           "  PATH    forces[turbulence].strength, keyframes[6].arrival, settings.look.exposure, seed\n"
           "  VALUES  A:B:N (N values from A to B), A:B (whole numbers A..B), X,Y,Z (a list)\n"
           "  --rank  plausibility: mean g of the tested paths (needs plausibility on a keyframe);\n"
           "          smoothness: 1 / (1 + the worst 99th-percentile |dv|/|v|); travel: 1 / (1 + mean path length)\n";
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
        return runWedge(args);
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
