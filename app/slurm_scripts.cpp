#include "slurm_scripts.h"

#include <QDir>

namespace ks::app {

namespace {

template <typename Def>
QString header(const Def& def, int cpus, const QString& job, const QString& logName,
               const QString& comment)
{
    QString text = QStringLiteral("#!/bin/bash\n");
    text += QStringLiteral("#SBATCH --job-name=keyswarm-%1-%2\n").arg(job, def.jobName);
    if (!def.partition.isEmpty())
        text += QStringLiteral("#SBATCH --partition=%1\n").arg(def.partition);
    text += QStringLiteral("#SBATCH --nodes=1\n#SBATCH --ntasks=1\n");
    text += QStringLiteral("#SBATCH --cpus-per-task=%1\n").arg(cpus);
    text += QStringLiteral("#SBATCH --chdir=%1\n").arg(def.dir);
    text += QStringLiteral("#SBATCH --output=%1\n").arg(QDir(slurmLogFolder(def.dir)).filePath(logName));
    return text + comment;
}

QString frames(std::int64_t first, std::int64_t last)
{
    return QStringLiteral("%1-%2").arg(first).arg(last);
}

} // namespace

QString slurmFolder(const QString& dir)
{
    return QDir(dir).filePath(QStringLiteral("slurm"));
}

QString slurmLogFolder(const QString& dir)
{
    return QDir(slurmFolder(dir)).filePath(QStringLiteral("logs"));
}

QString sbatchUnsafeCharacter(const QString& value)
{
    for (const QChar c : value) {
        if (c == QLatin1Char('\n') || c == QLatin1Char('\r'))
            return QStringLiteral("a newline");
        if (c == QLatin1Char('\t'))
            return QStringLiteral("a tab");
        if (c.isSpace())
            return QStringLiteral("a space");
        if (c.category() == QChar::Other_Control || c.category() == QChar::Other_Format)
            return QStringLiteral("the control character U+%1").arg(c.unicode(), 4, 16, QLatin1Char('0'));
        if (QStringView(u"#%\"'\\").contains(c))
            return QStringLiteral("'%1'").arg(c);
    }
    return {};
}

QString shellQuoted(const QString& text)
{
    QString quoted = text;
    quoted.replace(QLatin1Char('\''), QLatin1String("'\\''"));
    return QLatin1Char('\'') + quoted + QLatin1Char('\'');
}

std::vector<SlurmScript> slurmScripts(const SlurmScriptDef& def)
{
    const QString exe = shellQuoted(def.keyswarm);
    const QString cache = shellQuoted(QDir(def.dir).filePath(QLatin1String(render::kFarmCacheFolder)));
    const QString out = shellQuoted(QDir(def.dir).filePath(QLatin1String(render::kFarmFramesFolder)));
    const QString threads = QString::number(def.threads);
    const QString all = frames(def.first, def.last);
    // A job that waits for a job that failed would wait forever; this ends it instead.
    const QString killOnFailure = QStringLiteral("#SBATCH --kill-on-invalid-dep=yes\n");
    const QString strict = QStringLiteral("set -euo pipefail\n");

    SlurmScript simulate{
        QStringLiteral("simulate.sh"),
        header(def, def.threads, QStringLiteral("simulate"), QStringLiteral("simulate-%j.log"),
               QStringLiteral("# Simulates frames %1 once into the particle cache (PLY files, no PNGs).\n")
                   .arg(all))};
    simulate.text += strict;
    simulate.text += QStringLiteral("exec %1 render %2 -o %3 --ply --no-png --frames %4")
                         .arg(exe, shellQuoted(def.document), cache, all);
    if (def.size)
        simulate.text += QStringLiteral(" --size %1x%2").arg(def.size->width()).arg(def.size->height());
    simulate.text += QStringLiteral(" --threads %1\n").arg(threads);

    QStringList ranges;
    for (const render::FrameChunk& c : def.chunks)
        ranges << frames(c.first, c.last);
    SlurmScript render{
        QStringLiteral("render.sh"),
        header(def, def.threads, QStringLiteral("render"), QStringLiteral("render-%A_%a.log"),
               QStringLiteral("#SBATCH --array=0-%1\n").arg(def.chunks.size() - 1) + killOnFailure +
                   QStringLiteral(
                       "# Task i draws chunk i from the cache; each chunk writes its own manifest.\n"))};
    render.text += strict;
    render.text += QStringLiteral("chunks=(%1)\n").arg(ranges.join(QLatin1Char(' ')));
    render.text += QStringLiteral("frames=${chunks[$SLURM_ARRAY_TASK_ID]}\n");
    render.text +=
        QStringLiteral(
            "exec %1 render --from-cache %2 -o %3 --frames \"$frames\" --chunk-manifest --threads %4\n")
            .arg(exe, cache, out, threads);

    SlurmScript finish{
        QStringLiteral("finish.sh"),
        header(def, 1, QStringLiteral("finish"), QStringLiteral("finish-%j.log"),
               killOnFailure +
                   QStringLiteral("# Checks that every frame is whole and writes frames/manifest.json.\n"))};
    finish.text += strict;
    finish.text += QStringLiteral("exec %1 farm finish %2\n").arg(exe, shellQuoted(def.dir));
    return {simulate, render, finish};
}

std::vector<SlurmScript> slurmWedgeScripts(const SlurmWedgeDef& def)
{
    const QString exe = shellQuoted(def.keyswarm);
    const QString dir = shellQuoted(def.dir);
    const QString killOnFailure = QStringLiteral("#SBATCH --kill-on-invalid-dep=yes\n");
    const QString strict = QStringLiteral("set -euo pipefail\n");

    SlurmScript wedge{
        QStringLiteral("wedge.sh"),
        header(def, def.threads, QStringLiteral("wedge"), QStringLiteral("wedge-%A_%a.log"),
               QStringLiteral("#SBATCH --array=0-%1\n").arg(def.variations - 1) +
                   QStringLiteral("# Task i runs variation i of %1 into vNNN/ with its score.json.\n").arg(def.variations))};
    wedge.text += strict;
    wedge.text += QStringLiteral("exec %1 wedge %2 -o %3").arg(exe, shellQuoted(def.document), dir);
    for (const QString& vary : def.vary)
        wedge.text += QStringLiteral(" --vary %1").arg(shellQuoted(vary));
    if (def.first && def.last)
        wedge.text += QStringLiteral(" --frames %1").arg(frames(*def.first, *def.last));
    wedge.text += QStringLiteral(" --size %1x%2 --rank %3 --threads %4 --task \"$SLURM_ARRAY_TASK_ID\"\n")
                      .arg(def.size.width())
                      .arg(def.size.height())
                      .arg(shellQuoted(def.rank))
                      .arg(def.threads);

    SlurmScript gather{
        QStringLiteral("gather.sh"),
        header(def, 1, QStringLiteral("gather"), QStringLiteral("gather-%j.log"),
               killOnFailure +
                   QStringLiteral("# Ranks the variations' score files into wedge.json and contact_sheet.png.\n"))};
    gather.text += strict;
    gather.text += QStringLiteral("exec %1 wedge --gather %2\n").arg(exe, dir);
    return {wedge, gather};
}

} // namespace ks::app
