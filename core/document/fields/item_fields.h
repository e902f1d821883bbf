#pragma once

#include "document/change_event.h"
#include "document/document_error.h"
#include "document/document.h"
#include "document/fields/field.h"
#include "document/scene.h"

#include <optional>
#include <vector>

namespace ks::doc {

// The field descriptions of every item kind behind one interface, for the editor (inspector rows,
// typed edit commands, error messages in words) and for tests that walk every field.
// ItemKind::Settings and ItemKind::ExportSettings ignore the id.

/// The fields of one kind of item, in reading order.
std::vector<const FieldInfo*> fieldsOf(ItemKind kind);
/// The field of `kind` whose key is `key` (nullptr when none): for tests and scripts.
const FieldInfo* findField(ItemKind kind, const QString& key);
/// The value the field takes when a file leaves it out (a default-made item's).
FieldValue defaultValue(ItemKind kind, const FieldInfo& field);
/// The value of a field of an item (nullopt when the scene has no such item).
std::optional<FieldValue> fieldValue(const Scene& scene, ItemKind kind, std::uint32_t id, const FieldInfo& field);
/// Whether the field means something for that item (a hold for a position keyframe, not for an
/// attribute one).
bool fieldApplies(const Scene& scene, ItemKind kind, std::uint32_t id, const FieldInfo& field);
/// Sets a field of an item of `scene` without any check (DocumentError for an unknown item).
void setField(Scene& scene, ItemKind kind, std::uint32_t id, const FieldInfo& field, const FieldValue& value);
/// Sets a field of one item value, or of settings (DocumentError when the field is not theirs).
void setField(Item& item, const FieldInfo& field, const FieldValue& value);
void setField(Settings& settings, const FieldInfo& field, const FieldValue& value);
void setField(ExportSettings& settings, const FieldInfo& field, const FieldValue& value);
/// Animated fields (issue 25; document/animation_json.h for the file form). Key times are frames.
/// Whether the field of that item holds an animation (false for a plain field or no such item).
bool isAnimated(const Scene& scene, ItemKind kind, std::uint32_t id, const FieldInfo& field);
/// The field's animation, nullptr when it is plain (or there is no such item). The pointer lives
/// until the scene changes.
const sim::Animation* fieldAnimation(const Scene& scene, ItemKind kind, std::uint32_t id, const FieldInfo& field);
/// Whether that kind of item can hold an animation in this field (the field is `animatable` and
/// the kind keeps animations).
bool canAnimate(ItemKind kind, const FieldInfo& field);
/// The field's value at `frame`: its animation evaluated there, else its plain value (nullopt when
/// there is no such item).
std::optional<FieldValue> fieldValueAt(const Scene& scene, ItemKind kind, std::uint32_t id, const FieldInfo& field,
                                       double frame);
/// Sets (an animation) or clears (nullopt) the field's animation of an item value, without checks.
/// Setting also sets the plain value to the first key's value; clearing leaves the plain value as
/// it is. DocumentError when the kind keeps no animations or the field is not animatable.
void setFieldAnimation(Item& item, const FieldInfo& field, const std::optional<sim::Animation>& animation);
void setFieldAnimation(Settings& settings, const FieldInfo& field, const std::optional<sim::Animation>& animation);
void setFieldAnimation(Scene& scene, ItemKind kind, std::uint32_t id, const FieldInfo& field,
                       const std::optional<sim::Animation>& animation);

/// Everything reading a document checks, for a scene in memory: every field's range, the rules
/// between fields of an item, and the cross-item rules. Throws DocumentError with the JSON path.
void checkScene(const Scene& scene);
/// The checks of one item (its fields and rules) and the cross-item rules: what an edit of that
/// item must pass. Settings edits check the whole scene (frames must stay on the new step grid).
void checkEdit(const Scene& scene, ItemKind kind, std::uint32_t id);
/// The item's name ("" for none, and for the settings).
QString itemName(const Scene& scene, ItemKind kind, std::uint32_t id);
/// The JSON path of an item ("keyframes[2]", "settings").
QString itemPath(const Scene& scene, ItemKind kind, std::uint32_t id);
/// A refused edit in an artist's words: the item's kind and name and the field's label, e.g.
/// "Keyframe “form Hi”: Arrival must be after activation" (the CLI keeps the JSON path).
QString describeError(const Scene& scene, const DocumentError& error);

/// The field reference of docs/file-format.md (a Markdown table per item kind), made from the
/// descriptions; a test keeps the doc equal to it.
QString fieldReferenceMarkdown();

} // namespace ks::doc
