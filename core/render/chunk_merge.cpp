#include "render/chunk_merge.h"

#include "render/cache_entry.h"
#include "render/farm_plan.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QImageReader>
#include <QJsonDocument>
#include <map>

namespace ks::render {

namespace {

/// A chunk's manifest in `dir`: only a regular file inside it (CacheEntry), like the cache's own.
std::optional<ExportManifest> readManifest(const QString& dir, const QString& name, QString* error)
{
    const QString path = QDir(dir).filePath(name);
    QString reason;
    const std::optional<QByteArray> bytes = CacheEntry::read(dir, name, qint64{1} << 30, &reason);
    if (!bytes) {
        *error = QStringLiteral("%1: cannot read (%2)").arg(path, reason);
        return std::nullopt;
    }
    const QJsonDocument json = QJsonDocument::fromJson(*bytes);
    if (!json.isObject()) {
        *error = QStringLiteral("%1: not a JSON object").arg(path);
        return std::nullopt;
    }
    QString problem;
    std::optional<ExportManifest> manifest = ExportManifest::fromJson(json.object(), &problem);
    if (!manifest)
        *error = QStringLiteral("%1: %2").arg(path, problem);
    return manifest;
}

/// Empty when `path` is a PNG that decodes whole at `width` x `height`.
QString checkPng(const QString& path, const QString& listedIn, int width, int height)
{
    if (!QFileInfo(path).isFile())
        return QStringLiteral("%1: no such file (listed in %2)").arg(path, listedIn);
    QImageReader reader(path, "png");
    const QImage image = reader.read();
    if (image.isNull())
        return QStringLiteral("%1: not a whole PNG (%2)").arg(path, reader.errorString());
    if (image.width() != width || image.height() != height)
        return QStringLiteral("%1: %2x%3 pixels, but the shot is %4x%5")
            .arg(path)
            .arg(image.width())
            .arg(image.height())
            .arg(width)
            .arg(height);
    return {};
}

} // namespace

std::optional<ExportManifest> mergeChunkManifests(const QString& cachePath, const ExportManifest& cache,
                                                  const QString& framesDir, QString* error)
{
    QString problem;
    const auto fail = [&](const QString& message) {
        if (error)
            *error = message;
        return std::nullopt;
    };
    if (!cache.complete)
        return fail(QStringLiteral("%1: the simulation stopped early (%2); run it again first")
                        .arg(cachePath, cache.stopReason));
    std::map<std::int64_t, std::uint64_t> cachedCounts;
    for (const ManifestFrame& f : cache.frames)
        if (!f.ply.isEmpty())
            cachedCounts[f.frame] = f.particleCount;
    if (cachedCounts.empty())
        return fail(QStringLiteral("%1: lists no PLY files (not a particle cache)").arg(cachePath));

    const QDir dir(framesDir);
    const QStringList names = dir.entryList({chunkManifestPattern()}, QDir::Files, QDir::Name);
    if (names.isEmpty())
        return fail(QStringLiteral("%1: no chunk manifests (%2): did the render tasks run?")
                        .arg(framesDir, chunkManifestPattern()));
    std::optional<ExportManifest> first;
    std::map<std::int64_t, std::pair<ManifestFrame, QString>> drawn; // frame -> entry, its manifest
    for (const QString& name : names) {
        const QString path = dir.filePath(name);
        const std::optional<ExportManifest> chunk = readManifest(framesDir, name, &problem);
        if (!chunk)
            return fail(problem);
        if (!chunk->complete)
            return fail(QStringLiteral("%1: the chunk stopped early at frame %2 (%3); run it again")
                            .arg(path)
                            .arg(chunk->stoppedAtFrame.value_or(chunk->firstFrame))
                            .arg(chunk->stopReason));
        if (chunk->sceneHash != cache.sceneHash || chunk->width != cache.width ||
            chunk->height != cache.height)
            return fail(QStringLiteral("%1: drawn from another cache than %2 (scene hash or frame size "
                                       "differ)")
                            .arg(path, cachePath));
        for (const ManifestFrame& f : chunk->frames) {
            const auto [it, added] = drawn.try_emplace(f.frame, f, path);
            if (!added && it->second.first.png != f.png)
                return fail(QStringLiteral("%1 and %2 list different files for frame %3")
                                .arg(it->second.second, path)
                                .arg(f.frame));
        }
        if (!first)
            first = chunk;
    }

    ExportManifest merged = *first;
    merged.firstFrame = cachedCounts.begin()->first;
    merged.lastFrame = cachedCounts.rbegin()->first;
    merged.frames.clear();
    merged.video.clear();
    merged.complete = true;
    merged.stoppedAtFrame.reset();
    merged.stopReason.clear();
    for (const auto& [frame, count] : cachedCounts) {
        const auto it = drawn.find(frame);
        if (it == drawn.end())
            return fail(QStringLiteral("%1: frame %2 is missing (no chunk manifest lists it)")
                            .arg(framesDir)
                            .arg(frame));
        const auto& [entry, listedIn] = it->second;
        if (entry.png.isEmpty())
            return fail(QStringLiteral("%1: frame %2 has no PNG").arg(listedIn).arg(frame));
        if (entry.particleCount != count)
            return fail(QStringLiteral("%1: frame %2 has %3 particles, the cache %4")
                            .arg(listedIn)
                            .arg(frame)
                            .arg(entry.particleCount)
                            .arg(count));
        if (const QString bad = checkPng(dir.filePath(entry.png), listedIn, cache.width, cache.height);
            !bad.isEmpty())
            return fail(bad);
        merged.frames.push_back(entry);
    }
    merged.particleCount = merged.frames.back().particleCount;
    return merged;
}

} // namespace ks::render
