#include "document/commands/item_commands.h"

#include "document/document_error.h"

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

} // namespace ks::doc
