#pragma once

#include "document/commands/item_commands.h"

namespace ks::doc {

/// Moves one vertex of a drawn shape: part, ring (0 = outer, h + 1 = hole h), vertex index.
/// Consecutive moves of the same vertex merge into one undo step (a drag).
class MoveVertex : public QUndoCommand
{
public:
    MoveVertex(Document* document, std::uint32_t shapeId, int part, int ring, int vertex,
               geometry::Point to, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand* other) override;

private:
    void setVertex(const geometry::Point& p);
    Document* m_document;
    std::uint32_t m_shape;
    int m_part, m_ring, m_vertex;
    geometry::Point m_from;
    geometry::Point m_to;
};

} // namespace ks::doc
