#include "document/migrations.h"

#include "document/document_error.h"
#include "document/fields/force_fields.h"
#include "document/fields/keyframe_fields.h"
#include "document/fields/settings_fields.h"
#include "document/fields/shape_fields.h"
#include "document/fields/source_fields.h"
#include "document/json_reading.h"
#include "document/scene_format.h"

#include <QJsonArray>

#include <cmath>

namespace ks::doc {

namespace {

QString L(const char* s)
{
    return QString::fromLatin1(s);
}

/// Takes the value at a dotted path ("hold.durationSeconds") out of `o`; Undefined when absent.
QJsonValue takeAt(QJsonObject& o, const QString& path)
{
    const qsizetype dot = path.indexOf(QLatin1Char('.'));
    if (dot < 0)
        return o.take(path);
    const QString head = path.left(dot);
    if (!o.value(head).isObject())
        return QJsonValue::Undefined;
    QJsonObject child = o.value(head).toObject();
    const QJsonValue v = takeAt(child, path.mid(dot + 1));
    o.insert(head, child);
    return v;
}

/// Puts `v` at a dotted path (view.center), making the objects on the way.
void insertAt(QJsonObject& o, const QString& path, const QJsonValue& v)
{
    const qsizetype dot = path.indexOf(QLatin1Char('.'));
    if (dot < 0) {
        o.insert(path, v);
        return;
    }
    const QString head = path.left(dot);
    QJsonObject child = o.value(head).toObject();
    insertAt(child, path.mid(dot + 1), v);
    o.insert(head, child);
}

/// Moves an old key's value to the field that replaces it (its key is the field table's), passing
/// numbers through `convert`. Non-numbers move unchanged: the reader reports them at the new path.
template <typename Convert>
void moveTo(QJsonObject& o, const char* oldPath, const FieldInfo& to, Convert convert)
{
    QJsonValue v = takeAt(o, L(oldPath));
    if (v.isUndefined())
        return;
    if (v.isDouble() && std::isfinite(v.toDouble()))
        v = convert(v.toDouble());
    insertAt(o, L(to.key), v);
}

void moveTo(QJsonObject& o, const char* oldPath, const FieldInfo& to)
{
    moveTo(o, oldPath, to, [](double x) { return x; });
}

template <typename F>
void forEachObject(QJsonObject& root, const char* key, F f)
{
    const QString k = L(key);
    if (!root.value(k).isArray())
        return;
    QJsonArray a = root.value(k).toArray();
    for (qsizetype i = 0; i < a.size(); ++i) {
        if (!a[i].isObject())
            continue;
        QJsonObject o = a[i].toObject();
        f(o);
        a[i] = o;
    }
    root.insert(k, a);
}

/// A version-0 number of the settings, or `fallback` where it is missing or out of range (the
/// reader reports it later; the conversion stays defined meanwhile).
double settingOr(const QJsonObject& settings, const FieldInfo& field, double fallback)
{
    const QJsonValue v = settings.value(QLatin1String(field.key));
    return v.isDouble() && v.toDouble() >= field.lo && v.toDouble() <= field.hi ? std::floor(v.toDouble()) : fallback;
}

} // namespace

QJsonObject migrateV0ToV1(QJsonObject root)
{
    // Version 0 counted time in seconds; version 1 counts frames on the step grid.
    QJsonObject settings = root.value(L(root_keys::kSettings)).toObject();
    const double fps = settingOr(settings, settings_fields::fps.info, 30.0);
    const double sub = settingOr(settings, settings_fields::substeps.info, 4.0);
    const auto toFrames = [&](double seconds) { return std::round(seconds * fps * sub) / sub; };

    if (root.value(L(root_keys::kSettings)).isObject()) {
        moveTo(settings, "durationSeconds", settings_fields::durationFrames.info,
               [&](double seconds) { return std::ceil(seconds * fps); });
        moveTo(settings, "viewCenter", settings_fields::viewCenter.info);
        moveTo(settings, "viewHeight", settings_fields::viewHeight.info);
        root.insert(L(root_keys::kSettings), settings);
    }
    forEachObject(root, root_keys::kSources, [&](QJsonObject& s) { moveTo(s, "startSeconds", source_fields::startFrame.info, toFrames); });
    forEachObject(root, root_keys::kForces, [&](QJsonObject& f) {
        moveTo(f, "startSeconds", force_fields::startFrame.info, toFrames);
        moveTo(f, "endSeconds", force_fields::endFrame.info, toFrames);
    });
    forEachObject(root, root_keys::kKeyframes, [&](QJsonObject& k) {
        moveTo(k, "activationSeconds", keyframe_fields::activation.info, toFrames);
        moveTo(k, "arrivalSeconds", keyframe_fields::arrival.info, toFrames);
        moveTo(k, "hold.durationSeconds", keyframe_fields::holdDuration.info, toFrames);
        moveTo(k, "target.snapshotSeconds", keyframe_fields::targetSnapshotFrame.info, toFrames);
    });
    root.insert(L(root_keys::kVersion), kVersion1);
    return root;
}

QJsonObject migrateV1ToV2(QJsonObject root)
{
    root.insert(L(root_keys::kVersion), kVersion2);
    return root;
}

QJsonObject migrateV2ToV3(QJsonObject root)
{
    // Drawn shapes' polygons become corner paths, one per ring; with holes the fill rule is
    // even-odd, so the area is the polygons' whichever way their rings turn. The polygons are
    // checked first with version 2's messages (shapes[0].polygons[0].outer: ...).
    const QString shapesKey = L(root_keys::kShapes);
    const QString polygonsKey = QStringLiteral("polygons");
    if (root.value(shapesKey).isArray()) {
        QJsonArray shapes = root.value(shapesKey).toArray();
        for (qsizetype i = 0; i < shapes.size(); ++i) {
            if (!shapes[i].isObject())
                continue;
            QJsonObject o = shapes[i].toObject();
            if (o.value(L(shape_fields::origin.info.key)) != QJsonValue(L("drawn")) || !o.contains(polygonsKey) ||
                o.contains(L(shape_fields::paths.info.key)))
                continue;
            const QString where = pathOf(pathAt(shapesKey, i), polygonsKey);
            Shape converted;
            converted.paths = geometry::pathsFrom(shape_fields::readLegacyPolygons(o.take(polygonsKey), where));
            o.insert(L(shape_fields::paths.info.key), shape_fields::paths.write(converted));
            if (converted.paths.rule == geometry::FillRule::EvenOdd)
                o.insert(L(shape_fields::fillRule.info.key), L("evenOdd"));
            shapes[i] = o;
        }
        root.insert(shapesKey, shapes);
    }
    root.insert(L(root_keys::kVersion), kVersion3);
    return root;
}

QJsonObject migrateToCurrent(QJsonObject root)
{
    using Migration = QJsonObject (*)(QJsonObject);
    // Index v holds the migration from version v to v + 1, in order.
    static constexpr Migration kMigrations[] = {&migrateV0ToV1, &migrateV1ToV2, &migrateV2ToV3};
    static_assert(std::size(kMigrations) == kCurrentVersion, "one migration per older version");

    const QJsonValue v = root.value(L(root_keys::kVersion));
    if (v.isUndefined())
        throw DocumentError(L(root_keys::kVersion), L("is missing"));
    if (!v.isDouble() || v.toDouble() != std::floor(v.toDouble()) || !std::isfinite(v.toDouble()))
        throw DocumentError(L(root_keys::kVersion), L("must be an integer"));
    const double version = v.toDouble();
    if (version < 0)
        throw DocumentError(L(root_keys::kVersion), QStringLiteral("must be >= 0 (got %1)").arg(version));
    if (version > kCurrentVersion)
        throw DocumentError(L(root_keys::kVersion), QStringLiteral("%1 is newer than this Keyswarm understands (%2); update "
                                                         "Keyswarm").arg(version).arg(kCurrentVersion));
    for (int from = static_cast<int>(version); from < kCurrentVersion; ++from)
        root = kMigrations[from](std::move(root));
    return root;
}

} // namespace ks::doc
