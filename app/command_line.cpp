#include "command_line.h"

#include "render/camera.h"
#include "slurm_scripts.h"

#include <QRegularExpression>
#include <cmath>
#include <functional>

namespace ks::app {

namespace {

QString quoted(const QString& s)
{
    return QLatin1Char('\'') + s + QLatin1Char('\'');
}

/// What is wrong with a --partition value, on one line: the value quoted, or the character that
/// cannot be shown (a newline would make the message two lines).
QString partitionProblem(const QString& value)
{
    if (value.isEmpty())
        return QStringLiteral("nothing");
    for (const QChar c : value)
        if (c.unicode() < 0x20 || c.unicode() == 0x7f)
            return QStringLiteral("a value with ") + sbatchUnsafeCharacter(QString(c));
    return quoted(value);
}

[[noreturn]] void fail(const QString& message)
{
    throw UsageError(message.toStdString());
}

/// Walks the arguments of one command. Options take their value from the next argument or after
/// '=' ("--size=640x360"); anything not starting with '-' is a positional argument.
class ArgumentCursor
{
public:
    ArgumentCursor(const QStringList& args, qsizetype start) : m_args(args), m_index(start) {}

    bool atEnd() const { return m_index >= m_args.size(); }

    /// The next argument split into name and inline value ("--a=b" -> "--a", "b").
    QString next()
    {
        const QString arg = m_args[m_index++];
        m_inlineValue.reset();
        if (arg.startsWith(QLatin1String("--"))) {
            const qsizetype eq = arg.indexOf(QLatin1Char('='));
            if (eq > 0) {
                m_inlineValue = arg.mid(eq + 1);
                return arg.left(eq);
            }
        }
        return arg;
    }

    /// The value of option `name`, just read by next().
    QString value(const QString& name)
    {
        if (m_inlineValue) {
            QString v = *m_inlineValue;
            m_inlineValue.reset();
            if (v.isEmpty())
                fail(name + QStringLiteral(": empty value"));
            return v;
        }
        if (atEnd())
            fail(name + QStringLiteral(": missing value"));
        const QString v = m_args[m_index];
        // "-o --ply" is a forgotten value, not a directory called "--ply"; "-5" is a value.
        if (v.startsWith(QLatin1String("--")) ||
            (v.startsWith(QLatin1Char('-')) && v.size() == 2 && v[1].isLetter()))
            fail(name + QStringLiteral(": missing value (got the option ") + v + QLatin1Char(')'));
        if (v.isEmpty())
            fail(name + QStringLiteral(": empty value"));
        ++m_index;
        return v;
    }

