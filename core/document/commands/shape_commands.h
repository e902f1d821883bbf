#pragma once

#include "document/commands/item_commands.h"

#include <memory>
#include <vector>

namespace ks::doc {

/// Moves one node of a drawn shape (path index, node index) to `to`, its handles with it.
/// Consecutive moves of the same node merge into one undo step (a drag). Other path edits
/// (insert, delete, handles, smooth/corner) replace the shape's paths with ReplaceItem.
class MoveNode : public QUndoCommand
{
public:
    MoveNode(Document* document, std::uint32_t shapeId, int path, int node, geometry::Point to,
             QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand* other) override;

private:
    void setNode(const geometry::Point& p);
    Document* m_document;
    std::uint32_t m_shape;
    int m_path, m_node;
    geometry::Point m_from;
    geometry::Point m_to;
};

/// Several commands as one undo step: redo runs them in order, undo backwards. Unlike
/// QUndoCommand's own children, each is made on its own first and then handed over, so one whose
/// constructor refuses (DocumentError) leaves nothing half-built behind.
class CommandList : public QUndoCommand
{
public:
    explicit CommandList(const QString& text, QUndoCommand* parent = nullptr) : QUndoCommand(text, parent) {}
    void add(std::unique_ptr<QUndoCommand> command) { m_commands.push_back(std::move(command)); }
    bool empty() const { return m_commands.empty(); }
    void redo() override;
    void undo() override;

private:
    std::vector<std::unique_ptr<QUndoCommand>> m_commands;
};

/// Replaces several shapes by one (a Boolean operation on the selection): the first shape takes
/// `result`'s content under its own id, name and list place (so what formed or emitted from it now
/// forms the result) and the others are removed, one undo step. `result`'s id is ignored. Checked
/// in the constructor (DocumentError, nothing pushed): an unknown id, a result a file could not
/// hold, another shape that a source, keyframe or obstacle still uses.
class CombineShapes : public CommandList
{
public:
    CombineShapes(Document* document, const std::vector<std::uint32_t>& shapes, Shape result, const QString& text,
                  QUndoCommand* parent = nullptr);
};

} // namespace ks::doc
