#include "document/commands/shape_commands.h"

#include "document/fields/shape_fields.h"

#include "document/document_error.h"
#include "document/limits.h"

#include <cmath>

namespace ks::doc {

namespace {

constexpr int kMoveVertexId = 0x4d56; // QUndoCommand::id(): commands of one id may merge

geometry::Point& vertexOf(Shape& shape, int part, int ring, int vertex)
{
    auto& p = shape.polygons.parts.at(static_cast<std::size_t>(part));
    auto& r = ring == 0 ? p.outer : p.holes.at(static_cast<std::size_t>(ring - 1));
    return r.points.at(static_cast<std::size_t>(vertex));
}

} // namespace

MoveVertex::MoveVertex(Document* document, std::uint32_t shapeId, int part, int ring, int vertex,
                       geometry::Point to, QUndoCommand* parent)
    : QUndoCommand(QObject::tr("Move vertex"), parent), m_document(document), m_shape(shapeId), m_part(part),
      m_ring(ring), m_vertex(vertex), m_to(to)
{
    Shape shape = std::get<Shape>(document->item(ItemKind::Shape, shapeId));
    if (shape.origin != ShapeOrigin::Drawn)
        throw DocumentError(QString::fromLatin1(shape_fields::polygons.info.key), QStringLiteral("only drawn shapes have editable vertices"));
    if (!std::isfinite(to.x()) || !std::isfinite(to.y()) || std::abs(to.x()) > kMaxCoordinate
        || std::abs(to.y()) > kMaxCoordinate)
        throw DocumentError(QString::fromLatin1(shape_fields::polygons.info.key), QStringLiteral("vertex position must be finite and within limits"));
    try {
        m_from = vertexOf(shape, part, ring, vertex);
    } catch (const std::out_of_range&) {
        throw DocumentError(QString::fromLatin1(shape_fields::polygons.info.key), QStringLiteral("no vertex %1 in ring %2 of part %3")
                                                            .arg(vertex).arg(ring).arg(part));
    }
}

void MoveVertex::setVertex(const geometry::Point& p)
{
    Shape shape = std::get<Shape>(m_document->item(ItemKind::Shape, m_shape));
    vertexOf(shape, m_part, m_ring, m_vertex) = p;
    m_document->replaceItem(shape, QString::fromLatin1(shape_fields::polygons.info.key));
}

void MoveVertex::redo()
{
    setVertex(m_to);
}

void MoveVertex::undo()
{
    setVertex(m_from);
}

int MoveVertex::id() const
{
    return kMoveVertexId;
}

bool MoveVertex::mergeWith(const QUndoCommand* other)
{
    const auto* o = static_cast<const MoveVertex*>(other);
    if (o->m_shape != m_shape || o->m_part != m_part || o->m_ring != m_ring || o->m_vertex != m_vertex)
        return false;
    m_to = o->m_to;
    return true;
}

} // namespace ks::doc
