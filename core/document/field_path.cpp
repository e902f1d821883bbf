#include "document/field_path.h"

#include "document/document_error.h"
#include "document/fields/common_fields.h"
#include "document/fields/field_json.h"
#include "document/fields/item_fields.h"
#include "document/json_reading.h"
#include "document/scene_enums.h"
#include "document/scene_format.h"
#include "document/scene_reader.h"
#include "document/scene_writer.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>

namespace ks::doc {

namespace {

template <typename Fn>
decltype(auto) withList(Scene& scene, ItemKind kind, Fn&& fn)
{
    switch (kind) {
    case ItemKind::Source: return fn(scene.sources);
    case ItemKind::Force: return fn(scene.forces);
    case ItemKind::Shape: return fn(scene.shapes);
    case ItemKind::Keyframe: return fn(scene.keyframes);
    case ItemKind::Obstacle: return fn(scene.obstacles);
    case ItemKind::Settings:
    case ItemKind::ExportSettings: break;
    }
    throw DocumentError(listName(kind), QStringLiteral("is not a list of items"));
}

std::uint32_t idOfItem(const Source& x) { return x.def.id; }
std::uint32_t idOfItem(const Force& x) { return x.def.id; }
std::uint32_t idOfItem(const Shape& x) { return x.id; }
std::uint32_t idOfItem(const Keyframe& x) { return x.id; }
std::uint32_t idOfItem(const Obstacle& x) { return x.def.id; }
const std::string& nameOfItem(const Source& x) { return x.def.name; }
const std::string& nameOfItem(const Force& x) { return x.def.name; }
const std::string& nameOfItem(const Shape& x) { return x.name; }
const std::string& nameOfItem(const Keyframe& x) { return x.name; }
const std::string& nameOfItem(const Obstacle& x) { return x.def.name; }

bool isList(ItemKind kind)
{
    return kind != ItemKind::Settings && kind != ItemKind::ExportSettings;
}

/// The kind's name of an item, where items have one that scripts select by (forces, obstacles).
template <typename T>
std::optional<QString> kindName(const T& item)
{
    if constexpr (std::is_same_v<T, Force>)
        return enumName(forceKindNames(), item.def.kind);
    else if constexpr (std::is_same_v<T, Keyframe>)
        return enumName(keyframeKindNames(), item.kind);
    else
        return std::nullopt;
}

bool isCustom(const FieldInfo& field)
{
    return field.type == FieldType::Custom;
}

QJsonValue valueAtKeys(QJsonValue v, const QStringList& keys)
{
    for (const QString& k : keys) {
        if (!v.isObject())
            return QJsonValue::Undefined;
        v = v.toObject().value(k);
    }
    return v;
}

/// The item's object inside a whole scene's JSON, by its index in the list.

} // namespace

QString listName(ItemKind kind)
{
    switch (kind) {
    case ItemKind::Settings: return QLatin1String(root_keys::kSettings);
    case ItemKind::ExportSettings: return QLatin1String(root_keys::kExport);
    case ItemKind::Source: return QLatin1String(root_keys::kSources);
    case ItemKind::Force: return QLatin1String(root_keys::kForces);
    case ItemKind::Shape: return QLatin1String(root_keys::kShapes);
    case ItemKind::Keyframe: return QLatin1String(root_keys::kKeyframes);
    case ItemKind::Obstacle: return QLatin1String(root_keys::kObstacles);
    }
    return {};
}

std::optional<ItemKind> kindOfList(const QString& name)
{
    for (ItemKind k : {ItemKind::Settings, ItemKind::ExportSettings, ItemKind::Source, ItemKind::Force,
                       ItemKind::Shape, ItemKind::Keyframe, ItemKind::Obstacle})
        if (listName(k) == name)
            return k;
    return std::nullopt;
}

std::uint32_t findItem(const Scene& scene, ItemKind kind, const QString& selector)
{
    const QString where = QStringLiteral("%1[%2]").arg(listName(kind), selector);
    return withList(const_cast<Scene&>(scene), kind, [&](const auto& items) -> std::uint32_t {
        bool isNumber = false;
        const qulonglong id = selector.toULongLong(&isNumber);
        if (isNumber) {
            for (const auto& item : items)
                if (idOfItem(item) == id)
                    return idOfItem(item);
            throw DocumentError(where, QStringLiteral("no item has id %1").arg(selector));
        }
        const std::string name = selector.toStdString();
        for (const auto& item : items)
            if (nameOfItem(item) == name)
                return idOfItem(item);
        std::optional<std::uint32_t> byKind;
        int matches = 0;
        for (const auto& item : items)
            if (const auto k = kindName(item); k && *k == selector) {
                byKind = idOfItem(item);
                ++matches;
            }
        if (matches == 1)
            return *byKind;
        if (matches > 1)
            throw DocumentError(where, QStringLiteral("%1 items are of kind \"%2\": name one by its name or id")
                                           .arg(matches)
                                           .arg(selector));
        QStringList names;
        for (const auto& item : items)
            names << (nameOfItem(item).empty() ? QString::number(idOfItem(item)) : QString::fromStdString(nameOfItem(item)));
        throw DocumentError(where, QStringLiteral("no item is named \"%1\" (there are: %2)")
                                       .arg(selector, names.isEmpty() ? QStringLiteral("none") : names.join(QStringLiteral(", "))));
    });
}

QString fieldJsonPath(const Scene& scene, ItemKind kind, std::uint32_t id, const FieldInfo& field)
{
    return pathOf(itemPath(scene, kind, id), QString::fromLatin1(field.key));
}

FieldAddress resolveFieldPath(const Scene& scene, const QString& path)
{
    FieldAddress out;
    QString rest = path.trimmed();
    const qsizetype bracket = rest.indexOf(QLatin1Char('['));
    const qsizetype firstDot = rest.indexOf(QLatin1Char('.'));
    QString list;
    if (bracket >= 0 && (firstDot < 0 || bracket < firstDot)) {
        list = rest.left(bracket);
        const qsizetype close = rest.indexOf(QLatin1Char(']'), bracket);
        if (close < 0)
            throw DocumentError(path, QStringLiteral("unclosed [ (expected e.g. forces[turbulence].strength)"));
        const std::optional<ItemKind> kind = kindOfList(list);
        if (!kind || !isList(*kind))
            throw DocumentError(path, QStringLiteral("unknown list \"%1\" (expected sources, forces, shapes, "
                                                     "keyframes or obstacles)")
                                          .arg(list));
        out.kind = *kind;
        out.id = findItem(scene, *kind, rest.mid(bracket + 1, close - bracket - 1));
        rest = rest.mid(close + 1);
        if (!rest.startsWith(QLatin1Char('.')) || rest.size() < 2)
            throw DocumentError(path, QStringLiteral("names an item but no field (expected e.g. %1.name)")
                                          .arg(path.left(close + 1)));
        rest = rest.mid(1);
    } else {
        out.kind = ItemKind::Settings;
        if (firstDot >= 0) {
            const std::optional<ItemKind> kind = kindOfList(rest.left(firstDot));
            if (kind && !isList(*kind)) {
                out.kind = *kind;
                rest = rest.mid(firstDot + 1);
            } else if (kind) {
                throw DocumentError(path, QStringLiteral("names no item (expected e.g. %1[name].field)")
                                              .arg(rest.left(firstDot)));
            }
        }
    }
    out.field = findField(out.kind, rest);
    if (!out.field) {
        QStringList keys;
        for (const FieldInfo* f : fieldsOf(out.kind))
            if (!f->fixed)
                keys << QString::fromLatin1(f->key);
        throw DocumentError(path, QStringLiteral("unknown field \"%1\" (%2 has: %3)")
                                      .arg(rest, listName(out.kind), keys.join(QStringLiteral(", "))));
    }
    out.jsonPath = fieldJsonPath(scene, out.kind, out.id, *out.field);
    return out;
}

QJsonValue fieldJson(const Scene& scene, ItemKind kind, std::uint32_t id, const FieldInfo& field)
{
    if (isCustom(field)) {
        const QJsonObject root = SceneWriter::sceneJson(scene);
        QJsonValue item = root.value(listName(kind));
        if (isList(kind)) {
            const QString path = itemPath(scene, kind, id);
            const qsizetype open = path.lastIndexOf(QLatin1Char('['));
            item = item.toArray().at(path.mid(open + 1, path.size() - open - 2).toInt());
        }
        const QJsonValue v = valueAtKeys(item, QString::fromLatin1(field.key).split(QLatin1Char('.')));
        return v.isUndefined() ? QJsonValue(QJsonArray()) : v;
    }
    const std::optional<FieldValue> value = fieldValue(scene, kind, id, field);
    if (!value)
        throw DocumentError(itemPath(scene, kind, id), QStringLiteral("no such item"));
    const QJsonValue v = writeFieldValue(*value, field);
    return v.isUndefined() ? QJsonValue(QJsonValue::Null) : v;
}

void setFieldJson(Scene& scene, ItemKind kind, std::uint32_t id, const FieldInfo& field, const QJsonValue& value)
{
    const QString path = fieldJsonPath(scene, kind, id, field);
    if (field.fixed)
        throw DocumentError(path, QStringLiteral("is set when the item is made and cannot change"));
    if (isCustom(field)) {
        // A list-valued field: the whole document through the file reader, so its own reader
        // judges the value exactly as in a file.
        QJsonObject root = SceneWriter::sceneJson(scene);
        const QStringList keys = QString::fromLatin1(field.key).split(QLatin1Char('.'));
        if (isList(kind)) {
            const QString itemAt = itemPath(scene, kind, id);
            const qsizetype open = itemAt.lastIndexOf(QLatin1Char('['));
            const int index = itemAt.mid(open + 1, itemAt.size() - open - 2).toInt();
            QJsonArray list = root.value(listName(kind)).toArray();
            QJsonObject item = list.at(index).toObject();
            field_json::insertAt(item, keys, value);
            list.replace(index, item);
            root.insert(listName(kind), list);
        } else {
            QJsonObject item = root.value(listName(kind)).toObject();
            field_json::insertAt(item, keys, value);
            root.insert(listName(kind), item);
        }
        scene = SceneReader::read(QJsonDocument(root).toJson(QJsonDocument::Compact));
        return;
    }
    Scene edited = scene;
    FieldValue v;
    if (!value.isNull() || !field.optional)
        v = readFieldValue(value, field, path, FieldContext{scene.settings.substeps});
    setField(edited, kind, id, field, v);
    checkEdit(edited, kind, id);
    scene = std::move(edited);
}

std::uint32_t addItemJson(Scene& scene, ItemKind kind, QJsonObject json)
{
    if (!isList(kind))
        throw DocumentError(listName(kind), QStringLiteral("is not a list of items"));
    std::uint32_t next = 1;
    for (ItemKind k : {ItemKind::Source, ItemKind::Force, ItemKind::Shape, ItemKind::Keyframe, ItemKind::Obstacle})
        withList(scene, k, [&](const auto& items) {
            for (const auto& item : items)
                next = std::max(next, idOfItem(item) + 1);
        });
    const QString idKey = QString::fromLatin1(keys::id);
    if (!json.contains(idKey))
        json.insert(idKey, static_cast<double>(next));
    QJsonObject root = SceneWriter::sceneJson(scene);
    QJsonArray list = root.value(listName(kind)).toArray();
    list.append(json);
    root.insert(listName(kind), list);
    Scene edited = SceneReader::read(QJsonDocument(root).toJson(QJsonDocument::Compact));
    const std::uint32_t id = withList(edited, kind, [](const auto& items) { return idOfItem(items.back()); });
    scene = std::move(edited);
    return id;
}

void removeItem(Scene& scene, ItemKind kind, std::uint32_t id)
{
    Scene edited = scene;
    const QString path = itemPath(scene, kind, id);
    withList(edited, kind, [&](auto& items) {
        const auto it = std::find_if(items.begin(), items.end(), [&](const auto& item) { return idOfItem(item) == id; });
        if (it == items.end())
            throw DocumentError(path, QStringLiteral("no item has id %1").arg(id));
        items.erase(it);
    });
    try {
        SceneReader::validateScene(edited);
    } catch (const DocumentError& e) {
        throw DocumentError(path, QStringLiteral("cannot be removed: %1").arg(QString::fromStdString(e.what())));
    }
    scene = std::move(edited);
}

} // namespace ks::doc
