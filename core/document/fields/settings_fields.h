#pragma once

#include "document/fields/field.h"
#include "document/scene.h"
#include "render/camera_path.h"

#include <QJsonObject>

namespace ks::doc::settings_fields {

/// The scene settings' fields (frame rate, steps, frame, view, look).
std::span<const Field<Settings>* const> all();
extern const Field<Settings> durationFrames;
/// Fields migrations and the editor reach by name.
extern const Field<Settings> fps;
extern const Field<Settings> substeps;
extern const Field<Settings> viewCenter;
extern const Field<Settings> viewHeight;
/// The look fields an export evaluates per frame when animated (issue 25).
extern const Field<Settings> exposure;
/// The soundtrack (issue 28).
extern const Field<Settings> audioFile;
/// The analysis's band cut-offs (Hz): the sound driver dialog edits them too.
extern const Field<Settings> audioLowHz;
extern const Field<Settings> audioHighHz;
extern const Field<Settings> sizeMultiplier;
/// The 3D render camera: the position sets it (unset: the 2D camera); the others apply once set.
extern const Field<Settings> cameraPosition;
extern const Field<Settings> cameraTarget;
extern const Field<Settings> cameraUp;
extern const Field<Settings> cameraProjection;
extern const Field<Settings> cameraFov;
extern const Field<Settings> cameraOrthoHeight;
/// The camera move of documents written before issue 25 (a list of render::CameraKey), and the
/// fields of one key: read, migrated to the camera fields' animations, never written.
extern const Field<Settings> cameraKeys;
std::span<const Field<render::CameraKey>* const> cameraKeyFields();
/// The camera's animatable fields and the render::CameraMotion member each one's animation is.
struct CameraMotionField
{
    const Field<Settings>* field;
    std::optional<sim::Animation> render::CameraMotion::*member;
};
std::span<const CameraMotionField> cameraMotionFields();
/// The camera move of `settings`: its animated camera fields (empty without a camera).
render::CameraMotion cameraMotionOf(const Settings& settings);
/// Sets each animated camera field's plain value to its first key's (what a file read gives).
void keepCameraPlainValues(Settings& settings);
/// The timeline's markers (a list of Marker) and the fields of one; the saved in/out play range.
extern const Field<Settings> markers;
std::span<const Field<Marker>* const> markerFields();
extern const Field<Settings> playIn;
extern const Field<Settings> playOut;
/// The volumetric look's lights (a list of render::Light), and the fields of one light.
extern const Field<Settings> lights;
std::span<const Field<render::Light>* const> lightFields();

/// The sprite: its kind, and the picture of an image sprite (a file, or embedded bytes).
extern const Field<Settings> spriteKind;
extern const Field<Settings> spriteFile;
extern const Field<Settings> spriteData;

Settings read(const QJsonObject& json, const QString& path);
QJsonObject write(const Settings& settings);
void check(const Settings& settings, const QString& path);

} // namespace ks::doc::settings_fields

namespace ks::doc::export_fields {

/// What `keyswarm render` and the export dialog produce by default.
std::span<const Field<ExportSettings>* const> all();
extern const Field<ExportSettings> firstFrame;
extern const Field<ExportSettings> lastFrame;

ExportSettings read(const QJsonObject& json, const QString& path);
QJsonObject write(const ExportSettings& settings);
void check(const ExportSettings& settings, const QString& path);

} // namespace ks::doc::export_fields
