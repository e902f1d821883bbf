#pragma once

#include "document/document.h"

#include <QUndoCommand>
#include <optional>

namespace ks::doc {

/// Sets (or clears) the scene's 3D render camera in one step: every camera field at once, so no
/// half-set camera is ever checked. Checked in the constructor as reading a file would check it
/// (DocumentError naming the camera field, nothing pushed); undo puts the old camera back.
/// Clearing the camera clears its animated fields too (undo restores them); setting it keeps them.
class SetCamera : public QUndoCommand
{
public:
    SetCamera(Document* document, std::optional<render::Camera3D> camera, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    void apply(const std::optional<render::Camera3D>& camera);

    Document* m_document;
    std::optional<render::Camera3D> m_before;
    std::optional<render::Camera3D> m_after;
    Animations m_animationsBefore;
};

} // namespace ks::doc
