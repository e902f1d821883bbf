#pragma once

#include "document/commands/item_commands.h"

namespace ks::doc {

/// Adds a keyframe (any kind).
class AddKeyframe : public AddItem
{
public:
    AddKeyframe(Document* document, Keyframe keyframe, QUndoCommand* parent = nullptr);
};

/// Moves a keyframe in time by `deltaFrames` (activation, arrival and a snapshot frame together),
/// as dragging its lane on the timeline does; consecutive moves of the same keyframe merge.
class MoveKeyframe : public QUndoCommand
{
public:
    MoveKeyframe(Document* document, std::uint32_t id, double deltaFrames, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand* other) override;

private:
    void apply(double delta);
    Document* m_document;
    std::uint32_t m_keyframe;
    double m_delta;
};

} // namespace ks::doc
