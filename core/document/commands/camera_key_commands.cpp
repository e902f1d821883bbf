#include "document/commands/camera_key_commands.h"

#include "document/animation_json.h"
#include "document/document_error.h"
#include "document/fields/field_json.h"
#include "document/fields/item_fields.h"
#include "document/fields/settings_fields.h"
#include "sim/auto_handles.h"

namespace ks::doc {

namespace {

using settings_fields::CameraMotionField;
using settings_fields::keepCameraPlainValues;

} // namespace

ChangeCameraKeys* ChangeCameraKeys::setKey(Document* document, const render::Camera3D& view,
                                           std::int64_t frame)
{
    Settings s = document->scene().settings;
    render::Camera3D camera = s.camera.value_or(view);
    camera.projection = view.projection;
    s.camera = camera;
    Settings viewed = s;
    viewed.camera = view;
    for (const CameraMotionField& m : settings_fields::cameraMotionFields()) {
        sim::AnimationKey key; // smooth: Bézier with automatic handles
        key.time = static_cast<double>(frame);
        key.value = animationValue(m.field->get(viewed));
        key.interpolation = sim::Interpolation::Bezier;
        const auto it = s.animations.find(m.field->info.key);
        if (it == s.animations.end()) {
            sim::Animation animation;
            animation.components = animationComponents(m.field->info);
            animation.keys.push_back(key);
            s.animations[m.field->info.key] = animation;
            continue; // one key: its handles are already the automatic ones (flat, zero length)
        }
        sim::Animation& animation = it->second;
        std::vector<double> automatic = sim::autoHandleTimes(animation);
        if (const auto at = animation.keyAt(key.time)) {
            animation.keys[*at].value = key.value; // its interpolation and handles kept...
        } else {
            animation.insertKey(key);
            automatic.push_back(key.time);
        }
        sim::refreshAutoHandles(animation, automatic); // ...unless automatic: recomputed
    }
    keepCameraPlainValues(s);
    return new ChangeCameraKeys(document, QObject::tr("Key Camera at Frame %1").arg(frame), s);
}

ChangeCameraKeys* ChangeCameraKeys::removeKey(Document* document, std::int64_t frame)
{
    Settings s = document->scene().settings;
    bool removed = false;
    for (const CameraMotionField& m : settings_fields::cameraMotionFields()) {
        const auto it = s.animations.find(m.field->info.key);
        if (it == s.animations.end())
            continue;
        const auto at = it->second.keyAt(static_cast<double>(frame));
        if (!at)
            continue;
        removed = true;
        const std::vector<double> automatic = sim::autoHandleTimes(it->second);
        const sim::AnimationValue last = it->second.keys[*at].value;
        it->second.keys.erase(it->second.keys.begin() + static_cast<std::ptrdiff_t>(*at));
        sim::refreshAutoHandles(it->second, automatic); // the neighbours' automatic handles follow
        if (it->second.keys.empty()) {
            s.animations.erase(it);
            m.field->set(s, fieldValueOf(last, m.field->info)); // plain again, with that value
        }
    }
    if (!removed)
        return nullptr;
    keepCameraPlainValues(s);
    return new ChangeCameraKeys(document, QObject::tr("Remove Camera Key at Frame %1").arg(frame), s);
}

ChangeCameraKeys::ChangeCameraKeys(Document* document, const QString& text, const Settings& after)
    : QUndoCommand(text), m_document(document), m_before{document->scene().settings.camera,
                                                         document->scene().settings.animations},
      m_after{after.camera, after.animations}
{
    Scene probe = document->scene();
    probe.settings.camera = m_after.camera;
    probe.settings.animations = m_after.animations;
    checkEdit(probe, ItemKind::Settings, 0);
}

void ChangeCameraKeys::apply(const Side& side)
{
    Settings s = m_document->scene().settings;
    s.camera = side.camera;
    s.animations = side.animations;
    m_document->replaceSettings(s, QString::fromLatin1(settings_fields::cameraPosition.info.key));
}

void ChangeCameraKeys::redo()
{
    apply(m_after);
}

void ChangeCameraKeys::undo()
{
    apply(m_before);
}

} // namespace ks::doc
