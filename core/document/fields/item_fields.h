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
