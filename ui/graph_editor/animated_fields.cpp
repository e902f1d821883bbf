#include "graph_editor/animated_fields.h"

#include "document/animation_json.h"
#include "document/commands/animation_commands.h"
#include "document/document.h"
#include "document/document_error.h"
#include "document/fields/item_fields.h"

#include <QObject>
#include <QUndoCommand>
#include <algorithm>
#include <cmath>
#include <memory>

namespace ks::ui {

std::vector<const doc::FieldInfo*> animatableFields(const doc::Scene& scene, doc::ItemKind kind, std::uint32_t id)
{
    std::vector<const doc::FieldInfo*> out;
    for (const doc::FieldInfo* f : doc::fieldsOf(kind))
        if (doc::canAnimate(kind, *f) && doc::animationComponents(*f) > 0 && doc::fieldApplies(scene, kind, id, *f))
            out.push_back(f);
    return out;
}

const sim::Animation* editableKeys(const doc::Scene& scene, doc::ItemKind kind, std::uint32_t id,
                                   const doc::FieldInfo& field)
{
    const sim::Animation* a = doc::fieldAnimation(scene, kind, id, field);
    return a && !a->audio ? a : nullptr;
}

std::optional<sim::Animation> animationOf(const doc::Scene& scene, doc::ItemKind kind, std::uint32_t id,
                                          const doc::FieldInfo& field)
{
    if (const sim::Animation* a = doc::fieldAnimation(scene, kind, id, field))
        return *a;
    return std::nullopt;
}

QStringList componentNames(const doc::FieldInfo& field)
{
    switch (field.type) {
    // Component names are letters of these words (the axes, the colour channels).
    case doc::FieldType::Vec2: return QStringLiteral("xy").split(QString(), Qt::SkipEmptyParts);
    case doc::FieldType::Vec3: return QStringLiteral("xyz").split(QString(), Qt::SkipEmptyParts);
    case doc::FieldType::Color: return QStringLiteral("rgba").split(QString(), Qt::SkipEmptyParts);
    default: return {QString()};
    }
}

QUndoCommand* setAnimationCommand(doc::Document* document, doc::ItemKind kind, std::uint32_t id,
                                  const doc::FieldInfo& field, const std::optional<sim::Animation>& animation,
                                  const QString& text, int gesture)
{
    if (animationOf(document->scene(), kind, id, field) == animation)
        return nullptr;
    auto* c = new doc::SetFieldAnimation(document, kind, id, field, animation, gesture);
    c->setText(text);
    return c;
}

QUndoCommand* moveKeysCommand(doc::Document* document, doc::ItemKind kind, std::uint32_t id, int from, int to,
                              const QString& text, const std::vector<const doc::FieldInfo*>& only)
{
    if (from == to)
        return nullptr;
    // One step: a parent whose children move each field's key at `from`, each checked as it is made.
    // Children see the scene before the parent runs: they are independent fields, so that is exact.
    auto parent = std::make_unique<QUndoCommand>(text);
    const doc::Scene& scene = document->scene();
    for (const doc::FieldInfo* f : animatableFields(scene, kind, id)) {
        if (!only.empty() && std::find(only.begin(), only.end(), f) == only.end())
            continue;
        const sim::Animation* a = editableKeys(scene, kind, id, *f);
        const auto at = a ? a->keyAt(from) : std::nullopt;
        if (!at)
            continue;
        if (a->keyAt(to))
            throw doc::DocumentError(doc::itemPath(scene, kind, id) + QLatin1Char('.') + QLatin1String(f->key),
                                     QStringLiteral("already has a key at frame %1").arg(to));
        sim::Animation moved = *a;
        sim::AnimationKey k = moved.keys[*at];
        moved.keys.erase(moved.keys.begin() + static_cast<std::ptrdiff_t>(*at));
        k.time = to;
        moved.insertKey(k);
        new doc::SetFieldAnimation(document, kind, id, *f, moved, 0, parent.get());
    }
    if (parent->childCount() == 0)
        return nullptr;
    return parent.release();
}

KeyState keyState(const std::optional<sim::Animation>& animation, double frame)
{
    if (!animation)
        return KeyState::Plain;
    if (animation->audio)
        return KeyState::Driven;
    return animation->keyAt(frame) ? KeyState::OnKey : KeyState::Animated;
}

std::optional<sim::Animation> toggledKey(const std::optional<sim::Animation>& animation, int components,
                                         const sim::AnimationValue& value, double frame)
{
    sim::AnimationKey key;
    key.time = frame;
    key.value = value;
    if (!animation) {
        sim::Animation a;
        a.components = components;
        a.keys.push_back(key);
        return a;
    }
    sim::Animation a = *animation;
    if (const auto at = a.keyAt(frame)) {
        a.keys.erase(a.keys.begin() + static_cast<std::ptrdiff_t>(*at));
        if (a.keys.empty())
            return std::nullopt;
        return a;
    }
    key.value = a.evaluate(frame);
    a.insertKey(key);
    return a;
}

sim::Animation autoKeyed(sim::Animation animation, const sim::AnimationValue& value, double frame)
{
    if (const auto at = animation.keyAt(frame)) {
        animation.keys[*at].value = value;
        return animation;
    }
    sim::AnimationKey key;
    key.time = frame;
    key.value = value;
    // The new key continues the curve's kind: after a Bézier key it is Bézier too.
    const auto after = std::upper_bound(animation.keys.begin(), animation.keys.end(), frame,
                                        [](double t, const sim::AnimationKey& k) { return t < k.time; });
    if (after != animation.keys.begin())
        key.interpolation = (after - 1)->interpolation;
    animation.insertKey(key);
    return animation;
}

} // namespace ks::ui
