#include "document/scene_writer.h"

#include "document/document_error.h"
#include "document/fields/force_fields.h"
#include "document/fields/keyframe_fields.h"
#include "document/fields/obstacle_fields.h"
#include "document/fields/settings_fields.h"
#include "document/fields/shape_fields.h"
#include "document/fields/source_fields.h"
#include "document/scene_format.h"

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSaveFile>

namespace ks::doc {

namespace {

QString L(const char* s)
{
    return QString::fromLatin1(s);
}

} // namespace

QJsonObject SceneWriter::settingsJson(const Settings& s)
{
    return settings_fields::write(s);
}

QJsonObject SceneWriter::exportSettingsJson(const ExportSettings& e)
{
    return export_fields::write(e);
}

QJsonObject SceneWriter::sourceJson(const Source& s)
{
    return source_fields::write(s);
}

QJsonObject SceneWriter::forceJson(const Force& f)
{
    return force_fields::write(f);
}

QJsonObject SceneWriter::shapeJson(const Shape& s)
{
    return shape_fields::write(s);
}

QJsonObject SceneWriter::keyframeJson(const Keyframe& k)
{
    return keyframe_fields::write(k);
}

QJsonObject SceneWriter::obstacleJson(const Obstacle& o)
{
    return obstacle_fields::write(o);
}

QJsonObject SceneWriter::sceneJson(const Scene& scene)
{
    QJsonObject root;
    root.insert(L(root_keys::kFormat), L(kFormatName));
    root.insert(L(root_keys::kVersion), kCurrentVersion);
    root.insert(L(root_keys::kSettings), settingsJson(scene.settings));
    auto list = [&](const char* key, const auto& items, auto toJson) {
        if (items.empty())
            return;
        QJsonArray a;
        for (const auto& item : items)
            a.append(toJson(item));
        root.insert(L(key), a);
    };
    list(root_keys::kSources, scene.sources, &SceneWriter::sourceJson);
    list(root_keys::kForces, scene.forces, &SceneWriter::forceJson);
    list(root_keys::kShapes, scene.shapes, &SceneWriter::shapeJson);
    list(root_keys::kKeyframes, scene.keyframes, &SceneWriter::keyframeJson);
    list(root_keys::kObstacles, scene.obstacles, &SceneWriter::obstacleJson);
    if (const QJsonObject e = exportSettingsJson(scene.exportSettings); !e.isEmpty())
        root.insert(L(root_keys::kExport), e);
    return root;
}

QByteArray SceneWriter::write(const Scene& scene)
{
    return QJsonDocument(sceneJson(scene)).toJson(QJsonDocument::Indented);
}

void SceneWriter::writeFile(const Scene& scene, const QString& path)
{
    const QByteArray bytes = write(scene);
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        throw DocumentError(QString(), QStringLiteral("%1: cannot write (%2)").arg(path, file.errorString()));
    // QSaveFile buffers: a failing write (disk full, file size limit) may only surface at flush,
    // and Qt 6.4 then still commits the short file over the old one. Flush and check first.
    if (file.write(bytes) != bytes.size() || !file.flush() || file.error() != QFileDevice::NoError) {
        const QString why = file.errorString();
        file.cancelWriting();
        file.commit(); // with writing cancelled this only removes the temporary file
        throw DocumentError(QString(), QStringLiteral("%1: write failed (%2)").arg(path, why));
    }
    if (!file.commit())
        throw DocumentError(QString(), QStringLiteral("%1: could not save (%2)").arg(path, file.errorString()));
}

} // namespace ks::doc
