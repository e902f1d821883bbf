#include "document/commands/set_field_command.h"

#include "document/document_error.h"
#include "document/fields/field_json.h"
#include "document/fields/item_fields.h"
#include "document/fields/keyframe_fields.h"
#include "document/fields/settings_fields.h"

#include <cmath>

namespace ks::doc {

namespace {

constexpr int kSetFieldId = 0x5346; // QUndoCommand::id(): commands of one id may merge

} // namespace

SetField::SetField(Document* document, ItemKind kind, std::uint32_t id, const FieldInfo& field, FieldValue value,
                   int gesture, QUndoCommand* parent)
    : QUndoCommand(QObject::tr("Set %1").arg(QString::fromUtf8(field.label)), parent), m_document(document),
      m_kind(kind), m_item(id), m_field(&field), m_after(std::move(value)), m_gesture(gesture)
{
    const Scene& scene = document->scene();
    const QString path = itemPath(scene, kind, id);
    if (field.fixed)
        throw DocumentError(pathOf(path, QString::fromLatin1(field.key)), QStringLiteral("never changes"));
    const std::optional<FieldValue> before = fieldValue(scene, kind, id, field);
    if (!before)
        throw DocumentError(path, QStringLiteral("has no item %1").arg(id));
    m_before = *before;
    m_after = toFieldKind(std::move(m_after), field, pathOf(path, field));
    checkFieldValue(m_after, field, pathOf(path, field), FieldContext{scene.settings.substeps});
    // Check now, on a copy, so a refused value changes nothing.
    Scene probe = scene;
    setField(probe, kind, id, field, m_after);
    m_durationBefore = scene.settings.durationFrames;
    m_extendedTo = framesNeeded(probe);
    if (m_extendedTo) {
        probe.settings.durationFrames = *m_extendedTo;
        checkEdit(probe, ItemKind::Settings, 0);
        setText(QObject::tr("%1 (scene extended to %2 frames)").arg(text()).arg(*m_extendedTo));
    }
    checkEdit(probe, kind, id);
}

std::optional<std::int64_t> SetField::framesNeeded(const Scene& probe) const
{
    if (m_kind != ItemKind::Keyframe)
        return std::nullopt;
    if (m_field != &keyframe_fields::activation.info && m_field != &keyframe_fields::arrival.info
        && m_field != &keyframe_fields::holdDuration.info)
        return std::nullopt;
    const Keyframe* k = probe.findKeyframe(m_item);
    if (!k)
        return std::nullopt;
    const bool holds = k->kind != sim::KeyframeKind::Attribute;
    const double end = k->arrival + (holds ? k->hold.durationFrames : 0.0);
    const auto needed = static_cast<std::int64_t>(std::ceil(end)) + 1;
    if (!std::isfinite(end) || needed <= probe.settings.durationFrames)
        return std::nullopt;
    return needed;
}

SetField* SetField::fromJson(Document* document, ItemKind kind, std::uint32_t id, const QString& key,
                            const QJsonValue& value, int gesture)
{
    const QString path = pathOf(itemPath(document->scene(), kind, id), key);
    const FieldInfo* field = findField(kind, key);
    if (!field)
        throw DocumentError(path, QStringLiteral("unknown field"));
    const FieldContext context{document->scene().settings.substeps};
    return new SetField(document, kind, id, *field, readFieldValue(value, *field, path, context), gesture);
}

void SetField::apply(const FieldValue& value, std::int64_t durationFrames)
{
    const QString key = QString::fromLatin1(m_field->key);
    if (m_extendedTo) {
        Settings s = m_document->scene().settings;
        s.durationFrames = durationFrames;
        m_document->replaceSettings(s, QString::fromLatin1(settings_fields::durationFrames.info.key));
    }
    switch (m_kind) {
    case ItemKind::Settings: {
        Settings s = m_document->scene().settings;
        setField(s, *m_field, value);
        m_document->replaceSettings(s, key);
        return;
    }
    case ItemKind::ExportSettings: {
        ExportSettings e = m_document->scene().exportSettings;
        setField(e, *m_field, value);
        m_document->replaceExportSettings(e, key);
        return;
    }
    default: {
        Item item = m_document->item(m_kind, m_item);
        setField(item, *m_field, value);
        m_document->replaceItem(item, key);
        return;
    }
    }
}

void SetField::redo()
{
    apply(m_after, m_extendedTo.value_or(m_durationBefore));
}

void SetField::undo()
{
    apply(m_before, m_durationBefore);
}

int SetField::id() const
{
    return m_gesture != 0 ? kSetFieldId : -1;
}

bool SetField::mergeWith(const QUndoCommand* other)
{
    const auto* o = static_cast<const SetField*>(other);
    if (o->m_gesture != m_gesture || o->m_kind != m_kind || o->m_item != m_item || o->m_field != m_field)
        return false;
    m_after = o->m_after;
    // A drag past the end extends the scene once: to the longest the gesture needed.
    if (o->m_extendedTo)
        m_extendedTo = std::max(m_extendedTo.value_or(0), *o->m_extendedTo);
    return true;
}

} // namespace ks::doc
