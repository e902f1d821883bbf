#pragma once

#include "document/scene.h"

#include <QByteArray>
#include <QJsonObject>
#include <QString>

namespace ks::doc {

/// Reads .keyswarm JSON into a Scene. Everything is validated and the first problem is thrown as
/// a DocumentError with its JSON path: wrong types, missing fields, unknown enum strings,
/// non-finite or out-of-range numbers, negative or off-grid frames, unknown shape/source ids,
/// duplicate ids, sizes beyond limits.h. Older versions are migrated first (migrations.h).
class SceneReader
{
public:
    /// Parses and validates a whole document.
    static Scene read(const QByteArray& json);
    /// Reads the file (refusing files larger than kMaxFileBytes); errors mention the file name.
    static Scene readFile(const QString& path);

    /// One item from its JSON object, validated as the reader would at `path` (e.g. "shapes[3]").
    /// The editor's SetValue command uses these to apply a property edit with full validation.
    static Shape readShape(const QJsonObject& json, const QString& path);
    static Source readSource(const QJsonObject& json, const QString& path, const Settings& settings);
    static Force readForce(const QJsonObject& json, const QString& path, const Settings& settings);
    static Keyframe readKeyframe(const QJsonObject& json, const QString& path, const Settings& settings);
    static Obstacle readObstacle(const QJsonObject& json, const QString& path);
    static Settings readSettings(const QJsonObject& json, const QString& path);
    static ExportSettings readExportSettings(const QJsonObject& json, const QString& path);

    /// Cross-item checks (unique ids, references to existing shapes/sources, item limits, frame
    /// range): the part of validation that needs the whole scene.
    static void validateScene(const Scene& scene);
};

} // namespace ks::doc
