#pragma once

#include "render/export_manifest.h"

#include <QString>
#include <optional>

namespace ks::render {

/// The last step of a farm render: the chunks drew their frames from one particle cache into one
/// folder, each with its own chunk manifest (farm_plan.h). Checks that every frame the cache holds
/// was drawn by a chunk that finished, from this cache (same scene hash and frame size), with the
/// cache's particle count, and that its PNG decodes whole at the frame size; then returns the one
/// manifest of the whole shot, the same a single `render --from-cache` of the cache would write.
/// `cachePath` is the cache's manifest.json, `cache` what it holds. Nothing, and a message naming
/// the file or the frame, when something is missing or damaged.
std::optional<ExportManifest> mergeChunkManifests(const QString& cachePath, const ExportManifest& cache,
                                                  const QString& framesDir, QString* error);

} // namespace ks::render
