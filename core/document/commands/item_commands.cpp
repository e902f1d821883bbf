#include "document/commands/item_commands.h"

#include "document/document_error.h"
#include "document/fields/item_fields.h"

namespace ks::doc {

AddItem::AddItem(Document* document, Item item, const QString& text, int index, QUndoCommand* parent)
    : QUndoCommand(text, parent), m_document(document), m_item(std::move(item)), m_index(index)
{
}

void AddItem::redo()
{
    m_document->insertItem(m_item, m_index);
}

void AddItem::undo()
{
    m_document->takeItem(kindOf(m_item), idOf(m_item));
}

AddShape::AddShape(Document* document, Shape shape, QUndoCommand* parent)
    : AddItem(document, std::move(shape), QObject::tr("Add shape"), -1, parent)
{
}

AddSource::AddSource(Document* document, Source source, QUndoCommand* parent)
    : AddItem(document, std::move(source), QObject::tr("Add source"), -1, parent)
{
}

AddForce::AddForce(Document* document, Force force, QUndoCommand* parent)
    : AddItem(document, std::move(force), QObject::tr("Add force"), -1, parent)
{
}

AddObstacle::AddObstacle(Document* document, Obstacle obstacle, QUndoCommand* parent)
    : AddItem(document, std::move(obstacle), QObject::tr("Add obstacle"), -1, parent)
{
}

RemoveItem::RemoveItem(Document* document, ItemKind kind, std::uint32_t id, QUndoCommand* parent)
    : QUndoCommand(QObject::tr("Remove item"), parent), m_document(document), m_kind(kind), m_id(id)
{
    // Fails here (DocumentError), before the command is pushed, for an unknown id.
    document->item(kind, id);
    if (kind == ItemKind::Shape) {
        // A dangling reference would make the scene unbuildable; the user removes the users first.
        const QStringList users = document->usersOfShape(id);
        if (!users.isEmpty())
            throw DocumentError(QString(), QStringLiteral("shape %1 is used by %2; remove or change those first")
                                               .arg(id).arg(users.join(QStringLiteral(", "))));
    }
}

void RemoveItem::redo()
{
    auto [item, index] = m_document->takeItem(m_kind, m_id);
    m_removed = std::move(item);
    m_index = index;
}

void RemoveItem::undo()
{
    m_document->insertItem(*m_removed, m_index);
}

MoveItem::MoveItem(Document* document, ItemKind kind, std::uint32_t id, int index, QUndoCommand* parent)
    : QUndoCommand(itemName(document->scene(), kind, id).isEmpty()
                       ? QObject::tr("Move item")
                       : QObject::tr("Move %1").arg(itemName(document->scene(), kind, id)),
                   parent),
      m_document(document), m_kind(kind), m_id(id), m_index(index)
{
    document->item(kind, id); // DocumentError here, before the command is pushed, for an unknown id
}

void MoveItem::redo()
{
    m_from = m_document->moveItem(m_kind, m_id, m_index);
}

void MoveItem::undo()
{
    m_document->moveItem(m_kind, m_id, m_from);
}

namespace {

constexpr int kReplaceItemId = 0x5249;

template <typename T>
void replaceIn(std::vector<T>& items, const T& after, std::uint32_t id)
{
    for (T& x : items)
        if (idOf(Item(x)) == id)
            x = after;
}

} // namespace

ReplaceItem::ReplaceItem(Document* document, Item after, const QString& text, int gesture, QUndoCommand* parent)
    : QUndoCommand(text, parent), m_document(document), m_before(document->item(kindOf(after), idOf(after))),
      m_after(std::move(after)), m_gesture(gesture)
{
    Scene probe = document->scene();
    std::visit(
        [&](const auto& x) {
            using T = std::decay_t<decltype(x)>;
            if constexpr (std::is_same_v<T, Source>) replaceIn(probe.sources, x, x.def.id);
            else if constexpr (std::is_same_v<T, Force>) replaceIn(probe.forces, x, x.def.id);
            else if constexpr (std::is_same_v<T, Shape>) replaceIn(probe.shapes, x, x.id);
            else if constexpr (std::is_same_v<T, Keyframe>) replaceIn(probe.keyframes, x, x.id);
            else replaceIn(probe.obstacles, x, x.def.id);
        },
        m_after);
    checkEdit(probe, kindOf(m_after), idOf(m_after));
}

void ReplaceItem::redo()
{
    m_document->replaceItem(m_after, QString());
}

void ReplaceItem::undo()
{
    m_document->replaceItem(m_before, QString());
}

int ReplaceItem::id() const
{
    return m_gesture != 0 ? kReplaceItemId : -1;
}

bool ReplaceItem::mergeWith(const QUndoCommand* other)
{
    const auto* o = static_cast<const ReplaceItem*>(other);
    if (o->m_gesture != m_gesture || kindOf(o->m_after) != kindOf(m_after) || idOf(o->m_after) != idOf(m_after))
        return false;
    m_after = o->m_after;
    return true;
}

} // namespace ks::doc
