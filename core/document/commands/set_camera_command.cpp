#include "document/commands/set_camera_command.h"

#include "document/fields/item_fields.h"
#include "document/fields/settings_fields.h"

namespace ks::doc {

SetCamera::SetCamera(Document* document, std::optional<render::Camera3D> camera, QUndoCommand* parent)
    : QUndoCommand(camera ? QObject::tr("Set Render Camera") : QObject::tr("Clear Render Camera"), parent),
      m_document(document), m_before(document->scene().settings.camera), m_after(std::move(camera)),
      m_animationsBefore(document->scene().settings.animations)
{
    Scene probe = document->scene();
    if (m_after) {
        probe.settings.camera = m_after;
        settings_fields::keepCameraPlainValues(probe.settings);
    } else
        settings_fields::cameraPosition.set(probe.settings, FieldValue{}); // its animations go with it
    checkEdit(probe, ItemKind::Settings, 0);
}

void SetCamera::apply(const std::optional<render::Camera3D>& camera)
{
    Settings s = m_document->scene().settings;
    s.animations = m_animationsBefore;
    if (camera) {
        s.camera = camera;
        settings_fields::keepCameraPlainValues(s);
    } else
        settings_fields::cameraPosition.set(s, FieldValue{}); // its animations go with it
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
