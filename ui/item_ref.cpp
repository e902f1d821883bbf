#include "item_ref.h"

#include "document/fields/force_fields.h"
#include "document/fields/item_fields.h"
#include "document/fields/keyframe_fields.h"
#include "document/fields/obstacle_fields.h"
#include "document/fields/shape_fields.h"
#include "document/fields/source_fields.h"

#include <QCoreApplication>
#include <QRegularExpression>
#include <QSet>
#include <algorithm>

namespace ks::ui {

std::vector<std::uint32_t> itemIds(const doc::Scene& scene, doc::ItemKind kind)
{
    std::vector<std::uint32_t> ids;
    switch (kind) {
    case doc::ItemKind::Source:
        for (const auto& x : scene.sources)
            ids.push_back(x.def.id);
        break;
    case doc::ItemKind::Force:
        for (const auto& x : scene.forces)
            ids.push_back(x.def.id);
        break;
    case doc::ItemKind::Shape:
        for (const auto& x : scene.shapes)
            ids.push_back(x.id);
        break;
    case doc::ItemKind::Keyframe:
        for (const auto& x : scene.keyframes)
            ids.push_back(x.id);
        break;
    case doc::ItemKind::Obstacle:
        for (const auto& x : scene.obstacles)
            ids.push_back(x.def.id);
        break;
    case doc::ItemKind::Settings:
    case doc::ItemKind::ExportSettings:
        break;
    }
    return ids;
}

int itemIndex(const doc::Scene& scene, ItemRef item)
{
    const std::vector<std::uint32_t> ids = itemIds(scene, item.kind);
    const auto it = std::find(ids.begin(), ids.end(), item.id);
    return it == ids.end() ? -1 : static_cast<int>(it - ids.begin());
}

QString kindPlural(doc::ItemKind kind)
{
    switch (kind) {
    case doc::ItemKind::Source:
        return QCoreApplication::translate("ks::ui", "Sources");
    case doc::ItemKind::Force:
        return QCoreApplication::translate("ks::ui", "Forces");
    case doc::ItemKind::Shape:
        return QCoreApplication::translate("ks::ui", "Shapes");
    case doc::ItemKind::Keyframe:
        return QCoreApplication::translate("ks::ui", "Keyframes");
    case doc::ItemKind::Obstacle:
        return QCoreApplication::translate("ks::ui", "Obstacles");
    case doc::ItemKind::Settings:
    case doc::ItemKind::ExportSettings:
        break;
    }
    return QCoreApplication::translate("ks::ui", "Settings");
}

namespace {

QString kindSingular(doc::ItemKind kind)
{
    switch (kind) {
    case doc::ItemKind::Source:
        return QCoreApplication::translate("ks::ui", "source");
    case doc::ItemKind::Force:
        return QCoreApplication::translate("ks::ui", "force");
    case doc::ItemKind::Shape:
        return QCoreApplication::translate("ks::ui", "shape");
    case doc::ItemKind::Keyframe:
        return QCoreApplication::translate("ks::ui", "keyframe");
    case doc::ItemKind::Obstacle:
        return QCoreApplication::translate("ks::ui", "obstacle");
    case doc::ItemKind::Settings:
    case doc::ItemKind::ExportSettings:
        break;
    }
    return QCoreApplication::translate("ks::ui", "settings");
}

} // namespace

QString displayName(const doc::Scene& scene, ItemRef item)
{
    const QString name = doc::itemName(scene, item.kind, item.id);
    return name.isEmpty() ? QStringLiteral("%1 %2").arg(kindSingular(item.kind)).arg(item.id) : name;
}

namespace {

QSet<QString> namesOf(const doc::Scene& scene, doc::ItemKind kind)
{
    QSet<QString> names;
    for (std::uint32_t id : itemIds(scene, kind))
        names.insert(doc::itemName(scene, kind, id));
    return names;
}

} // namespace

QString copyName(const doc::Scene& scene, doc::ItemKind kind, const QString& name)
{
    const QSet<QString> taken = namesOf(scene, kind);
    if (name.isEmpty() || !taken.contains(name))
        return name;
    static const QRegularExpression counted(QStringLiteral("^(.*\\S)(?: copy| \\d+)$"));
    QString stem = name;
    for (QRegularExpressionMatch m = counted.match(stem); m.hasMatch(); m = counted.match(stem))
        stem = m.captured(1);
    for (int n = 2;; ++n)
        if (const QString candidate = QStringLiteral("%1 %2").arg(stem).arg(n); !taken.contains(candidate))
            return candidate;
}

QString numberedName(const doc::Scene& scene, doc::ItemKind kind, const QString& word)
{
    const QSet<QString> taken = namesOf(scene, kind);
    for (int n = 1;; ++n)
        if (const QString candidate = QStringLiteral("%1 %2").arg(word).arg(n); !taken.contains(candidate))
            return candidate;
}

const doc::FieldInfo* nameField(doc::ItemKind kind)
{
    switch (kind) {
    case doc::ItemKind::Source:
        return &doc::source_fields::name.info;
    case doc::ItemKind::Force:
        return &doc::force_fields::name.info;
    case doc::ItemKind::Shape:
        return &doc::shape_fields::name.info;
    case doc::ItemKind::Keyframe:
        return &doc::keyframe_fields::name.info;
    case doc::ItemKind::Obstacle:
        return &doc::obstacle_fields::name.info;
    case doc::ItemKind::Settings:
    case doc::ItemKind::ExportSettings:
        break;
    }
    return nullptr;
}

const doc::FieldInfo* enabledField(doc::ItemKind kind)
{
    switch (kind) {
    case doc::ItemKind::Force:
        return &doc::force_fields::enabled.info;
    case doc::ItemKind::Keyframe:
        return &doc::keyframe_fields::enabled.info;
    case doc::ItemKind::Obstacle:
        return &doc::obstacle_fields::enabled.info;
    default:
        return nullptr;
    }
}

} // namespace ks::ui
