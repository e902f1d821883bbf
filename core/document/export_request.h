#pragma once

#include "document/scene.h"
#include "render/export_job.h"

#include <QDir>
#include <QSize>
#include <QString>
#include <cstdint>
#include <optional>

namespace ks::doc {

/// What the caller of an export (the command line, the editor's export dialog) changes in a
/// scene's own settings; everything left unset comes from the scene.
struct ExportRequest
{
    QString outputDir;
    std::optional<std::int64_t> firstFrame; ///< unset: the scene's export range (0 when it has none)
    std::optional<std::int64_t> lastFrame;  ///< unset: the scene's export range, within its duration
    std::optional<QSize> size;              ///< unset: the scene's frame size
    std::optional<bool> ply;                ///< unset: the scene's export setting
    std::optional<bool> csv;                ///< unset: the scene's export setting
    std::optional<bool> png;                ///< unset: the scene's export setting
    std::optional<bool> exr;                ///< unset: the scene's export setting
    std::optional<bool> vdb;                ///< unset: the scene's export setting
    std::optional<double> voxelSize;        ///< unset: the scene's, else one pixel
    /// Unset: the scene's video file name inside outputDir (none when it has none); "" = no video.
    std::optional<QString> videoPath;
    int threads = 0;   ///< renderer threads; 0 = one per core
    QString sceneName; ///< for the manifest, e.g. the document's file name
    /// The document's folder: a relative soundtrack (settings.audio.file) or sprite picture
    /// (settings.look.sprite.file) resolves against it
    /// (the editor's documents hold absolute names already). Default: the current folder.
    QDir baseDir;
};

/// The one mapping from a scene and a request to what render::ExportJob runs: output selection,
/// frame range, camera and look (with the sprite's picture, read here: a missing one throws
/// DocumentError), fps, and the manifest's scene name, hash and keyframe timings.
/// `keyswarm render` and the export dialog both use it, so the same choices write the same bytes.
render::ExportDef exportDefOf(const Scene& scene, const ExportRequest& request);

} // namespace ks::doc
