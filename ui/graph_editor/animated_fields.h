#pragma once

#include "document/change_event.h"
#include "document/fields/field.h"
#include "document/scene.h"
#include "sim/animation.h"

#include <QString>
#include <QStringList>
#include <optional>
#include <vector>

class QUndoCommand;

namespace ks::doc {
class Document;
}

namespace ks::ui {

/// The editor's view of the model's animations (issue 25): which fields of an item can be
/// animated, the animation a field holds, and the undoable command that changes it. Items are
/// (kind, id); ItemKind::Settings is the scene settings (the look fields).

/// The animatable fields of the item that apply to it, in the inspector's order.
std::vector<const doc::FieldInfo*> animatableFields(const doc::Scene& scene, doc::ItemKind kind, std::uint32_t id);
/// The animation the field holds, nullopt when it holds a plain value.
std::optional<sim::Animation> animationOf(const doc::Scene& scene, doc::ItemKind kind, std::uint32_t id,
                                          const doc::FieldInfo& field);
/// The field's keys as the timeline and the graph editor edit them: nullptr when the field holds a
/// plain value or follows the sound (a driver's one key is no key to drag, copy or delete; Bake to
/// Keys gives it keys).
const sim::Animation* editableKeys(const doc::Scene& scene, doc::ItemKind kind, std::uint32_t id,
                                   const doc::FieldInfo& field);
/// The name of each component of the field: x y z, r g b a, or one empty name for a number.
QStringList componentNames(const doc::FieldInfo& field);
/// The command giving the field `animation` (nullopt: a plain value again, the field's value at
/// `plainAt`... the first key's); commands of the same non-zero `gesture` merge. DocumentError
/// (naming the key, e.g. forces[0].strength.keys[2].frame) when the document refuses it.
QUndoCommand* setAnimationCommand(doc::Document* document, doc::ItemKind kind, std::uint32_t id,
                                  const doc::FieldInfo& field, const std::optional<sim::Animation>& animation,
                                  const QString& text, int gesture = 0);

} // namespace ks::ui

namespace ks::ui {

/// The key button's view of a field at a frame.
enum class KeyState {
    Plain,    ///< holds a plain value: the button keys it
    Animated, ///< animated, no key at this frame
    OnKey,    ///< animated with a key at this frame
    Driven,   ///< follows the soundtrack (sim::AudioDriver): no keys to toggle
};
KeyState keyState(const std::optional<sim::Animation>& animation, double frame);

/// The key button's toggle at `frame`: a plain field becomes an animation of one key holding
/// `value`; an animated one gets a key there holding its value at that frame, or, when a key is
/// there, loses it (the last key gone: nullopt, a plain value again).
std::optional<sim::Animation> toggledKey(const std::optional<sim::Animation>& animation, int components,
                                         const sim::AnimationValue& value, double frame);
/// Auto-key: an edit of an animated field at `frame` moves the key there to `value`, elsewhere
/// adds a key holding it (linear, or Bézier with flat handles when its neighbours are Bézier).
sim::Animation autoKeyed(sim::Animation animation, const sim::AnimationValue& value, double frame);
/// The command moving every key at frame `from` of the item's animated fields (of those in `only`
/// when it is not empty: a field row's drag, the look lane's) to `to` (the timeline's diamond
/// drag), one undo step; nullptr when no key is at `from`. DocumentError when a field has another
/// key at `to`.
QUndoCommand* moveKeysCommand(doc::Document* document, doc::ItemKind kind, std::uint32_t id, int from, int to,
                              const QString& text, const std::vector<const doc::FieldInfo*>& only = {});

} // namespace ks::ui
