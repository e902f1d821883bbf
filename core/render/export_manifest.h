#pragma once

#include "render/camera.h"
#include "render/camera_motion.h"
#include "render/render_settings.h"

#include <QByteArray>
#include <QJsonObject>
#include <QString>
#include <cstdint>
#include <optional>
#include <vector>

namespace ks::render {

/// One exported frame: its number and the files written for it (relative to the manifest,
/// empty when that output was not selected).
struct ManifestFrame
{
    std::int64_t frame = 0;
    QString png;
    QString ply;
    QString csv;
    std::uint64_t particleCount = 0;
    // After particleCount, so aggregate initialisers written before them still mean the same.
    QString exr{}; ///< linear half-float RGBA image
    QString vdb{}; ///< OpenVDB volume (grids `density`, `Cd`)
    /// The 3D camera of this frame when the camera moves (ExportDef::cameraMotion).
    std::optional<Camera3D> view3d{};
};

/// A keyframe's timing as the export saw it, given as plain data by the caller.
struct ManifestKeyframe
{
    QString id;
    QString name;
    QString kind; ///< e.g. "position", "density", "boundary"
    std::int64_t activationFrame = 0;
    std::int64_t arrivalFrame = 0;
};

/// `manifest.json` beside the frames: what was exported, from which scene, and — when an export
/// was interrupted — where it stopped, so a later run can tell whole output from missing output.
struct ExportManifest
{
    /// Bumped whenever a field changes meaning.
    static constexpr int kVersion = 1;
    /// What fromJson accepts: the ranges an export writes (ExportDef::validate; the command line's
    /// largest frame number).
    static constexpr int kMaxFps = 1000;
    static constexpr std::int64_t kMaxFrameNumber = 1'000'000;

    QString generator; ///< e.g. "Keyswarm 0.1.0"
    QString scene;     ///< the document's file name, if any
    QString sceneHash; ///< see hashScene()
    int fps = 30;
    int width = 0;
    int height = 0;
    std::int64_t firstFrame = 0; ///< requested range, inclusive
    std::int64_t lastFrame = 0;
    std::uint64_t particleCount = 0; ///< at the last frame written
    std::vector<ManifestFrame> frames;
    std::vector<ManifestKeyframe> keyframes;
    QString video; ///< preview video file, if any
    /// The document's soundtrack (issue 28), muxed into an .mp4 video and, video or not, what
    /// `render --from-cache --video` muxes: the file (resolved against the document's folder;
    /// a relative name is taken against the manifest's folder), the frame of the shot at which it
    /// starts, and its gain; empty: no sound. Written as "audio": {file, offsetFrames, gain}.
    QString audioFile;
    std::int64_t audioOffsetFrames = 0;
    double audioGain = 1.0;
    /// The camera and the look (threads aside) the frames were drawn with, so that
    /// `keyswarm render --from-cache` can draw them again from the PLY files without the document.
    /// Absent in manifests written before they were recorded.
    std::optional<Camera> camera;
    std::optional<RenderSettings> look;
    /// The document's camera move ("cameraMotion", render/camera_motion_json.h), so that motion
    /// blur evaluates the same camera at sub-frame times from the cache; empty when the camera
    /// holds still. A manifest written before issue 25 recorded "cameraKeys" (render::CameraKey):
    /// read as the same move (render::cameraMotionOf).
    CameraMotion cameraMotion;
    /// Edge of the VDB files' voxels in scene units; set when VDB files were written.
    std::optional<double> voxelSize;
    bool complete = false;
    /// First frame not written when the export stopped early, and why ("cancelled", an error).
    std::optional<std::int64_t> stoppedAtFrame;
    QString stopReason;

    QJsonObject toJson() const;
    /// Parses what toJson wrote; nothing (and a message naming the field) on malformed input.
    static std::optional<ExportManifest> fromJson(const QJsonObject& json, QString* error = nullptr);

    /// Writes `path` atomically, indented JSON; false with a message naming the file on failure.
    bool write(const QString& path, QString* error = nullptr) const;

    /// "sha256:<hex>" of a scene's canonical bytes (e.g. its saved JSON).
    static QString hashScene(const QByteArray& sceneBytes);
};

} // namespace ks::render
