#include "document/fields/item_fields.h"

#include "document/fields/field_json.h"
#include "document/fields/force_fields.h"
#include "document/fields/keyframe_fields.h"
#include "document/fields/obstacle_fields.h"
#include "document/fields/settings_fields.h"
#include "document/fields/shape_fields.h"
#include "document/fields/source_fields.h"
#include "document/scene_format.h"
#include "document/scene_reader.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QRegularExpression>

namespace ks::doc {

namespace {

// Per item type: its table, where it is in a scene, its checks and its words.
std::span<const Field<Settings>* const> table(const Settings*) { return settings_fields::all(); }
std::span<const Field<ExportSettings>* const> table(const ExportSettings*) { return export_fields::all(); }
std::span<const Field<Source>* const> table(const Source*) { return source_fields::all(); }
std::span<const Field<Force>* const> table(const Force*) { return force_fields::all(); }
std::span<const Field<Shape>* const> table(const Shape*) { return shape_fields::all(); }
std::span<const Field<Keyframe>* const> table(const Keyframe*) { return keyframe_fields::all(); }
std::span<const Field<Obstacle>* const> table(const Obstacle*) { return obstacle_fields::all(); }

Settings* find(Scene& s, std::uint32_t, const Settings*) { return &s.settings; }
ExportSettings* find(Scene& s, std::uint32_t, const ExportSettings*) { return &s.exportSettings; }
Source* find(Scene& s, std::uint32_t id, const Source*) { return s.findSource(id); }
Force* find(Scene& s, std::uint32_t id, const Force*) { return s.findForce(id); }
Shape* find(Scene& s, std::uint32_t id, const Shape*) { return s.findShape(id); }
Keyframe* find(Scene& s, std::uint32_t id, const Keyframe*) { return s.findKeyframe(id); }
Obstacle* find(Scene& s, std::uint32_t id, const Obstacle*) { return s.findObstacle(id); }

void check(const Settings& x, const QString& p, const Settings&) { settings_fields::check(x, p); }
void check(const ExportSettings& x, const QString& p, const Settings&) { export_fields::check(x, p); }
void check(const Source& x, const QString& p, const Settings& s) { source_fields::check(x, p, s); }
void check(const Force& x, const QString& p, const Settings& s) { force_fields::check(x, p, s); }
void check(const Shape& x, const QString& p, const Settings&) { shape_fields::check(x, p); }
void check(const Keyframe& x, const QString& p, const Settings& s) { keyframe_fields::check(x, p, s); }
void check(const Obstacle& x, const QString& p, const Settings&) { obstacle_fields::check(x, p); }

/// Calls fn with a null pointer of the item type of `kind` (a tag for overloads and templates).
template <typename Fn>
decltype(auto) dispatch(ItemKind kind, Fn&& fn)
{
    switch (kind) {
    case ItemKind::Settings: return fn(static_cast<const Settings*>(nullptr));
    case ItemKind::ExportSettings: return fn(static_cast<const ExportSettings*>(nullptr));
    case ItemKind::Source: return fn(static_cast<const Source*>(nullptr));
    case ItemKind::Force: return fn(static_cast<const Force*>(nullptr));
    case ItemKind::Shape: return fn(static_cast<const Shape*>(nullptr));
    case ItemKind::Keyframe: return fn(static_cast<const Keyframe*>(nullptr));
    case ItemKind::Obstacle: return fn(static_cast<const Obstacle*>(nullptr));
    }
    return fn(static_cast<const Settings*>(nullptr));
}

template <typename T>
const Field<T>* fieldIn(const T* tag, const FieldInfo& info)
{
    for (const Field<T>* f : table(tag))
        if (&f->info == &info)
            return f;
    return nullptr;
}

const char* listKey(ItemKind kind)
{
    switch (kind) {
    case ItemKind::Settings: return root_keys::kSettings;
    case ItemKind::ExportSettings: return root_keys::kExport;
    case ItemKind::Source: return root_keys::kSources;
    case ItemKind::Force: return root_keys::kForces;
    case ItemKind::Shape: return root_keys::kShapes;
    case ItemKind::Keyframe: return root_keys::kKeyframes;
    case ItemKind::Obstacle: return root_keys::kObstacles;
    }
    return "";
}

QString kindWord(ItemKind kind)
{
    switch (kind) {
    case ItemKind::Settings: return QCoreApplication::translate("ks::doc", "Scene settings");
    case ItemKind::ExportSettings: return QCoreApplication::translate("ks::doc", "Export settings");
    case ItemKind::Source: return QCoreApplication::translate("ks::doc", "Source");
    case ItemKind::Force: return QCoreApplication::translate("ks::doc", "Force");
    case ItemKind::Shape: return QCoreApplication::translate("ks::doc", "Shape");
    case ItemKind::Keyframe: return QCoreApplication::translate("ks::doc", "Keyframe");
    case ItemKind::Obstacle: return QCoreApplication::translate("ks::doc", "Obstacle");
    }
    return {};
}

/// Items that live in a list of the scene (not the settings).
template <typename T>
constexpr bool kListed = !std::is_same_v<T, Settings> && !std::is_same_v<T, ExportSettings>;

template <typename T>
const std::vector<T>& listOf(const Scene& s, const T*)
{
    if constexpr (std::is_same_v<T, Source>) return s.sources;
    else if constexpr (std::is_same_v<T, Force>) return s.forces;
    else if constexpr (std::is_same_v<T, Shape>) return s.shapes;
    else if constexpr (std::is_same_v<T, Keyframe>) return s.keyframes;
    else return s.obstacles;
}

std::uint32_t idOfItem(const Source& x) { return x.def.id; }
std::uint32_t idOfItem(const Force& x) { return x.def.id; }
std::uint32_t idOfItem(const Shape& x) { return x.id; }
std::uint32_t idOfItem(const Keyframe& x) { return x.id; }
std::uint32_t idOfItem(const Obstacle& x) { return x.def.id; }
std::string nameOfItem(const Source& x) { return x.def.name; }
std::string nameOfItem(const Force& x) { return x.def.name; }
std::string nameOfItem(const Shape& x) { return x.name; }
std::string nameOfItem(const Keyframe& x) { return x.name; }
std::string nameOfItem(const Obstacle& x) { return x.def.name; }

} // namespace

std::vector<const FieldInfo*> fieldsOf(ItemKind kind)
{
    return dispatch(kind, [](auto* tag) {
        std::vector<const FieldInfo*> out;
        for (const auto* f : table(tag))
            out.push_back(&f->info);
        return out;
    });
}

const FieldInfo* findField(ItemKind kind, const QString& key)
{
    for (const FieldInfo* f : fieldsOf(kind))
        if (key == QLatin1String(f->key))
            return f;
    return nullptr;
}

FieldValue defaultValue(ItemKind kind, const FieldInfo& info)
{
    return dispatch(kind, [&](auto* tag) -> FieldValue {
        using T = std::remove_cvref_t<decltype(*tag)>;
        static const T defaults{};
        const auto* f = fieldIn(tag, info);
        return f && f->get ? f->get(defaults) : FieldValue{};
    });
}

std::optional<FieldValue> fieldValue(const Scene& scene, ItemKind kind, std::uint32_t id, const FieldInfo& info)
{
    return dispatch(kind, [&](auto* tag) -> std::optional<FieldValue> {
        const auto* item = find(const_cast<Scene&>(scene), id, tag);
        const auto* f = fieldIn(tag, info);
        if (!item || !f || !f->get)
            return std::nullopt;
        return f->get(*item);
    });
}

bool fieldApplies(const Scene& scene, ItemKind kind, std::uint32_t id, const FieldInfo& info)
{
    return dispatch(kind, [&](auto* tag) {
        const auto* item = find(const_cast<Scene&>(scene), id, tag);
        const auto* f = fieldIn(tag, info);
        return item && f && f->appliesTo(*item);
    });
}

void setField(Scene& scene, ItemKind kind, std::uint32_t id, const FieldInfo& info, const FieldValue& value)
{
    dispatch(kind, [&](auto* tag) {
        auto* item = find(scene, id, tag);
        const auto* f = fieldIn(tag, info);
        if (!item || !f || !f->set)
            throw DocumentError(itemPath(scene, kind, id), QStringLiteral("has no field %1").arg(QLatin1String(info.key)));
        f->set(*item, value);
    });
}

namespace {

template <typename T>
void setOn(T& item, const FieldInfo& info, const FieldValue& value)
{
    const auto* f = fieldIn(static_cast<const T*>(nullptr), info);
    if (!f || !f->set)
        throw DocumentError(QString(), QStringLiteral("%1 is not a field of this item").arg(QLatin1String(info.key)));
    f->set(item, value);
}

} // namespace

void setField(Item& item, const FieldInfo& info, const FieldValue& value)
{
    std::visit([&](auto& x) { setOn(x, info, value); }, item);
}

void setField(Settings& settings, const FieldInfo& info, const FieldValue& value)
{
    setOn(settings, info, value);
}

void setField(ExportSettings& settings, const FieldInfo& info, const FieldValue& value)
{
    setOn(settings, info, value);
}

namespace {

template <typename T>
void setAnimationOn(T& item, const FieldInfo& info, const std::optional<sim::Animation>& animation)
{
    if constexpr (HasAnimations<T>) {
        const auto* f = fieldIn(static_cast<const T*>(nullptr), info);
        if (!f || !f->set || !info.animatable)
            throw DocumentError(QString(), QStringLiteral("%1 cannot be animated").arg(QLatin1String(info.key)));
        if (!animation) {
            item.animations.erase(info.key);
            return;
        }
        if (animation->keys.empty())
            throw DocumentError(QString(), QStringLiteral("%1: an animation needs at least one key").arg(QLatin1String(info.key)));
        f->set(item, fieldValueOf(animation->keys.front().value, info));
        item.animations[info.key] = *animation;
    } else {
        (void)item;
        (void)animation;
        throw DocumentError(QString(), QStringLiteral("%1 cannot be animated").arg(QLatin1String(info.key)));
    }
}

} // namespace

bool isAnimated(const Scene& scene, ItemKind kind, std::uint32_t id, const FieldInfo& field)
{
    return fieldAnimation(scene, kind, id, field) != nullptr;
}

const sim::Animation* fieldAnimation(const Scene& scene, ItemKind kind, std::uint32_t id, const FieldInfo& info)
{
    return dispatch(kind, [&](auto* tag) -> const sim::Animation* {
        using T = std::remove_cvref_t<decltype(*tag)>;
        if constexpr (HasAnimations<T>) {
            const T* item = find(const_cast<Scene&>(scene), id, tag);
            if (!item)
                return nullptr;
            const auto it = item->animations.find(info.key);
            return it == item->animations.end() ? nullptr : &it->second;
        } else {
            return nullptr;
        }
    });
}

bool canAnimate(ItemKind kind, const FieldInfo& info)
{
    return dispatch(kind, [&](auto* tag) {
        using T = std::remove_cvref_t<decltype(*tag)>;
        if constexpr (HasAnimations<T>)
            return info.animatable && fieldIn(tag, info) != nullptr;
        else
            return false;
    });
}

std::optional<FieldValue> fieldValueAt(const Scene& scene, ItemKind kind, std::uint32_t id, const FieldInfo& field,
                                       double frame)
{
    if (const sim::Animation* a = fieldAnimation(scene, kind, id, field))
        return fieldValueOf(a->evaluate(frame), field);
    return fieldValue(scene, kind, id, field);
}

void setFieldAnimation(Item& item, const FieldInfo& field, const std::optional<sim::Animation>& animation)
{
    std::visit([&](auto& x) { setAnimationOn(x, field, animation); }, item);
}

void setFieldAnimation(Settings& settings, const FieldInfo& field, const std::optional<sim::Animation>& animation)
{
    setAnimationOn(settings, field, animation);
}

void setFieldAnimation(Scene& scene, ItemKind kind, std::uint32_t id, const FieldInfo& field,
                       const std::optional<sim::Animation>& animation)
{
    dispatch(kind, [&](auto* tag) {
        auto* item = find(scene, id, tag);
        if (!item)
            throw DocumentError(itemPath(scene, kind, id), QStringLiteral("has no item %1").arg(id));
        setAnimationOn(*item, field, animation);
    });
}

QString itemName(const Scene& scene, ItemKind kind, std::uint32_t id)
{
    return dispatch(kind, [&](auto* tag) -> QString {
        using T = std::remove_cvref_t<decltype(*tag)>;
        if constexpr (kListed<T>) {
            if (const T* item = find(const_cast<Scene&>(scene), id, tag))
                return QString::fromStdString(nameOfItem(*item));
        }
        return {};
    });
}

QString itemPath(const Scene& scene, ItemKind kind, std::uint32_t id)
{
    return dispatch(kind, [&](auto* tag) -> QString {
        const QString list = QLatin1String(listKey(kind));
        using T = std::remove_cvref_t<decltype(*tag)>;
        if constexpr (kListed<T>) {
            const auto& items = listOf(scene, tag);
            for (std::size_t i = 0; i < items.size(); ++i)
                if (idOfItem(items[i]) == id)
                    return pathAt(list, static_cast<qsizetype>(i));
        }
        return list;
    });
}

void checkEdit(const Scene& scene, ItemKind kind, std::uint32_t id)
{
    if (kind == ItemKind::Settings) {
        checkScene(scene);
        return;
    }
    dispatch(kind, [&](auto* tag) {
        if (const auto* item = find(const_cast<Scene&>(scene), id, tag))
            check(*item, itemPath(scene, kind, id), scene.settings);
    });
    SceneReader::validateScene(scene);
}

void checkScene(const Scene& scene)
{
    check(scene.settings, QLatin1String(root_keys::kSettings), scene.settings);
    check(scene.exportSettings, QLatin1String(root_keys::kExport), scene.settings);
    for (ItemKind kind : {ItemKind::Source, ItemKind::Force, ItemKind::Shape, ItemKind::Keyframe, ItemKind::Obstacle})
        dispatch(kind, [&](auto* tag) {
            using T = std::remove_cvref_t<decltype(*tag)>;
            if constexpr (kListed<T>) {
                const auto& items = listOf(scene, tag);
                for (std::size_t i = 0; i < items.size(); ++i)
                    check(items[i], pathAt(QLatin1String(listKey(kind)), static_cast<qsizetype>(i)), scene.settings);
            }
        });
    SceneReader::validateScene(scene);
}

QString describeError(const Scene& scene, const DocumentError& error)
{
    // "keyframes[2].hold.stiffness" -> the item (kind, name) and the longest field key that
    // starts the rest (hold.stiffness).
    static const QRegularExpression itemRe(QStringLiteral("^([a-z]+)(?:\\[(\\d+)\\])?(?:\\.(.*))?$"));
    const QRegularExpressionMatch m = itemRe.match(error.path());
    if (!m.hasMatch())
        return error.message();
    const QString list = m.captured(1);
    for (ItemKind kind : {ItemKind::Settings, ItemKind::ExportSettings, ItemKind::Source, ItemKind::Force,
                          ItemKind::Shape, ItemKind::Keyframe, ItemKind::Obstacle}) {
        if (list != QLatin1String(listKey(kind)))
            continue;
        QString who = kindWord(kind);
        if (!m.captured(2).isEmpty()) {
            const std::size_t index = m.captured(2).toULongLong();
            dispatch(kind, [&](auto* tag) {
                using T = std::remove_cvref_t<decltype(*tag)>;
                if constexpr (kListed<T>) {
                    const auto& items = listOf(scene, tag);
                    if (index < items.size()) {
                        const QString name = QString::fromStdString(nameOfItem(items[index]));
                        who += name.isEmpty() ? QStringLiteral(" %1").arg(idOfItem(items[index]))
                                              : QStringLiteral(" \u201c%1\u201d").arg(name);
                    }
                }
            });
        }
        const QString rest = m.captured(3);
        const FieldInfo* best = nullptr;
        for (const FieldInfo* f : fieldsOf(kind)) {
            const QString key = QLatin1String(f->key);
            if ((rest == key || rest.startsWith(key + QLatin1Char('.')) || rest.startsWith(key + QLatin1Char('[')))
                && (!best || key.size() > static_cast<qsizetype>(qstrlen(best->key))))
                best = f;
        }
        const QString what = best ? QString::fromUtf8(best->label) + QLatin1Char(' ') : QString();
        return QStringLiteral("%1: %2%3").arg(who, what, error.message());
    }
    return error.message();
}

namespace {

QString typeWords(const FieldInfo& f)
{
    switch (f.type) {
    case FieldType::Real: return QStringLiteral("number");
    case FieldType::Integer: return QStringLiteral("integer");
    case FieldType::Bool: return QStringLiteral("true / false");
    case FieldType::Enum: {
        QStringList names;
        for (const EnumOption& o : f.options())
            names << QStringLiteral("`%1`").arg(QLatin1String(o.json));
        return names.join(QStringLiteral(", "));
    }
    case FieldType::Color: return QStringLiteral("linear `[r, g, b, a]`");
    case FieldType::Vec2: return QStringLiteral("`[x, y]`");
    case FieldType::Vec3: return QStringLiteral("`[x, y, z]`");
    case FieldType::Frames: return QStringLiteral("frames (on the step grid)");
    case FieldType::Text: return QStringLiteral("text");
    case FieldType::ShapeRef: return QStringLiteral("shape id");
    case FieldType::SourceRef: return QStringLiteral("source id");
    case FieldType::Curve: return QStringLiteral("samples");
    case FieldType::Custom: return QStringLiteral("list (see above)");
    }
    return {};
}

QString defaultWords(ItemKind kind, const FieldInfo& f)
{
    if (f.required)
        return QStringLiteral("required");
    const FieldValue v = defaultValue(kind, f);
    if (f.type == FieldType::Custom || std::holds_alternative<std::monostate>(v))
        return QStringLiteral("—");
    const QJsonValue json = writeFieldValue(v, f);
    if (json.isString())
        return json.toString().isEmpty() ? QStringLiteral("\"\"") : QStringLiteral("`%1`").arg(json.toString());
    if (json.isArray()) {
        QStringList parts;
        for (const QJsonValue& x : json.toArray())
            parts << QString::number(x.toDouble(), 'g', 10);
        return QStringLiteral("`[%1]`").arg(parts.join(QStringLiteral(", ")));
    }
    if (json.isBool())
        return json.toBool() ? QStringLiteral("true") : QStringLiteral("false");
    return QString::number(json.toDouble(), 'g', 10);
}

} // namespace

QString fieldReferenceMarkdown()
{
    QString out;
    for (ItemKind kind : {ItemKind::Settings, ItemKind::ExportSettings, ItemKind::Source, ItemKind::Force,
                          ItemKind::Shape, ItemKind::Keyframe, ItemKind::Obstacle}) {
        out += QStringLiteral("\n### %1 (`%2`)\n\n").arg(kindWord(kind), QLatin1String(listKey(kind)));
        out += QStringLiteral("| key | in the editor | what it does | type | unit | range | default |\n"
                              "|---|---|---|---|---|---|---|\n");
        for (const FieldInfo* f : fieldsOf(kind)) {
            const QString section = *f->section ? QString::fromUtf8(f->section) + QStringLiteral(" › ") : QString();
            const QString advanced = f->advanced ? QStringLiteral(" (Advanced)") : QString();
            out += QStringLiteral("| `%1` | %2%3%4 | %5 | %6 | %7 | %8 | %9 |\n")
                       .arg(QLatin1String(f->key), section, QString::fromUtf8(f->label), advanced,
                            QString::fromUtf8(f->help).replace(QLatin1Char('|'), QStringLiteral("\\|")),
                            typeWords(*f) + (canAnimate(kind, *f) ? QStringLiteral(" or an animation or an audio driver") : QString()),
                            QString::fromUtf8(f->unit), rangeText(*f), defaultWords(kind, *f));
        }
    }
    return out;
}

} // namespace ks::doc