    /// Refuses "--ply=yes": flags take no value.
    void noValue(const QString& name) const
    {
        if (m_inlineValue)
            fail(name + QStringLiteral(": takes no value"));
    }

private:
    const QStringList& m_args;
    qsizetype m_index;
    std::optional<QString> m_inlineValue;
};

std::uint64_t parseCount(const QString& option, const QString& value, std::uint64_t min, std::uint64_t max)
{
    static const QRegularExpression digits(QStringLiteral("^[0-9]+$"));
    if (!digits.match(value).hasMatch())
        fail(option + QStringLiteral(": expected a whole number, got ") + quoted(value));
    bool ok = false;
    const qulonglong n = value.toULongLong(&ok);
    if (!ok || n > max)
        fail(option + QStringLiteral(": ") + value + QStringLiteral(" is too large (at most ") +
             QString::number(max) + QLatin1Char(')'));
    if (n < min)
        fail(option + QStringLiteral(": must be at least ") + QString::number(min) +
             QStringLiteral(", got ") + value);
    return n;
}

/// A length in scene units (a voxel edge, a depth): a plain positive decimal ("0.01", "2e-3"), at
/// most `limit`.
double parseSceneUnits(const QString& option, const QString& value, double limit)
{
    static const QRegularExpression number(QStringLiteral("^[0-9]*\\.?[0-9]+([eE][-+]?[0-9]+)?$"));
    bool ok = false;
    const double v = value.toDouble(&ok);
    if (!number.match(value).hasMatch() || !ok || !std::isfinite(v) || v <= 0.0)
        fail(option + QStringLiteral(": expected a positive number of scene units (e.g. 0.01), got ") + quoted(value));
    if (v > limit)
        fail(option + QStringLiteral(": %1 is too large (at most %2 scene units)").arg(value).arg(limit));
    return v;
}

/// Parses an option shared by render and quick; false when `name` is not one of them.
bool parseOutputOption(const QString& name, ArgumentCursor& cursor, OutputArgs& out)
{
    if (name == QLatin1String("-o") || name == QLatin1String("--output")) {
        out.outDir = cursor.value(name);
    } else if (name == QLatin1String("--frames")) {
        out.frames = parseFrameRange(name, cursor.value(name));
    } else if (name == QLatin1String("--size")) {
        out.size = parseSize(name, cursor.value(name));
    } else if (name == QLatin1String("--ply")) {
        cursor.noValue(name);
        out.ply = true;
    } else if (name == QLatin1String("--csv")) {
        cursor.noValue(name);
        out.csv = true;
    } else if (name == QLatin1String("--exr")) {
        cursor.noValue(name);
        out.exr = true;
    } else if (name == QLatin1String("--no-png")) {
        cursor.noValue(name);
        out.noPng = true;
    } else if (name == QLatin1String("--vdb")) {
        cursor.noValue(name);
        out.vdb = true;
    } else if (name == QLatin1String("--voxel-size")) {
        out.voxelSize = parseSceneUnits(name, cursor.value(name), kMaxVoxelSize);
    } else if (name == QLatin1String("--video")) {
        out.video = cursor.value(name);
        const QString lower = out.video.toLower();
        if (!lower.endsWith(QLatin1String(".mp4")) && !lower.endsWith(QLatin1String(".gif")))
            fail(name + QStringLiteral(": the file must end in .mp4 or .gif, got ") + quoted(out.video));
    } else if (name == QLatin1String("--threads")) {
        out.threads = static_cast<int>(parseCount(name, cursor.value(name), 1, kMaxThreads));
    } else if (name == QLatin1String("--progress")) {
        const QString style = cursor.value(name);
        if (style == QLatin1String("auto"))
            out.progress = ProgressStyle::Auto;
        else if (style == QLatin1String("json"))
            out.progress = ProgressStyle::Json;
        else if (style == QLatin1String("none"))
            out.progress = ProgressStyle::None;
        else
            fail(name + QStringLiteral(": expected auto, json or none, got ") + quoted(style));
    } else {
        return false;
    }
    return true;
}

[[noreturn]] void unknownOption(const QString& command, const QString& name)
{
    fail(QStringLiteral("%1: unknown option %2 (see 'keyswarm %1 --help')").arg(command, quoted(name)));
}

bool isHelp(const QString& arg)
{
    return arg == QLatin1String("--help") || arg == QLatin1String("-h");
}

void requireOutDir(const QString& command, const OutputArgs& out)
{
    if (out.outDir.isEmpty())
        fail(command + QStringLiteral(": missing -o DIR (where the frames go)"));
}

/// Parses the arguments of one command; returns true when --help was among them.
bool parseCommand(const QString& command, ArgumentCursor& cursor, QString* positional,
                  const std::function<bool(const QString&)>& option)
{
    while (!cursor.atEnd()) {
        const QString name = cursor.next();
        if (isHelp(name))
            return true;
        if (name.startsWith(QLatin1Char('-')) && name.size() > 1) {
            if (!option(name))
                unknownOption(command, name);
            continue;
        }
        if (!positional || !positional->isEmpty())
            fail(QStringLiteral("%1: unexpected argument %2").arg(command, quoted(name)));
        *positional = name;
    }
    return false;
}

} // namespace

QSize parseSize(const QString& option, const QString& value)
{
    static const QRegularExpression re(QStringLiteral("^([0-9]{1,9})[xX]([0-9]{1,9})$"));
    const QRegularExpressionMatch m = re.match(value);
    if (!m.hasMatch())
        fail(option + QStringLiteral(": expected WIDTHxHEIGHT (e.g. 1280x720), got ") + quoted(value));
    const int w = m.captured(1).toInt();
    const int h = m.captured(2).toInt();
    if (w < 1 || h < 1)
        fail(option + QStringLiteral(": width and height must be at least 1, got ") + value);
    if (w > render::Camera::kMaxSide || h > render::Camera::kMaxSide)
        fail(option + QStringLiteral(": %1 is too large (each side at most %2)")
                          .arg(value)
                          .arg(render::Camera::kMaxSide));
    if (static_cast<std::int64_t>(w) * h > kMaxFramePixels)
        fail(option + QStringLiteral(": %1 is too large (at most %2 megapixels)")
                          .arg(value)
                          .arg(kMaxFramePixels / (1024 * 1024)));
    return QSize(w, h);
}

FrameRange parseFrameRange(const QString& option, const QString& value)
{
    static const QRegularExpression re(QStringLiteral("^([0-9]{1,12})(?:-([0-9]{1,12}))?$"));
    const QRegularExpressionMatch m = re.match(value);
    if (!m.hasMatch())
        fail(option + QStringLiteral(": expected FIRST-LAST (e.g. 1-240) or one frame, got ") +
             quoted(value));
    FrameRange range;
    range.first = m.captured(1).toLongLong();
    range.last = m.captured(2).isEmpty() ? range.first : m.captured(2).toLongLong();
    if (range.first > kMaxFrameNumber || range.last > kMaxFrameNumber)
        fail(option +
             QStringLiteral(": %1 is too large (frames at most %2)").arg(value).arg(kMaxFrameNumber));
    if (range.last < range.first)
        fail(option +
             QStringLiteral(": the end (%1) is before the start (%2)").arg(range.last).arg(range.first));
    return range;
}

CommandLine parseCommandLine(const QStringList& args)
{
    CommandLine cl;
    if (args.isEmpty())
        return cl;
    const QString& first = args.front();
    if (isHelp(first) || first == QLatin1String("help")) {
        cl.command = Command::Help;
        if (args.size() > 1 && first == QLatin1String("help")) {
            const QString topic = args[1];
            if (topic == QLatin1String("render"))
                cl.helpTopic = Command::Render;
            else if (topic == QLatin1String("quick"))
                cl.helpTopic = Command::Quick;
            else if (topic == QLatin1String("validate"))
                cl.helpTopic = Command::Validate;
            else if (topic == QLatin1String("farm"))
                cl.helpTopic = Command::Farm;
            else
                fail(QStringLiteral("help: unknown command ") + quoted(topic));
        }
        return cl;
    }
    if (first == QLatin1String("--version") || first == QLatin1String("-v")) {
        cl.command = Command::Version;
        return cl;
    }

    ArgumentCursor cursor(args, 1);
    auto helpFor = [&cl](Command topic) {
        cl.command = Command::Help;
        cl.helpTopic = topic;
        return cl;
    };

    if (first == QLatin1String("render")) {
        cl.command = Command::Render;
        RenderArgs& r = cl.render;
        if (parseCommand(first, cursor, &r.file, [&](const QString& name) {
                if (name == QLatin1String("--from-cache")) {
                    r.fromCache = cursor.value(name);
                } else if (name == QLatin1String("--stats")) {
                    cursor.noValue(name);
                    r.stats = true;
                } else if (name == QLatin1String("--chunk-manifest")) {
                    cursor.noValue(name);
                    r.chunkManifest = true;
                } else {
                    return parseOutputOption(name, cursor, r.output);
                }
                return true;
            }))
            return helpFor(Command::Render);
        if (!r.fromCache.isEmpty()) {
            if (!r.file.isEmpty())
                fail(QStringLiteral("render: give either FILE or --from-cache DIR, not both"));
            if (r.output.size)
                fail(QStringLiteral("--size: not available with --from-cache (the cache was simulated "
                                    "for its frame size; render the document again instead)"));
            if (r.stats)
                fail(QStringLiteral("--stats: not available with --from-cache (the diagnostics come from "
                                    "the simulation; use --stats when writing the cache)"));
        } else if (r.file.isEmpty()) {
            fail(QStringLiteral("render: missing the .keyswarm FILE to render (or --from-cache DIR)"));
        } else if (r.chunkManifest) {
            fail(QStringLiteral("--chunk-manifest: only with --from-cache (farm chunks draw from a cache)"));
        }
        requireOutDir(first, r.output);
        return cl;
    }
    if (first == QLatin1String("quick")) {
        cl.command = Command::Quick;
        QuickArgs& q = cl.quick;
        const bool help = parseCommand(first, cursor, nullptr, [&](const QString& name) {
            if (name == QLatin1String("--text"))
                q.text = cursor.value(name);
            else if (name == QLatin1String("--font"))
                q.font = cursor.value(name);
            else if (name == QLatin1String("--svg"))
                q.svg = cursor.value(name);
            else if (name == QLatin1String("--image"))
                q.image = cursor.value(name);
            else if (name == QLatin1String("--mesh"))
                q.mesh = cursor.value(name);
            else if (name == QLatin1String("--fill"))
                q.fill = cursor.value(name);
            else if (name == QLatin1String("--depth"))
                q.depth = parseSceneUnits(name, cursor.value(name), kMaxVoxelSize);
            else if (name == QLatin1String("--particles"))
                q.particles = parseCount(name, cursor.value(name), 1, kMaxQuickParticles);
            else if (name == QLatin1String("--save"))
                q.save = cursor.value(name);
            else
                return parseOutputOption(name, cursor, q.output);
            return true;
        });
        if (help)
            return helpFor(Command::Quick);
        const int targets =
            int(!q.text.isEmpty()) + int(!q.svg.isEmpty()) + int(!q.image.isEmpty()) + int(!q.mesh.isEmpty());
        if (targets == 0)
            fail(QStringLiteral("quick: give one target: --text STR, --svg FILE, --image FILE or --mesh FILE"));
        if (targets > 1)
            fail(QStringLiteral("quick: --text, --svg, --image and --mesh exclude each other; give only one"));
        if (q.depth && q.text.isEmpty() && q.svg.isEmpty())
            fail(QStringLiteral("quick: --depth only applies to --text and --svg"));
        if (!q.fill.isEmpty() && q.mesh.isEmpty() && !q.depth)
            fail(QStringLiteral("quick: --fill only applies to --mesh and --depth"));
        if (!q.fill.isEmpty() && q.fill != QLatin1String("surface") && q.fill != QLatin1String("volume"))
            fail(QStringLiteral("--fill: must be surface or volume (got '%1')").arg(q.fill));
        if (!q.font.isEmpty() && q.text.isEmpty())
            fail(QStringLiteral("quick: --font only applies to --text"));
        requireOutDir(first, q.output);
        return cl;
    }
    if (first == QLatin1String("validate")) {
        cl.command = Command::Validate;
        if (parseCommand(first, cursor, &cl.validate.file, [](const QString&) { return false; }))
            return helpFor(Command::Validate);
        if (cl.validate.file.isEmpty())
            fail(QStringLiteral("validate: missing the .keyswarm FILE to check"));
        return cl;
    }
    if (first == QLatin1String("farm")) {
        cl.command = Command::Farm;
        FarmArgs& f = cl.farm;
        if (args.size() < 2)
            fail(QStringLiteral("farm: missing what to do: slurm or finish (see 'keyswarm farm --help')"));
        if (isHelp(args[1]))
            return helpFor(Command::Farm);
        ArgumentCursor farmCursor(args, 2);
        if (args[1] == QLatin1String("finish")) {
            f.action = FarmArgs::Action::Finish;
            if (parseCommand(QStringLiteral("farm finish"), farmCursor, &f.dir,
                             [](const QString&) { return false; }))
                return helpFor(Command::Farm);
            if (f.dir.isEmpty())
                fail(QStringLiteral("farm finish: missing the farm folder DIR (the -o DIR of 'farm slurm')"));
            return cl;
        }
        if (args[1] != QLatin1String("slurm"))
            fail(QStringLiteral("farm: unknown action %1: expected slurm or finish").arg(quoted(args[1])));
        f.action = FarmArgs::Action::Slurm;
        bool submit = false;
        bool dryRun = false;
        const bool help =
            parseCommand(QStringLiteral("farm slurm"), farmCursor, &f.file, [&](const QString& name) {
                // \A...\z: '$' would also match before a final newline, which would end the
                // #SBATCH line early.
                static const QRegularExpression partition(QStringLiteral("\\A[A-Za-z0-9_.,-]+\\z"));
                if (name == QLatin1String("-o") || name == QLatin1String("--output")) {
                    f.dir = farmCursor.value(name);
                } else if (name == QLatin1String("--chunk")) {
                    f.chunk = static_cast<std::int64_t>(parseCount(
                        name, farmCursor.value(name), 1, static_cast<std::uint64_t>(kMaxFrameNumber) + 1));
                } else if (name == QLatin1String("--partition")) {
                    f.partition = farmCursor.value(name);
                    if (!partition.match(f.partition).hasMatch())
                        fail(name +
                             QStringLiteral(
                                 ": expected a Slurm partition name (letters, digits, _ . - ,), got ") +
                             partitionProblem(f.partition));
                } else if (name == QLatin1String("--threads")) {
                    f.threads = static_cast<int>(parseCount(name, farmCursor.value(name), 1, kMaxThreads));
                } else if (name == QLatin1String("--frames")) {
                    f.frames = parseFrameRange(name, farmCursor.value(name));
                } else if (name == QLatin1String("--size")) {
                    f.size = parseSize(name, farmCursor.value(name));
                } else if (name == QLatin1String("--submit")) {
                    farmCursor.noValue(name);
                    submit = true;
                } else if (name == QLatin1String("--dry-run")) {
                    farmCursor.noValue(name);
                    dryRun = true;
                } else if (name == QLatin1String("--wedge")) {
                    farmCursor.noValue(name);
                    f.wedge = true;
                } else if (name == QLatin1String("--vary")) {
                    f.vary << farmCursor.value(name);
                } else if (name == QLatin1String("--rank")) {
                    f.rank = farmCursor.value(name);
                } else if (name == QLatin1String("--progress")) {
                    const QString style = farmCursor.value(name);
                    if (style != QLatin1String("json") && style != QLatin1String("auto"))
                        fail(name + QStringLiteral(": expected auto or json, got ") + quoted(style));
                    f.json = style == QLatin1String("json");
                } else {
                    return false;
                }
                return true;
            });
        if (help)
            return helpFor(Command::Farm);
        if (f.file.isEmpty())
            fail(QStringLiteral("farm slurm: missing the .keyswarm FILE to render"));
        if (f.dir.isEmpty())
            fail(QStringLiteral(
                "farm slurm: missing -o DIR (where the scripts, the cache and the frames go)"));
        if (f.wedge) {
            if (f.vary.isEmpty())
                fail(QStringLiteral("farm slurm --wedge: needs at least one --vary PATH=VALUES"));
            if (f.chunk != 0)
                fail(QStringLiteral("farm slurm --wedge: --chunk does not apply (one array task per variation)"));
            if (f.rank.isEmpty())
                f.rank = QStringLiteral("plausibility");
        } else if (!f.vary.isEmpty() || !f.rank.isEmpty()) {
            fail(QStringLiteral("farm slurm: --vary and --rank need --wedge"));
        }
        if (f.chunk == 0 && !f.wedge)
            fail(QStringLiteral("farm slurm: missing --chunk N (frames per render task)"));
        if (submit && dryRun)
            fail(QStringLiteral("farm slurm: --submit and --dry-run exclude each other"));
        if (f.json && !submit)
            fail(QStringLiteral("--progress json: only with --submit (it prints the job ids)"));
        f.mode = submit ? FarmArgs::Mode::Submit : dryRun ? FarmArgs::Mode::DryRun : FarmArgs::Mode::Write;
        return cl;
    }
    if (first.startsWith(QLatin1Char('-')))
        fail(QStringLiteral("unknown option %1 (see 'keyswarm --help')").arg(quoted(first)));
    if (args.size() > 1)
        fail(QStringLiteral("unexpected argument %1 after %2 (see 'keyswarm --help')")
                 .arg(quoted(args[1]), quoted(first)));
    if (!first.endsWith(QLatin1String(".keyswarm"), Qt::CaseInsensitive))
        fail(QStringLiteral("unknown command %1: expected render, quick, validate, farm or a .keyswarm file "
                            "(see 'keyswarm --help')")
                 .arg(quoted(first)));
    cl.command = Command::Editor;
    cl.editorFile = first;
    return cl;
}

QString helpText(Command topic)
{
    const QString render = QStringLiteral(
        "Usage: keyswarm render FILE -o DIR [options]\n"
        "       keyswarm render --from-cache DIR -o OUT [--frames A-B] [options]\n"
        "Renders a .keyswarm document to a PNG sequence (RGB; RGBA when the background is\n"
        "transparent) with a manifest.json, headless.\n"
        "\n"
        "  -o, --output DIR   where frames and manifest.json go (created if missing)\n"
        "  --frames A-B       inclusive frame range (or one frame N); default: the whole scene\n"
        "  --size WxH         output size in pixels; default: the document's frame size\n"
        "  --ply              also write a binary PLY particle cache per frame\n"
        "  --csv              also write a CSV particle table per frame\n"
        "  --exr              also write linear OpenEXR frames: premultiplied RGBA, depth Z,\n"
        "                     motion vectors and emission (docs/command-line.md)\n"
        "  --no-png           write no PNG frames: a cache (--ply) or --exr instead of them\n"
        "  --vdb              also write an OpenVDB fog volume per frame (grids density, Cd)\n"
        "  --voxel-size S     the volume's voxel edge in scene units; default: one pixel\n"
        "  --video F.mp4|F.gif  also encode a preview video (needs ffmpeg on PATH)\n"
        "  --threads N        worker threads (1..256); the output is identical for any N\n"
        "  --progress STYLE   auto (a bar on a terminal, short lines otherwise), json (one JSON\n"
        "                     object per finished frame, then a summary object) or none\n"
        "  --from-cache DIR   draw the frames from the PLY cache and manifest.json that\n"
        "                     'render FILE --ply -o DIR' wrote (no document, no simulation);\n"
        "                     the frames are byte-identical to rendering the document\n"
        "  --stats            after rendering, print each keyframe's diagnostics (plausibility\n"
        "                     scores, attempts, velocity smoothness) as JSON on stdout\n"
        "  --chunk-manifest   with --from-cache: write manifest-FIRST-LAST.json instead of\n"
        "                     manifest.json, so chunks can draw into one folder at once\n"
        "                     ('keyswarm farm finish' merges them)\n");
    const QString quick = QStringLiteral(
        "Usage: keyswarm quick (--text STR [--font F] | --svg F | --image F | --mesh F [--fill M])\n"
        "                      [--depth D [--fill M]]\n"
        "                      -o DIR [options]\n"
        "Builds the default smoke-to-shape scene around a target (a ball of smoke is released into\n"
        "turbulence, forms the target, holds, then releases) and renders it like 'render'.\n"
        "\n"
        "  --text STR         the target is this text\n"
        "  --font F           font family name or .ttf/.otf file for --text\n"
        "  --svg F            the target is the filled area of this SVG file\n"
        "  --image F          the target is this image (pixels become particles' destinations)\n"
        "  --mesh F           the target is this OBJ, PLY, STL or OFF mesh, in 3D\n"
        "  --fill M           surface (on the mesh, the default) or volume (inside a closed mesh);\n"
        "                     with --depth: volume (a solid, the default) or surface (its shell)\n"
        "  --depth D          extrude the text or SVG D scene units deep: a 3D target\n"
        "  --particles N      number of particles (1..10000000)\n"
        "  --save F.keyswarm  also save the generated scene as a document\n"
        "  -o, --output DIR, --frames A-B, --size WxH, --ply, --csv, --video F, --threads N,\n"
        "  --progress STYLE   as for 'keyswarm render'\n"
        "  --exr, --no-png, --vdb, --voxel-size S  as for 'keyswarm render'\n");
    const QString validate = QStringLiteral(
        "Usage: keyswarm validate FILE\n"
        "Loads and checks a .keyswarm document without rendering it. Prints 'FILE: ok', or the\n"
        "first problem as 'FILE: json.path: message' and exits with status 2. A document whose\n"
        "frames may cost more than the budget (obstacle and plausibility tests, least-travel\n"
        "assignments) is still ok, after one 'warning: FILE: json.path: ...' line on stderr.\n");
    const QString farm = QStringLiteral(
        "Usage: keyswarm farm slurm FILE -o DIR --chunk N [options]\n"
        "       keyswarm farm slurm FILE -o DIR --wedge --vary PATH=VALUES [--vary ...] [--rank R] [options]\n"
        "       keyswarm farm finish DIR\n"
        "Renders a document on a Slurm cluster in three jobs: one simulates it once into a\n"
        "particle cache (DIR/cache), a job array then draws the frames from the cache in chunks\n"
        "of N frames (DIR/frames), and a last job checks every frame and writes\n"
        "DIR/frames/manifest.json. Each job waits for the one before (afterok). The scripts go\n"
        "to DIR/slurm, their logs to DIR/slurm/logs. DIR must be on storage every node sees,\n"
        "and keyswarm must be at the same path on every node.\n"
        "\n"
        "  -o, --output DIR   the farm folder (created; must not hold a cache or frames yet)\n"
        "  --chunk N          frames per render task (one array task per chunk)\n"
        "  --partition P      the partition of every job; default: the cluster's default\n"
        "  --threads N        threads of each job, and its --cpus-per-task (1..256); default 1\n"
        "  --frames A-B       the frames to render; default: the whole scene\n"
        "  --size WxH         output size in pixels; default: the document's frame size\n"
        "  --dry-run          print the scripts; write and submit nothing\n"
        "  --submit           write the scripts and submit them with sbatch; prints the job\n"
        "                     ids as 'simulate ID', 'render ID', 'finish ID'\n"
        "  --progress json    with --submit: print the job ids as one JSON object instead\n"
        "Without --submit or --dry-run the scripts are written and the sbatch commands that\n"
        "submit them are printed.\n"
        "\n"
        "With --wedge, the variations of 'keyswarm wedge' run instead (see 'keyswarm wedge --help'\n"
        "for --vary and --rank): wedge.sh is a job array, task i runs variation i into DIR/vNNN\n"
        "with its score.json, and gather.sh (afterok) runs 'keyswarm wedge --gather DIR', which\n"
        "ranks them into DIR/wedge.json and DIR/contact_sheet.png as a local wedge would. --size\n"
        "defaults to 160x90 there; --submit prints 'wedge ID' and 'gather ID'.\n"
        "\n"
        "'farm finish DIR' is what the last job runs: it checks that every frame of DIR/cache\n"
        "was drawn into DIR/frames by a chunk that finished, as a whole PNG of the frame size,\n"
        "and writes DIR/frames/manifest.json (status 2 naming the first missing or damaged\n"
        "frame otherwise).\n");
    switch (topic) {
    case Command::Farm:
        return farm;
    case Command::Render:
        return render;
    case Command::Quick:
        return quick;
    case Command::Validate:
        return validate;
    default:
        break;
    }
    return QStringLiteral(
        "Usage: keyswarm [FILE.keyswarm | COMMAND [options]]\n"
        "Keyframed particle effects: smoke that forms shapes under real physics.\n"
        "\n"
        "  keyswarm                  open the editor with the default scene (without a display:\n"
        "                            render the default scene to ./out/)\n"
        "  keyswarm FILE.keyswarm    open the editor with that document\n"
        "  keyswarm render FILE -o DIR [--frames A-B] [--size WxH] [--ply] [--csv]\n"
        "                          [--video F.mp4|F.gif] [--threads N] [--progress json] [--stats]\n"
        "                          [--exr] [--no-png] [--vdb] [--voxel-size S]\n"
        "  keyswarm render --from-cache DIR -o OUT [--frames A-B] [--threads N]\n"
        "  keyswarm quick (--text STR [--font F] | --svg F | --image F | --mesh F [--fill M])\n"
        "                          [--depth D] [--particles N]\n"
        "                          -o DIR [--ply] [--save F.keyswarm]\n"
        "  keyswarm validate FILE\n"
        "  keyswarm farm slurm FILE -o DIR --chunk N [--partition P] [--threads N]\n"
        "                          [--frames A-B] [--size WxH] [--submit | --dry-run]\n"
        "  keyswarm farm slurm FILE -o DIR --wedge --vary PATH=A:B:N [--vary ...] [--rank R] ...\n"
        "  keyswarm farm finish DIR\n"
        "  keyswarm wedge FILE -o DIR --vary PATH=A:B:N [--vary ...] [--frames A-B] [--size WxH]\n"
        "                          [--rank plausibility|smoothness|travel] [--threads N] [--task I]\n"
        "  keyswarm wedge --gather DIR\n"
        "  keyswarm --help | --version | COMMAND --help\n"
        "\n"
        "Progress goes to stderr. Exit status: 0 success, 2 bad input (the message names the file\n"
        "and the JSON path or the option), 1 internal failure, 130 interrupted (Ctrl-C) or 143\n"
        "terminated (SIGTERM): whole frames remain. No command needs a display or GPU.\n");
}

} // namespace ks::app
