#include "document/item_json.h"

#include "document/document_error.h"
#include "document/scene_format.h"
#include "document/scene_reader.h"
#include "document/scene_writer.h"

#include <QJsonArray>
#include <QJsonDocument>

namespace ks::doc {

QByteArray writeItemJson(const Item& item)
{
    const auto [key, json] = std::visit(
        [](const auto& x) -> std::pair<const char*, QJsonObject> {
            using T = std::decay_t<decltype(x)>;
            if constexpr (std::is_same_v<T, Source>)
                return {root_keys::kSources, SceneWriter::sourceJson(x)};
            else if constexpr (std::is_same_v<T, Force>)
                return {root_keys::kForces, SceneWriter::forceJson(x)};
            else if constexpr (std::is_same_v<T, Shape>)
                return {root_keys::kShapes, SceneWriter::shapeJson(x)};
            else if constexpr (std::is_same_v<T, Keyframe>)
                return {root_keys::kKeyframes, SceneWriter::keyframeJson(x)};
            else
                return {root_keys::kObstacles, SceneWriter::obstacleJson(x)};
        },
        item);
    QJsonObject fragment;
    fragment.insert(QLatin1String(key), QJsonArray{json});
    return QJsonDocument(fragment).toJson(QJsonDocument::Compact);
}

Item readItemJson(const QByteArray& json, const Settings& settings)
{
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &error);
    if (!doc.isObject())
        throw DocumentError(QString(), QStringLiteral("not an item: %1").arg(error.errorString()));
    const QJsonObject fragment = doc.object();
    if (fragment.size() != 1)
        throw DocumentError(QString(), QStringLiteral("not an item: expected one list of one item"));
    const QString key = fragment.begin().key();
    const QJsonArray list = fragment.begin().value().toArray();
    if (list.size() != 1 || !list.first().isObject())
        throw DocumentError(key, QStringLiteral("expected one item"));
    const QJsonObject o = list.first().toObject();
    const QString path = key + QStringLiteral("[0]");
    if (key == QLatin1String(root_keys::kSources))
        return SceneReader::readSource(o, path, settings);
    if (key == QLatin1String(root_keys::kForces))
        return SceneReader::readForce(o, path, settings);
    if (key == QLatin1String(root_keys::kShapes))
        return SceneReader::readShape(o, path);
    if (key == QLatin1String(root_keys::kKeyframes))
        return SceneReader::readKeyframe(o, path, settings);
    if (key == QLatin1String(root_keys::kObstacles))
        return SceneReader::readObstacle(o, path);
    throw DocumentError(key, QStringLiteral("not a list of items"));
}

} // namespace ks::doc
