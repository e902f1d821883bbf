#pragma once

#include <QSize>
#include <QString>
#include <QStringList>
#include <cstdint>
#include <optional>
#include <stdexcept>

namespace ks::app {

/// A command line the program refuses (unknown flag, missing or malformed value); what() is one
/// line naming the option, e.g. "--frames: the end (5) is before the start (10)". Exit code 2.
struct UsageError : std::runtime_error
{
    using runtime_error::runtime_error;
};

enum class Command
{
    Editor,
    Render,
    Quick,
    Validate,
    Help,
    Version,
    Farm
};

/// An inclusive range of frames, as `--frames A-B` (or a single `--frames N`) gives it.
struct FrameRange
{
    std::int64_t first = 0;
    std::int64_t last = 0;
};

/// Largest accepted values: beyond them a request is refused, not attempted.
inline constexpr int kMaxThreads = 256;
inline constexpr std::uint64_t kMaxQuickParticles = 10'000'000;
inline constexpr std::int64_t kMaxFrameNumber = 1'000'000;
/// Pixels of one output frame: the renderer keeps 20 bytes per pixel, so 64 Mpx is ~1.3 GB.
inline constexpr std::int64_t kMaxFramePixels = 64LL * 1024 * 1024;
/// Largest --voxel-size: the scene's coordinate limit.
inline constexpr double kMaxVoxelSize = 1e6;

/// How export progress goes to stderr: `auto` a bar on a terminal or short lines in a log, `json`
/// one JSON object per finished frame and a summary object, `none` nothing but errors.
enum class ProgressStyle
{
    Auto,
    Json,
    None
};

/// Outputs shared by `render` and `quick`.
struct OutputArgs
{
    QString outDir;                               ///< -o DIR, required
    std::optional<FrameRange> frames;             ///< --frames A-B; the scene's whole range when absent
    std::optional<QSize> size;                    ///< --size WxH; the scene's frame size when absent
    bool ply = false;                             ///< --ply
    bool csv = false;                             ///< --csv
    bool exr = false;                             ///< --exr
    bool noPng = false;                           ///< --no-png: no PNG frames (PLY, CSV, EXR, VDB, video only)
    bool vdb = false;                             ///< --vdb
    std::optional<double> voxelSize;              ///< --voxel-size S (scene units)
    QString video;                                ///< --video F.mp4|F.gif
    int threads = 0;                              ///< --threads N; 0 = one per core
    ProgressStyle progress = ProgressStyle::Auto; ///< --progress auto|json|none
};

struct RenderArgs
{
    QString file;       ///< the document; empty with --from-cache
    QString fromCache;  ///< --from-cache DIR: an export folder with PLY files and its manifest.json
    bool stats = false; ///< --stats: print the keyframes' diagnostics as JSON on stdout
    /// --chunk-manifest: with --from-cache, the manifest is render::chunkManifestName(), not
    /// manifest.json, so farm chunks can draw into one folder at the same time.
    bool chunkManifest = false;
    OutputArgs output;
};

struct QuickArgs
{
    QString text;                           ///< --text STR
    QString font;                           ///< --font FAMILY or a .ttf/.otf file
    QString svg;                            ///< --svg F
    QString image;                          ///< --image F
    QString mesh;                           ///< --mesh F
    QString fill;                           ///< --fill surface|volume (with --mesh or --depth)
    std::optional<double> depth;            ///< --depth D (with --text or --svg)
    std::optional<std::uint64_t> particles; ///< --particles N
    QString save;                           ///< --save F.keyswarm
    OutputArgs output;
};

struct ValidateArgs
{
    QString file;
};

/// `keyswarm farm slurm` (write or submit the Slurm jobs of a shot) or `keyswarm farm finish`.
struct FarmArgs
{
    enum class Action
    {
        Slurm,
        Finish
    };
    enum class Mode
    {
        Write,  ///< write the scripts, print how to submit them
        Submit, ///< --submit: write them and sbatch them
        DryRun  ///< --dry-run: print them, write nothing
    };
    Action action = Action::Slurm;
    QString file;                     ///< slurm: the document
    QString dir;                      ///< the farm folder: slurm's -o DIR, finish's DIR
    std::int64_t chunk = 0;           ///< --chunk N: frames per render task
    QString partition;                ///< --partition P; empty: the cluster's default
    int threads = 1;                  ///< --threads N of every job, and its --cpus-per-task
    std::optional<FrameRange> frames; ///< --frames A-B; the scene's whole range when absent
    std::optional<QSize> size;        ///< --size WxH; the document's frame size when absent
    Mode mode = Mode::Write;
    bool json = false; ///< --progress json: the job ids as one JSON object
    /// --wedge: the variations of `vary` as a job array (one task each) and a gather job, instead
    /// of a shot's chunks; --chunk is not used then.
    bool wedge = false;
    QStringList vary; ///< --vary PATH=VALUES (as keyswarm wedge), with --wedge
    QString rank;     ///< --rank, with --wedge; empty: plausibility
};

/// The parsed command line; only the member of `command` is meaningful.
struct CommandLine
{
    Command command = Command::Editor;
    /// Help: the command whose help was asked for (Help itself for the overview).
    Command helpTopic = Command::Help;
    QString editorFile; ///< Editor: the document to open, empty for the default scene
    RenderArgs render;
    QuickArgs quick;
    ValidateArgs validate;
    FarmArgs farm;
};

/// Parses the arguments after the program name. Throws UsageError naming the bad option.
CommandLine parseCommandLine(const QStringList& arguments);

/// `keyswarm --help` (topic Help) or `keyswarm CMD --help`.
QString helpText(Command topic);

/// "WxH" -> size; throws UsageError naming `option` for malformed, zero or absurd sizes.
QSize parseSize(const QString& option, const QString& value);
/// "A-B" or "N" -> range; throws UsageError naming `option` for malformed or reversed ranges.
FrameRange parseFrameRange(const QString& option, const QString& value);

} // namespace ks::app
