#pragma once

#include "document/document.h"

#include <QUndoCommand>
#include <optional>

namespace ks::doc {

/// Keys the whole render camera at once (issue 25): every animatable camera field
/// (settings_fields::cameraMotionFields) gets or loses its key at a frame in one undo step, the
/// camera itself set with them. Each field is an ordinary animation, so its keys are the
/// inspector's, the timeline's (moved as any field's, ui::moveKeysCommand) and the graph editor's
/// too. Checked in the constructor as reading a file would check it (DocumentError naming the
/// field, nothing pushed).
class ChangeCameraKeys : public QUndoCommand
{
public:
    /// Every camera field keyed at `frame` with `view`'s value. A new key is smooth: Bézier with
    /// automatic handles (sim/auto_handles.h), and the neighbouring keys whose handles are still
    /// automatic get theirs recomputed, so the camera moves without kinks or overshoot. A key
    /// already there takes the new value and keeps its interpolation and handles, unless they are
    /// automatic (then they are recomputed too). The document camera takes the view's projection,
    /// so the key renders what the view shows; a document without a camera gets `view` as its
    /// camera.
    static ChangeCameraKeys* setKey(Document* document, const render::Camera3D& view, std::int64_t frame);
    /// Removes every camera field's key at `frame` (a field losing its last key is plain with its
    /// value; the neighbours' automatic handles are recomputed); nullptr when none has one.
    static ChangeCameraKeys* removeKey(Document* document, std::int64_t frame);

    void redo() override;
    void undo() override;

private:
    /// What the command changes: the camera and the settings' animations.
    struct Side
    {
        std::optional<render::Camera3D> camera;
        Animations animations;
    };
    ChangeCameraKeys(Document* document, const QString& text, const Settings& after);
    void apply(const Side& side);

    Document* m_document;
    Side m_before, m_after;
};

} // namespace ks::doc
