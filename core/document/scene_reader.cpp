#include "document/scene_reader.h"

#include "document/document_error.h"
#include "document/fields/common_fields.h"
#include "document/fields/field_json.h"
#include "document/fields/force_fields.h"
#include "document/fields/keyframe_fields.h"
#include "document/fields/obstacle_fields.h"
#include "document/fields/settings_fields.h"
#include "document/fields/shape_fields.h"
#include "document/fields/source_fields.h"
#include "document/json_reading.h"
#include "document/json_scan.h"
#include "document/limits.h"
#include "document/migrations.h"
#include "document/scene_format.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonParseError>
#include <QSet>

namespace ks::doc {

namespace {

QString L(const char* s)
{
    return QString::fromLatin1(s);
}

QString itemPath(const char* list, std::size_t i)
{
    return pathAt(L(list), static_cast<qsizetype>(i));
}

void checkUniqueIds(const Scene& scene)
{
    QSet<std::uint32_t> seen;
    auto check = [&](std::uint32_t id, const QString& path) {
        if (seen.contains(id))
            throw DocumentError(pathOf(path, QLatin1String(keys::id)),
                                QStringLiteral("%1 is used twice (ids are unique across sources, forces, "
                                               "shapes, keyframes and obstacles)").arg(id));
        seen.insert(id);
    };
    for (std::size_t i = 0; i < scene.sources.size(); ++i)
        check(scene.sources[i].def.id, itemPath(root_keys::kSources, i));
    for (std::size_t i = 0; i < scene.forces.size(); ++i)
        check(scene.forces[i].def.id, itemPath(root_keys::kForces, i));
    for (std::size_t i = 0; i < scene.shapes.size(); ++i)
        check(scene.shapes[i].id, itemPath(root_keys::kShapes, i));
    for (std::size_t i = 0; i < scene.keyframes.size(); ++i)
        check(scene.keyframes[i].id, itemPath(root_keys::kKeyframes, i));
    for (std::size_t i = 0; i < scene.obstacles.size(); ++i)
        check(scene.obstacles[i].def.id, itemPath(root_keys::kObstacles, i));
}

void checkShapeRef(const Scene& scene, std::uint32_t id, const QString& path, bool mustBeImage)
{
    const Shape* shape = scene.findShape(id);
    if (!shape)
        throw DocumentError(path, QStringLiteral("names no shape (%1)").arg(id));
    if (mustBeImage && shape->origin != ShapeOrigin::Image)
        throw DocumentError(path, QStringLiteral("shape %1 is not an image").arg(id));
}

Scene readRoot(const QJsonObject& raw)
{
    ObjectReader root(migrateToCurrent(raw), QString());
    root.string(L(root_keys::kFormat));
    root.integer(L(root_keys::kVersion), 0, kCurrentVersion);

    Scene scene;
    scene.settings = SceneReader::readSettings(root.object(L(root_keys::kSettings)).json(), L(root_keys::kSettings));

    auto readList = [&](const char* key, auto readOne) {
        const QString k = L(key);
        if (const auto a = root.optionalArray(k, kMaxItems)) {
            for (qsizetype i = 0; i < a->size(); ++i) {
                const QString p = pathAt(k, i);
                if (!(*a)[i].isObject())
                    throw DocumentError(p, L("must be an object"));
                readOne((*a)[i].toObject(), p);
            }
        }
    };
    readList(root_keys::kSources, [&](const QJsonObject& o, const QString& p) {
        scene.sources.push_back(SceneReader::readSource(o, p, scene.settings));
    });
    readList(root_keys::kForces, [&](const QJsonObject& o, const QString& p) {
        scene.forces.push_back(SceneReader::readForce(o, p, scene.settings));
    });
    readList(root_keys::kShapes, [&](const QJsonObject& o, const QString& p) {
        scene.shapes.push_back(SceneReader::readShape(o, p));
    });
    readList(root_keys::kKeyframes, [&](const QJsonObject& o, const QString& p) {
        scene.keyframes.push_back(SceneReader::readKeyframe(o, p, scene.settings));
    });
    readList(root_keys::kObstacles, [&](const QJsonObject& o, const QString& p) {
        scene.obstacles.push_back(SceneReader::readObstacle(o, p));
    });
    if (const auto e = root.optionalObject(L(root_keys::kExport)))
        scene.exportSettings = SceneReader::readExportSettings(e->json(), L(root_keys::kExport));
    root.finish();
    SceneReader::validateScene(scene);
    return scene;
}

} // namespace

Settings SceneReader::readSettings(const QJsonObject& json, const QString& path)
{
    return settings_fields::read(json, path);
}

ExportSettings SceneReader::readExportSettings(const QJsonObject& json, const QString& path)
{
    return export_fields::read(json, path);
}

Source SceneReader::readSource(const QJsonObject& json, const QString& path, const Settings& settings)
{
    return source_fields::read(json, path, settings);
}

Force SceneReader::readForce(const QJsonObject& json, const QString& path, const Settings& settings)
{
    return force_fields::read(json, path, settings);
}

Shape SceneReader::readShape(const QJsonObject& json, const QString& path)
{
    return shape_fields::read(json, path);
}

Keyframe SceneReader::readKeyframe(const QJsonObject& json, const QString& path, const Settings& settings)
{
    return keyframe_fields::read(json, path, settings);
}

Obstacle SceneReader::readObstacle(const QJsonObject& json, const QString& path)
{
    return obstacle_fields::read(json, path);
}

void SceneReader::validateScene(const Scene& scene)
{
    for (const auto& [list, size] :
         {std::pair{root_keys::kSources, scene.sources.size()}, {root_keys::kForces, scene.forces.size()},
          {root_keys::kShapes, scene.shapes.size()}, {root_keys::kKeyframes, scene.keyframes.size()},
          {root_keys::kObstacles, scene.obstacles.size()}})
        if (size > static_cast<std::size_t>(kMaxItems))
            throw DocumentError(L(list), QStringLiteral("has too many items (%1 > %2)").arg(size).arg(kMaxItems));
    checkUniqueIds(scene);

    std::int64_t particles = 0;
    for (std::size_t i = 0; i < scene.sources.size(); ++i) {
        const Source& s = scene.sources[i];
        const QString p = itemPath(root_keys::kSources, i);
        if (s.fromShape)
            checkShapeRef(scene, *s.fromShape, pathOf(p, source_fields::fromShape.info), false);
        const std::int64_t n = s.def.shape == sim::SourceShape::Points && !s.fromShape
            ? static_cast<std::int64_t>(s.def.points.size())
            : static_cast<std::int64_t>(s.def.count);
        particles += n;
        if (particles > kMaxParticles)
            throw DocumentError(pathOf(p, source_fields::count.info),
                                QStringLiteral("brings the scene over %1 particles").arg(kMaxParticles));
        if (s.startFrame >= static_cast<double>(scene.settings.durationFrames))
            throw DocumentError(pathOf(p, source_fields::startFrame.info),
                                L("is after the end of the scene (settings.durationFrames)"));
    }
    for (std::size_t i = 0; i < scene.keyframes.size(); ++i) {
        namespace kf = keyframe_fields;
        const Keyframe& k = scene.keyframes[i];
        const QString p = itemPath(root_keys::kKeyframes, i);
        if (kf::targetShape.appliesTo(k))
            checkShapeRef(scene, k.target.shape, pathOf(p, kf::targetShape.info), k.target.kind == TargetKind::Image);
        if (kf::targetMorphFrom.appliesTo(k) && k.target.morphFrom)
            checkShapeRef(scene, *k.target.morphFrom, pathOf(p, kf::targetMorphFrom.info), false);
        if (kf::colorsFromImage.appliesTo(k) && k.colorsFromImage)
            checkShapeRef(scene, *k.colorsFromImage, pathOf(p, kf::colorsFromImage.info), true);
        if (kf::densityAreas.appliesTo(k))
            for (std::size_t a = 0; a < k.density.areas.size(); ++a)
                if (kf::areaShape.appliesTo(k.density.areas[a]))
                    checkShapeRef(scene, k.density.areas[a].shape,
                                  pathOf(pathAt(pathOf(p, kf::densityAreas.info), static_cast<qsizetype>(a)),
                                         kf::areaShape.info),
                                  false);
        if (kf::selectionGroup.appliesTo(k) && !scene.findSource(k.selection.group))
            throw DocumentError(pathOf(p, kf::selectionGroup.info),
                                QStringLiteral("names no source (%1)").arg(k.selection.group));
    }
    for (std::size_t i = 0; i < scene.obstacles.size(); ++i)
        if (const auto& shape = scene.obstacles[i].fromShape)
            checkShapeRef(scene, *shape, pathOf(itemPath(root_keys::kObstacles, i), obstacle_fields::fromShape.info),
                          false);
    const auto& e = scene.exportSettings;
    const QString ep = L(root_keys::kExport);
    if (e.lastFrame && *e.lastFrame >= scene.settings.durationFrames)
        throw DocumentError(pathOf(ep, export_fields::lastFrame.info), L("is beyond the end of the scene (settings.durationFrames)"));
    if (e.firstFrame && *e.firstFrame >= scene.settings.durationFrames)
        throw DocumentError(pathOf(ep, export_fields::firstFrame.info), L("is beyond the end of the scene (settings.durationFrames)"));
}

Scene SceneReader::read(const QByteArray& json)
{
    if (json.size() > kMaxFileBytes)
        throw DocumentError(QString(), QStringLiteral("document is too large (%1 bytes > %2)").arg(json.size()).arg(kMaxFileBytes));
    scanJson(json);
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &error);
    if (error.error != QJsonParseError::NoError)
        throw DocumentError(QString(), QStringLiteral("not valid JSON at offset %1: %2").arg(error.offset).arg(error.errorString()));
    if (!doc.isObject())
        throw DocumentError(QString(), L("not a keyswarm document (the top level must be a JSON object)"));
    const QJsonObject root = doc.object();
    if (root.value(L(root_keys::kFormat)) != QJsonValue(L(kFormatName)))
        throw DocumentError(L(root_keys::kFormat), QStringLiteral("must be \"%1\"").arg(L(kFormatName)));
    return readRoot(root);
}

Scene SceneReader::readFile(const QString& path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        throw DocumentError(QString(), QStringLiteral("%1: cannot open (%2)").arg(path, file.errorString()));
    if (file.size() > kMaxFileBytes)
        throw DocumentError(QString(), QStringLiteral("%1: too large (%2 bytes > %3)").arg(path).arg(file.size()).arg(kMaxFileBytes));
    return read(file.readAll());
}

} // namespace ks::doc
