#pragma once

#include "document/document.h"

#include <QUndoCommand>
#include <optional>
#include <vector>

namespace ks::doc {

/// Changes the keyframed camera (settings.camera and settings.cameraKeys together) in one undo
/// step. Checked in the constructor as reading a file would check it (DocumentError naming the
/// field, nothing pushed).
class ChangeCameraKeys : public QUndoCommand
{
public:
    /// The key at `frame` becomes `view` (added, or replacing the key already there). The document
    /// camera takes the view's projection, so the key renders what the view shows; a document
    /// without a camera gets `view` as its camera.
    static ChangeCameraKeys* setKey(Document* document, const render::Camera3D& view, std::int64_t frame);
    /// Removes the key at `frame`; nullptr when there is none.
    static ChangeCameraKeys* removeKey(Document* document, std::int64_t frame);
    /// Moves the key at `from` to frame `to` (the timeline's key drag); nullptr when there is no key
    /// at `from`. DocumentError when another key is at `to` or `to` is outside the scene.
    static ChangeCameraKeys* moveKey(Document* document, std::int64_t from, std::int64_t to);

    void redo() override;
    void undo() override;

private:
    ChangeCameraKeys(Document* document, const QString& text, std::optional<render::Camera3D> camera,
                     std::vector<render::CameraKey> keys);
    void apply(const std::optional<render::Camera3D>& camera, const std::vector<render::CameraKey>& keys);

    Document* m_document;
    std::optional<render::Camera3D> m_cameraBefore, m_cameraAfter;
    std::vector<render::CameraKey> m_keysBefore, m_keysAfter;
};

} // namespace ks::doc
