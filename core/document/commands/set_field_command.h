#pragma once

#include "document/document.h"
#include "document/fields/field.h"

#include <QUndoCommand>

#include <optional>

namespace ks::doc {

/// Sets one field of one item (or of the settings) to a typed value, e.g.
/// SetField(doc, ItemKind::Keyframe, 7, keyframe_fields::holdDuration.info, 30.0). The edit is
/// checked in the constructor as reading a file would check it (the field's range, the item's rules,
/// the cross-item rules; settings edits the whole scene): a refused value throws DocumentError and
/// nothing is pushed. Commands of the same non-zero `gesture` (one drag, one spin-box press) on the
/// same field merge into one undo step; separate edits stay separate steps.
///
/// One rule for a keyframe's times, however they are edited (the inspector, a timeline drag): when
/// its arrival + hold (arrival for an attribute keyframe) passes the scene's end, the scene is
/// extended to hold it in the same undo step, as Add and K do; `extendedTo()` says to how many frames.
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
    /// The scene's new length when this edit extends it (see above), else nullopt.
    std::optional<std::int64_t> extendedTo() const { return m_extendedTo; }

private:
    void apply(const FieldValue& value, std::int64_t durationFrames);
    /// The frames a keyframe edit needs the scene to have, when more than it has.
    std::optional<std::int64_t> framesNeeded(const Scene& probe) const;
    Document* m_document;
    ItemKind m_kind;
    std::uint32_t m_item;
    const FieldInfo* m_field;
    FieldValue m_before;
    FieldValue m_after;
    int m_gesture;
    std::int64_t m_durationBefore = 0;
    std::optional<std::int64_t> m_extendedTo;
};

} // namespace ks::doc
