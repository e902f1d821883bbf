#include "document/commands/set_camera_command.h"

#include "document/fields/item_fields.h"
#include "document/fields/settings_fields.h"

namespace ks::doc {

SetCamera::SetCamera(Document* document, std::optional<render::Camera3D> camera, QUndoCommand* parent)
    : QUndoCommand(camera ? QObject::tr("Set Render Camera") : QObject::tr("Clear Render Camera"), parent),
      m_document(document), m_before(document->scene().settings.camera), m_after(std::move(camera)),
      m_keysBefore(document->scene().settings.cameraKeys)
{
    Scene probe = document->scene();
    probe.settings.camera = m_after;
    if (!m_after)
        probe.settings.cameraKeys.clear();
    checkEdit(probe, ItemKind::Settings, 0);
}

void SetCamera::apply(const std::optional<render::Camera3D>& camera)
{
    Settings s = m_document->scene().settings;
    s.camera = camera;
    s.cameraKeys = camera ? m_keysBefore : std::vector<render::CameraKey>{};
    m_document->replaceSettings(s, QString::fromLatin1(settings_fields::cameraPosition.info.key));
}

void SetCamera::redo()
{
    apply(m_after);
}

void SetCamera::undo()
{
    apply(m_before);
}

} // namespace ks::doc
