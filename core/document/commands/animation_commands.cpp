#include "document/commands/animation_commands.h"

#include "document/animation_json.h"
#include "document/document_error.h"
#include "document/fields/field_json.h"
#include "document/fields/item_fields.h"

namespace ks::doc {

namespace {

constexpr int kSetAnimationId = 0x5341; // QUndoCommand::id(): commands of one id may merge

QString fieldPath(const Document* document, ItemKind kind, std::uint32_t id, const FieldInfo& field)
{
    return pathOf(itemPath(document->scene(), kind, id), field);
}

// The field's animation now, or a one-key animation of its plain value at `frame`.
sim::Animation currentOrPlain(const Document* document, ItemKind kind, std::uint32_t id, const FieldInfo& field)
{
    if (const sim::Animation* a = fieldAnimation(document->scene(), kind, id, field))
        return *a;
    sim::Animation out;
    out.components = animationComponents(field);
    return out;
}

const sim::Animation& animated(const Document* document, ItemKind kind, std::uint32_t id, const FieldInfo& field,
                               std::size_t index)
{
    const sim::Animation* a = fieldAnimation(document->scene(), kind, id, field);
    if (!a)
        throw DocumentError(fieldPath(document, kind, id, field), QStringLiteral("is not animated"));
    if (index >= a->keys.size())
        throw DocumentError(pathAt(pathOf(fieldPath(document, kind, id, field), QStringLiteral("keys")),
                                   static_cast<qsizetype>(index)),
                            QStringLiteral("there is no such key (the animation has %1)").arg(a->keys.size()));
    return *a;
}

} // namespace

SetFieldAnimation::SetFieldAnimation(Document* document, ItemKind kind, std::uint32_t id, const FieldInfo& field,
                                     std::optional<sim::Animation> animation, int gesture, QUndoCommand* parent)
    : QUndoCommand(animation ? QObject::tr("Animate %1").arg(QString::fromUtf8(field.label))
                             : QObject::tr("Remove the animation of %1").arg(QString::fromUtf8(field.label)),
                   parent),
      m_document(document), m_kind(kind), m_item(id), m_field(&field), m_after(std::move(animation)), m_gesture(gesture)
{
    const Scene& scene = document->scene();
    const QString path = fieldPath(document, kind, id, field);
    if (!canAnimate(kind, field))
        throw DocumentError(path, QStringLiteral("cannot be animated"));
    const std::optional<FieldValue> plain = fieldValue(scene, kind, id, field);
    if (!plain)
        throw DocumentError(itemPath(scene, kind, id), QStringLiteral("has no item %1").arg(id));
    if (const sim::Animation* a = fieldAnimation(scene, kind, id, field))
        m_beforeSide.animation = *a;
    m_beforeSide.plain = *plain;
    if (m_after)
        checkAnimation(*m_after, field, path);
    Scene probe = scene;
    setFieldAnimation(probe, kind, id, field, m_after);
    checkEdit(probe, kind, id);
    m_afterSide.animation = m_after;
    m_afterSide.plain = *fieldValue(probe, kind, id, field);
}

SetFieldAnimation* SetFieldAnimation::setKey(Document* document, ItemKind kind, std::uint32_t id, const FieldInfo& field,
                                             const sim::AnimationKey& key, int gesture)
{
    sim::Animation a = currentOrPlain(document, kind, id, field);
    a.insertKey(key);
    auto* c = new SetFieldAnimation(document, kind, id, field, std::move(a), gesture);
    c->setText(QObject::tr("Key %1").arg(QString::fromUtf8(field.label)));
    return c;
}

SetFieldAnimation* SetFieldAnimation::moveKey(Document* document, ItemKind kind, std::uint32_t id,
                                              const FieldInfo& field, std::size_t index, double frame,
                                              const sim::AnimationValue& value, int gesture)
{
    sim::Animation a = animated(document, kind, id, field, index);
    sim::AnimationKey key = a.keys[index];
    a.keys.erase(a.keys.begin() + static_cast<std::ptrdiff_t>(index));
    if (a.keyAt(frame))
        throw DocumentError(pathAt(pathOf(fieldPath(document, kind, id, field), QStringLiteral("keys")),
                                   static_cast<qsizetype>(index)),
                            QStringLiteral("another key is at frame %1").arg(frame));
    key.time = frame;
    key.value = value;
    a.insertKey(key);
    auto* c = new SetFieldAnimation(document, kind, id, field, std::move(a), gesture);
    c->setText(QObject::tr("Move a key of %1").arg(QString::fromUtf8(field.label)));
    return c;
}

SetFieldAnimation* SetFieldAnimation::removeKey(Document* document, ItemKind kind, std::uint32_t id,
                                                const FieldInfo& field, std::size_t index, int gesture)
{
    sim::Animation a = animated(document, kind, id, field, index);
    if (a.keys.size() == 1) {
        // The last key: the field becomes plain with its value.
        const sim::AnimationValue last = a.keys.front().value;
        auto* c = new SetFieldAnimation(document, kind, id, field, std::nullopt, gesture);
        c->m_afterSide.plain = fieldValueOf(last, field);
        c->setText(QObject::tr("Remove a key of %1").arg(QString::fromUtf8(field.label)));
        return c;
    }
    a.keys.erase(a.keys.begin() + static_cast<std::ptrdiff_t>(index));
    auto* c = new SetFieldAnimation(document, kind, id, field, std::move(a), gesture);
    c->setText(QObject::tr("Remove a key of %1").arg(QString::fromUtf8(field.label)));
    return c;
}

void SetFieldAnimation::apply(const Side& side)
{
    const QString key = QString::fromLatin1(m_field->key);
    if (m_kind == ItemKind::Settings) {
        Settings s = m_document->scene().settings;
        setField(s, *m_field, side.plain);
        setFieldAnimation(s, *m_field, side.animation);
        m_document->replaceSettings(s, key);
        return;
    }
    Item item = m_document->item(m_kind, m_item);
    setField(item, *m_field, side.plain);
    setFieldAnimation(item, *m_field, side.animation);
    m_document->replaceItem(item, key);
}

void SetFieldAnimation::redo()
{
    apply(m_afterSide);
}

void SetFieldAnimation::undo()
{
    apply(m_beforeSide);
}

int SetFieldAnimation::id() const
{
    return m_gesture != 0 ? kSetAnimationId : -1;
}

bool SetFieldAnimation::mergeWith(const QUndoCommand* other)
{
    const auto* o = static_cast<const SetFieldAnimation*>(other);
    if (o->m_gesture != m_gesture || o->m_kind != m_kind || o->m_item != m_item || o->m_field != m_field)
        return false;
    m_afterSide = o->m_afterSide;
    m_after = o->m_after;
    return true;
}

} // namespace ks::doc
