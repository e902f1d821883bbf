#include "document/commands/camera_key_commands.h"

#include "document/document_error.h"
#include "document/fields/field_json.h"
#include "document/fields/item_fields.h"
#include "document/fields/settings_fields.h"

#include <algorithm>

namespace ks::doc {

namespace {

auto keyAt(std::vector<render::CameraKey>& keys, std::int64_t frame)
{
    return std::lower_bound(keys.begin(), keys.end(), frame,
                            [](const render::CameraKey& k, std::int64_t f) { return k.frame < f; });
}

} // namespace

ChangeCameraKeys* ChangeCameraKeys::setKey(Document* document, const render::Camera3D& view, std::int64_t frame)
{
    const Settings& s = document->scene().settings;
    render::Camera3D camera = s.camera.value_or(view);
    camera.projection = view.projection;
    std::vector<render::CameraKey> keys = s.cameraKeys;
    const auto at = keyAt(keys, frame);
    if (at != keys.end() && at->frame == frame)
        *at = render::CameraKey::of(view, frame);
    else
        keys.insert(at, render::CameraKey::of(view, frame));
    return new ChangeCameraKeys(document, QObject::tr("Set Camera Key at Frame %1").arg(frame), camera,
                                std::move(keys));
}

ChangeCameraKeys* ChangeCameraKeys::removeKey(Document* document, std::int64_t frame)
{
    const Settings& s = document->scene().settings;
    std::vector<render::CameraKey> keys = s.cameraKeys;
    const auto at = keyAt(keys, frame);
    if (at == keys.end() || at->frame != frame)
        return nullptr;
    keys.erase(at);
    return new ChangeCameraKeys(document, QObject::tr("Remove Camera Key at Frame %1").arg(frame), s.camera,
                                std::move(keys));
}

ChangeCameraKeys* ChangeCameraKeys::moveKey(Document* document, std::int64_t from, std::int64_t to)
{
    const Settings& s = document->scene().settings;
    std::vector<render::CameraKey> keys = s.cameraKeys;
    const auto at = keyAt(keys, from);
    if (at == keys.end() || at->frame != from)
        return nullptr;
    // A key's frame is the first field of its table (settings_fields::cameraKeyFields).
    const QString path = pathOf(pathAt(pathOf(QStringLiteral("settings"), settings_fields::cameraKeys.info), at - keys.begin()),
                                settings_fields::cameraKeyFields().front()->info);
    if (to < 0 || to >= s.durationFrames)
        throw DocumentError(path, QStringLiteral("must be in [0, %1] (got %2)").arg(s.durationFrames - 1).arg(to));
    const auto there = keyAt(keys, to);
    if (there != keys.end() && there->frame == to && there != at)
        throw DocumentError(path, QStringLiteral("another key is at frame %1").arg(to));
    render::CameraKey moved = *at;
    moved.frame = to;
    keys.erase(at);
    keys.insert(keyAt(keys, to), moved);
    return new ChangeCameraKeys(document, QObject::tr("Move Camera Key to Frame %1").arg(to), s.camera,
                                std::move(keys));
}

ChangeCameraKeys::ChangeCameraKeys(Document* document, const QString& text, std::optional<render::Camera3D> camera,
                                   std::vector<render::CameraKey> keys)
    : QUndoCommand(text), m_document(document), m_cameraBefore(document->scene().settings.camera),
      m_cameraAfter(std::move(camera)), m_keysBefore(document->scene().settings.cameraKeys),
      m_keysAfter(std::move(keys))
{
    Scene probe = document->scene();
    probe.settings.camera = m_cameraAfter;
    probe.settings.cameraKeys = m_keysAfter;
    checkEdit(probe, ItemKind::Settings, 0);
}

void ChangeCameraKeys::apply(const std::optional<render::Camera3D>& camera, const std::vector<render::CameraKey>& keys)
{
    Settings s = m_document->scene().settings;
    s.camera = camera;
    s.cameraKeys = keys;
    m_document->replaceSettings(s, QString::fromLatin1(settings_fields::cameraKeys.info.key));
}

void ChangeCameraKeys::redo()
{
    apply(m_cameraAfter, m_keysAfter);
}

void ChangeCameraKeys::undo()
{
    apply(m_cameraBefore, m_keysBefore);
}

} // namespace ks::doc
