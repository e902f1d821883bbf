#include "document/commands/rename_command.h"

#include "document/commands/set_field_command.h"
#include "document/document_error.h"
#include "document/fields/common_fields.h"
#include "document/fields/item_fields.h"

#include <utility>

namespace ks::doc {

namespace {

const FieldInfo& nameOf(ItemKind kind, const QString& path)
{
    const FieldInfo* field = findField(kind, QLatin1String(keys::name));
    if (!field)
        throw DocumentError(path, QStringLiteral("has no name"));
    return *field;
}

bool refersTo(const Keyframe& k, std::uint32_t shape)
{
    if (k.target.shape == shape || k.target.morphFrom == shape || k.colorsFromImage == shape)
        return true;
    for (const DensityArea& a : k.density.areas)
        if (a.kind == AreaKind::Shape && a.shape == shape)
            return true;
    return false;
}

} // namespace

QString followedName(const QString& name, const QString& from, const QString& to)
{
    if (from.isEmpty() || from == to)
        return {};
    const QString quote(QLatin1Char('"'));
    const std::pair<QString, QString> spellings[] = {{from, to}, {quote + from + quote, quote + to + quote}};
    for (const auto& [before, after] : spellings) {
        // Some words, a space, then the shape's name: the words stay.
        if (name.size() > before.size() + 1 && name.endsWith(before)
            && name.at(name.size() - before.size() - 1) == QLatin1Char(' '))
            return name.left(name.size() - before.size()) + after;
    }
    return {};
}

RenameItem::RenameItem(Document* document, ItemKind kind, std::uint32_t id, const QString& name)
{
    const Scene& scene = document->scene();
    const QString old = itemName(scene, kind, id);
    setText(QObject::tr("Rename %1 to %2").arg(old.isEmpty() ? QObject::tr("item") : old, name));
    new SetField(document, kind, id, nameOf(kind, itemPath(scene, kind, id)), name, 0, this);
    if (kind != ItemKind::Shape)
        return;
    const auto follow = [&](ItemKind k, std::uint32_t other, const std::string& current, bool refers) {
        if (!refers)
            return;
        const QString renamed = followedName(QString::fromStdString(current), old, name);
        if (!renamed.isEmpty())
            new SetField(document, k, other, nameOf(k, itemPath(scene, k, other)), renamed, 0, this);
    };
    for (const Keyframe& k : scene.keyframes)
        follow(ItemKind::Keyframe, k.id, k.name, refersTo(k, id));
    for (const Source& s : scene.sources)
        follow(ItemKind::Source, s.def.id, s.def.name, s.fromShape == id);
    for (const Obstacle& o : scene.obstacles)
        follow(ItemKind::Obstacle, o.def.id, o.def.name, o.fromShape == id);
}

} // namespace ks::doc
