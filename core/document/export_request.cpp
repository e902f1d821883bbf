#include "document/export_request.h"

#include "document/fields/settings_fields.h"
#include "document/scene_format.h"
#include "document/soundtrack.h"
#include "audio/audio_decoder.h"
#include "audio/audio_error.h"
#include "document/document_error.h"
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
    def.render = renderSettingsOf(settings);
    def.render.sprite.image = loadSpriteImage(settings, request.baseDir);
    // The animated look (issue 25), evaluated per frame by the export; a driven one (issue 28)
    // baked from the soundtrack.
    Soundtrack soundtrack(settings, request.baseDir);
    const QString settingsPath = QLatin1String(root_keys::kSettings) + QLatin1Char('.');
    if (const auto it = settings.animations.find(settings_fields::exposure.info.key); it != settings.animations.end())
        def.exposureCurve = soundtrack.resolve(it->second, settingsPath + QLatin1String(it->first.c_str()));
    if (const auto it = settings.animations.find(settings_fields::sizeMultiplier.info.key); it != settings.animations.end())
        def.sizeMultiplierCurve = soundtrack.resolve(it->second, settingsPath + QLatin1String(it->first.c_str()));
    // The moving camera (issue 25), evaluated per frame and sub-frame as the look is.
    const render::CameraMotion motion = settings_fields::cameraMotionOf(settings);
    for (const settings_fields::CameraMotionField& m : settings_fields::cameraMotionFields())
        if (const std::optional<sim::Animation>& animation = motion.*m.member)
            def.cameraMotion.*m.member =
                soundtrack.resolve(*animation, settingsPath + QLatin1String(m.field->info.key));
    def.render.threads = request.threads > 0 ? request.threads : std::max(1, QThread::idealThreadCount());
    def.fps = settings.fps;
    // The soundtrack (issue 28) goes into an MP4 and into the manifest, so that a render from the
    // cache muxes it too. Checked when muxed, so a missing or damaged file is the document's error
    // before any frame is drawn; without a video the sound is not needed.
    if (!settings.audioFile.isEmpty()) {
        def.audioFile = soundtrackPath(settings, request.baseDir);
        def.audioOffsetFrames = settings.audioOffsetFrames;
        def.audioGain = settings.audioGain;
    }
    if (!def.audioFile.isEmpty() && def.videoPath.endsWith(QLatin1String(".mp4"), Qt::CaseInsensitive)) {
        try {
            audio::probeAudio(def.audioFile);
        } catch (const audio::AudioError& e) {
            throw DocumentError(QLatin1String(root_keys::kSettings) + QLatin1Char('.') +
                                    QLatin1String(settings_fields::audioFile.info.key),
                                QString::fromUtf8(e.what()));
        }
    }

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
