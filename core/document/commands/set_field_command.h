#pragma once

#include "document/document.h"
#include "document/fields/field.h"

#include <QUndoCommand>

namespace ks::doc {

/// Sets one field of one item (or of the settings) to a typed value, e.g.
/// SetField(doc, ItemKind::Keyframe, 7, keyframe_fields::holdDuration.info, 30.0). The edit is
/// checked in the constructor as reading a file would check it (the field's range, the item's rules,
/// the cross-item rules; settings edits the whole scene): a refused value throws DocumentError and
/// nothing is pushed. Commands of the same non-zero `gesture` (one drag, one spin-box press) on the
/// same field merge into one undo step; separate edits stay separate steps.
class SetField : public QUndoCommand
{
public:
    SetField(Document* document, ItemKind kind, std::uint32_t id, const FieldInfo& field, FieldValue value,
             int gesture = 0, QUndoCommand* parent = nullptr);
    /// The same from a field's key and a JSON value (scripts, tests, the inspector's edit()):
    /// DocumentError for an unknown key or a value the field refuses.
    static SetField* fromJson(Document* document, ItemKind kind, std::uint32_t id, const QString& key,
                              const QJsonValue& value, int gesture = 0);
    void redo() override;
    void undo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand* other) override;

private:
    void apply(const FieldValue& value);
    Document* m_document;
    ItemKind m_kind;
    std::uint32_t m_item;
    const FieldInfo* m_field;
    FieldValue m_before;
    FieldValue m_after;
    int m_gesture;
};

} // namespace ks::doc
