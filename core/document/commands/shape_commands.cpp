#include "document/commands/shape_commands.h"

#include "document/fields/shape_fields.h"

#include "document/document_error.h"
#include "document/limits.h"

#include <cmath>

namespace ks::doc {

namespace {

constexpr int kMoveNodeId = 0x4d56; // QUndoCommand::id(): commands of one id may merge

geometry::PathNode& nodeOf(Shape& shape, int path, int node)
{
    return shape.paths.paths.at(static_cast<std::size_t>(path)).nodes.at(static_cast<std::size_t>(node));
}

QString pathsKey()
{
    return QString::fromLatin1(shape_fields::paths.info.key);
}

} // namespace

MoveNode::MoveNode(Document* document, std::uint32_t shapeId, int path, int node, geometry::Point to,
                   QUndoCommand* parent)
    : QUndoCommand(QObject::tr("Move node"), parent), m_document(document), m_shape(shapeId), m_path(path),
      m_node(node), m_to(to)
{
    Shape shape = std::get<Shape>(document->item(ItemKind::Shape, shapeId));
    if (shape.origin != ShapeOrigin::Drawn)
        throw DocumentError(pathsKey(), QStringLiteral("only drawn shapes have editable nodes"));
    if (!std::isfinite(to.x()) || !std::isfinite(to.y()) || std::abs(to.x()) > kMaxCoordinate
        || std::abs(to.y()) > kMaxCoordinate)
        throw DocumentError(pathsKey(), QStringLiteral("node position must be finite and within limits"));
    try {
        m_from = nodeOf(shape, path, node).p;
    } catch (const std::out_of_range&) {
        throw DocumentError(pathsKey(), QStringLiteral("no node %1 in path %2").arg(node).arg(path));
    }
}

void MoveNode::setNode(const geometry::Point& p)
{
    Shape shape = std::get<Shape>(m_document->item(ItemKind::Shape, m_shape));
    geometry::PathNode& n = nodeOf(shape, m_path, m_node);
    const geometry::Point delta = p - n.p;
    n.p = p;
    if (n.in)
        *n.in += delta;
    if (n.out)
        *n.out += delta;
    m_document->replaceItem(shape, pathsKey());
}

void MoveNode::redo()
{
    setNode(m_to);
}

void MoveNode::undo()
{
    setNode(m_from);
}

int MoveNode::id() const
{
    return kMoveNodeId;
}

bool MoveNode::mergeWith(const QUndoCommand* other)
{
    const auto* o = static_cast<const MoveNode*>(other);
    if (o->m_shape != m_shape || o->m_path != m_path || o->m_node != m_node)
        return false;
    m_to = o->m_to;
    return true;
}

CombineShapes::CombineShapes(Document* document, const std::vector<std::uint32_t>& shapes, Shape result,
                             const QString& text, QUndoCommand* parent)
    : CommandList(text, parent)
{
    if (shapes.empty())
        throw DocumentError(QString(), QStringLiteral("no shapes to combine"));
    const Shape* first = document->scene().findShape(shapes.front());
    if (!first)
        throw DocumentError(QString(), QStringLiteral("no shape %1").arg(shapes.front()));
    result.id = first->id;
    result.name = first->name;
    add(std::make_unique<ReplaceItem>(document, std::move(result), text));
    for (std::size_t i = 1; i < shapes.size(); ++i)
        add(std::make_unique<RemoveItem>(document, ItemKind::Shape, shapes[i]));
}

void CommandList::redo()
{
    for (const auto& command : m_commands)
        command->redo();
}

void CommandList::undo()
{
    for (auto it = m_commands.rbegin(); it != m_commands.rend(); ++it)
        (*it)->undo();
}

} // namespace ks::doc
