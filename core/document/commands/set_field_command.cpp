#include "document/commands/set_field_command.h"

#include "document/document_error.h"
#include "document/fields/field_json.h"
#include "document/fields/item_fields.h"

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
    checkFieldValue(m_after, field, pathOf(path, field), FieldContext{scene.settings.substeps});
    // Check now, on a copy, so a refused value changes nothing.
    Scene probe = scene;
    setField(probe, kind, id, field, m_after);
    checkEdit(probe, kind, id);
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

void SetField::apply(const FieldValue& value)
{
    const QString key = QString::fromLatin1(m_field->key);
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
    apply(m_after);
}

void SetField::undo()
{
    apply(m_before);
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
    return true;
}

} // namespace ks::doc
