#pragma once

#include "render/camera_motion.h"

#include <QJsonObject>
#include <QString>

namespace ks::render {

/// A camera move in an export manifest ("cameraMotion"), so that `render --from-cache` and
/// motion blur evaluate the same camera at every instant: each animated field as in the document,
/// `{ "keys": [ { "frame", "value", "interpolation", "in", "out" } ] }` (all written).
QJsonObject cameraMotionToJson(const CameraMotion& motion);
/// Reads what cameraMotionToJson wrote; false with "<where>position.keys[2].frame: ..." in
/// `error` for anything else.
bool cameraMotionFromJson(const QJsonObject& json, const QString& where, CameraMotion& motion,
                          QString* error);

} // namespace ks::render
