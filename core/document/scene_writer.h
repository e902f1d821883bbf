#pragma once

#include "document/scene.h"

#include <QByteArray>
#include <QJsonObject>
#include <QString>

namespace ks::doc {

/// Writes a Scene as .keyswarm JSON (kCurrentVersion). The output is canonical: the same scene
/// always gives the same bytes, so load -> save -> load -> save is byte-identical.
class SceneWriter
{
public:
    static QByteArray write(const Scene& scene);
    /// Atomic save through QSaveFile: the old file stays intact when anything fails. Throws
    /// DocumentError naming the file.
    static void writeFile(const Scene& scene, const QString& path);

    /// One item's JSON object (the inverse of SceneReader's item readers).
    static QJsonObject shapeJson(const Shape& shape);
    static QJsonObject sourceJson(const Source& source);
    static QJsonObject forceJson(const Force& force);
    static QJsonObject keyframeJson(const Keyframe& keyframe);
    static QJsonObject obstacleJson(const Obstacle& obstacle);
    static QJsonObject settingsJson(const Settings& settings);
    static QJsonObject exportSettingsJson(const ExportSettings& settings);
    static QJsonObject sceneJson(const Scene& scene);
};

} // namespace ks::doc
