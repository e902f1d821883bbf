#pragma once

// Undoable edits of animated fields (issue 25). Each is one SetFieldAnimation: the field's whole
// animation before and after, checked in the constructor on a copy of the scene exactly as reading
// a file would check it (DocumentError, nothing pushed, for a refused edit). Times are frames.
//
//   new SetFieldAnimation(doc, kind, id, field, animation)   set or replace the animation
//   new SetFieldAnimation(doc, kind, id, field, std::nullopt) make the field plain again (it keeps
//                                                            its plain value: the first key's)
//   SetFieldAnimation::setKey(doc, kind, id, field, key)     add a key, or replace the key at the
//                                                            same frame; a plain field becomes
//                                                            animated with this one key
//   SetFieldAnimation::moveKey(doc, kind, id, field, index, frame, value)
//                                                            a key to another frame and value (its
//                                                            interpolation and handles kept);
//                                                            refused onto another key's frame
//   SetFieldAnimation::removeKey(doc, kind, id, field, index) removing the last key makes the field
//                                                            plain with that key's value
// Commands of the same non-zero `gesture` on the same field merge into one undo step (one drag of
// a key or a handle), as SetField's do.

#include "document/document.h"
#include "document/fields/field.h"
#include "sim/animation.h"

#include <QUndoCommand>

#include <optional>

namespace ks::doc {

class SetFieldAnimation : public QUndoCommand
{
public:
    SetFieldAnimation(Document* document, ItemKind kind, std::uint32_t id, const FieldInfo& field,
                      std::optional<sim::Animation> animation, int gesture = 0, QUndoCommand* parent = nullptr);

    static SetFieldAnimation* setKey(Document* document, ItemKind kind, std::uint32_t id, const FieldInfo& field,
                                     const sim::AnimationKey& key, int gesture = 0);
    static SetFieldAnimation* moveKey(Document* document, ItemKind kind, std::uint32_t id, const FieldInfo& field,
                                      std::size_t index, double frame, const sim::AnimationValue& value,
                                      int gesture = 0);
    static SetFieldAnimation* removeKey(Document* document, ItemKind kind, std::uint32_t id, const FieldInfo& field,
                                        std::size_t index, int gesture = 0);

    void redo() override;
    void undo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand* other) override;

    /// The animation after the edit (nullopt: the field is plain).
    const std::optional<sim::Animation>& animation() const { return m_after; }

private:
    struct Side
    {
        std::optional<sim::Animation> animation;
        FieldValue plain;
    };
    void apply(const Side& side);
    Document* m_document;
    ItemKind m_kind;
    std::uint32_t m_item;
    const FieldInfo* m_field;
    Side m_beforeSide;
    Side m_afterSide;
    std::optional<sim::Animation> m_after;
    int m_gesture;
};

} // namespace ks::doc
