#include "document/export_request.h"

#include "document/fields/settings_fields.h"
#include "document/scene_enums.h"
#include "document/scene_writer.h"
#include "document/sprite_asset.h"
#include "render/export_manifest.h"
#include "version.h"

#include <QDir>
#include <QThread>
#include <algorithm>
#include <cmath>

namespace ks::doc {

render::ExportDef exportDefOf(const Scene& scene, const ExportRequest& request)
{
    render::ExportDef def;
    def.outputDir = request.outputDir;
    def.png = request.png.value_or(scene.exportSettings.png);
    def.ply = request.ply.value_or(scene.exportSettings.ply);
    def.csv = request.csv.value_or(scene.exportSettings.csv);
    def.exr = request.exr.value_or(scene.exportSettings.exr);
    def.vdb = request.vdb.value_or(scene.exportSettings.vdb);
    def.voxelSize = request.voxelSize.value_or(scene.exportSettings.voxelSize.value_or(0.0));
    if (request.videoPath)
        def.videoPath = *request.videoPath;
    else if (!scene.exportSettings.video.isEmpty())
        def.videoPath = QDir(request.outputDir).filePath(scene.exportSettings.video);

    const std::int64_t lastSceneFrame = scene.settings.durationFrames - 1;
    def.firstFrame = request.firstFrame.value_or(scene.exportSettings.firstFrame.value_or(0));
    def.lastFrame = request.lastFrame.value_or(
        std::min(scene.exportSettings.lastFrame.value_or(lastSceneFrame), lastSceneFrame));

    Settings settings = scene.settings;
    if (request.size) {
        settings.width = request.size->width();
        settings.height = request.size->height();
    }
    def.camera = cameraOf(settings);
    if (settings.camera)
        def.cameraKeys = settings.cameraKeys;
    def.render = renderSettingsOf(settings);
    def.render.sprite.image =
        loadSpriteImage(settings, request.assetDir.isEmpty() ? QDir::current() : QDir(request.assetDir));
    // The animated look (issue 25), evaluated per frame by the export.
    if (const auto it = settings.animations.find(settings_fields::exposure.info.key); it != settings.animations.end())
        def.exposureCurve = it->second;
    if (const auto it = settings.animations.find(settings_fields::sizeMultiplier.info.key); it != settings.animations.end())
        def.sizeMultiplierCurve = it->second;
    def.render.threads = request.threads > 0 ? request.threads : std::max(1, QThread::idealThreadCount());
    def.fps = settings.fps;

    def.generator = QStringLiteral("Keyswarm ") + versionString();
    def.sceneName = request.sceneName;
    def.sceneHash = render::ExportManifest::hashScene(SceneWriter::write(scene));
    for (const Keyframe& k : scene.keyframes) {
        render::ManifestKeyframe mk;
        mk.id = QString::number(k.id);
        mk.name = QString::fromStdString(k.name);
        mk.kind = enumName(keyframeKindNames(), k.kind);
        mk.activationFrame = static_cast<std::int64_t>(std::llround(k.activation));
        mk.arrivalFrame = static_cast<std::int64_t>(std::llround(k.arrival));
        def.keyframes.push_back(mk);
    }
    return def;
}

} // namespace ks::doc
