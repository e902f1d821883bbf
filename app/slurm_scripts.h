#pragma once

#include "render/farm_plan.h"

#include <QSize>
#include <QString>
#include <QStringList>
#include <optional>
#include <vector>

namespace ks::app {

/// What the Slurm jobs of one shot run. Every path is absolute: the jobs run on other machines,
/// in another folder, and see the files through shared storage.
struct SlurmScriptDef
{
    QString keyswarm;  ///< the binary, at the same path on every node
    QString document;  ///< the .keyswarm file
    QString dir;       ///< the farm folder: cache/, frames/ and slurm/ go in it
    QString jobName;   ///< the scene's name, for squeue
    QString partition; ///< empty: the cluster's default partition
    int threads = 1;
    std::int64_t first = 0; ///< inclusive
    std::int64_t last = 0;
    std::optional<QSize> size;
    std::vector<render::FrameChunk> chunks; ///< one array task each, in order
};

/// One job script: its file name in `dir`/slurm and its text.
struct SlurmScript
{
    QString fileName;
    QString text;
};

/// The scripts in submission order: simulate.sh (the document once into the PLY cache, no PNGs),
/// render.sh (a job array, task i draws chunk i from the cache into frames/ with its own chunk
/// manifest) and finish.sh (`keyswarm farm finish`). Each starts with `set -euo pipefail` and its
/// `#SBATCH` lines (name, partition, cpus-per-task = threads, one for the finish, log file in
/// slurm/logs); the dependencies
/// between them are given to sbatch when they are submitted, since the job ids are not known
/// before.
std::vector<SlurmScript> slurmScripts(const SlurmScriptDef& def);

/// What the Slurm jobs of a wedge run (`farm slurm --wedge`): `keyswarm wedge` split into one array
/// task per variation and a gather. Paths absolute, as above.
struct SlurmWedgeDef
{
    QString keyswarm;
    QString document;
    QString dir; ///< the wedge folder: vNNN/, wedge.json, contact_sheet.png and slurm/ go in it
    QString jobName;
    QString partition;
    int threads = 1;
    QStringList vary;                 ///< the --vary specs, as given
    std::optional<std::int64_t> first; ///< --frames, when given
    std::optional<std::int64_t> last;
    QSize size{160, 90};
    QString rank;
    int variations = 1; ///< one array task each
};

/// wedge.sh (a job array 0..variations-1: task i is `keyswarm wedge ... --task i`, writing
/// vNNN/ and its score.json) and gather.sh (`keyswarm wedge --gather DIR`: wedge.json and the
/// contact sheet). Submitted in that order, gather after the array (afterok).
std::vector<SlurmScript> slurmWedgeScripts(const SlurmWedgeDef& def);

/// The folder the scripts go to, and the one their logs go to.
QString slurmFolder(const QString& dir);
QString slurmLogFolder(const QString& dir);

/// The first character of `value` that an `#SBATCH` line cannot carry, described for a message
/// ("'#'", "a newline", "a space"), or "" when there is none. sbatch reads those lines itself, not
/// bash: it ends a value at '#' or white space, takes quotes and '\' as its own syntax and '%' as a
/// file name pattern, and a control character would start another line.
QString sbatchUnsafeCharacter(const QString& value);

/// `text` quoted for bash: 'text', with each ' spelled '\''.
QString shellQuoted(const QString& text);

} // namespace ks::app
