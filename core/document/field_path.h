#pragma once

#include "document/change_event.h"
#include "document/fields/field.h"
#include "document/scene.h"

#include <QJsonValue>
#include <QString>

#include <cstdint>
#include <optional>

namespace ks::doc {

// Fields named by a path, for scripts (the Python module) and `keyswarm wedge --vary`:
//   forces[turbulence].strength    an item by name, id or (forces, obstacles: unique) kind
//   keyframes[6].hold.stiffness    a nested key is the field's own dotted key
//   settings.look.exposure         the scene settings; export.lastFrame the export settings
//   seed                           a bare key is a settings key
// Values are JSON values, read with the file reader's checks and messages (readFieldValue), so a
// script gets exactly the error a file with that value would give, at the document's JSON path.

/// The list an item kind lives in ("forces"); "settings", "export".
QString listName(ItemKind kind);
/// The kind of a list name ("forces" -> Force); nullopt for an unknown one.
std::optional<ItemKind> kindOfList(const QString& name);

/// The id of the item of `kind` that `selector` names: its id ("6"), its name ("turbulence"), or,
/// for forces and obstacles, its kind when exactly one item has it. Throws DocumentError at
/// `<list>[<selector>]` when none (or, for a kind, several) match.
std::uint32_t findItem(const Scene& scene, ItemKind kind, const QString& selector);

/// A resolved field path.
struct FieldAddress
{
    ItemKind kind = ItemKind::Settings;
    std::uint32_t id = 0;            ///< unused for settings
    const FieldInfo* field = nullptr;
    QString jsonPath;                ///< "forces[0].strength": the path the file reader would name
};

/// Resolves a path like the ones above. Throws DocumentError naming the path for an unknown list,
/// item or key.
FieldAddress resolveFieldPath(const Scene& scene, const QString& path);

/// The JSON path of a field of an item ("forces[0].strength", "settings.look.exposure").
QString fieldJsonPath(const Scene& scene, ItemKind kind, std::uint32_t id, const FieldInfo& field);

/// The field's value as the file holds it (an enum by name, a colour as [r, g, b, a]); Null for
/// an unset optional field.
QJsonValue fieldJson(const Scene& scene, ItemKind kind, std::uint32_t id, const FieldInfo& field);

/// Sets the field from its JSON value with everything reading a file checks (type, range, the
/// rules between the item's fields and across items). Throws DocumentError at the JSON path; the
/// scene is unchanged then. Null unsets an optional field.
void setFieldJson(Scene& scene, ItemKind kind, std::uint32_t id, const FieldInfo& field, const QJsonValue& value);

/// Adds an item of `kind` read from `json` as a file's item (its id: the given one, else the
/// smallest unused), appended to its list; checked as a file would be. Returns the id.
std::uint32_t addItemJson(Scene& scene, ItemKind kind, QJsonObject json);
/// Removes the item; refused (DocumentError, scene unchanged) when others use it.
void removeItem(Scene& scene, ItemKind kind, std::uint32_t id);

} // namespace ks::doc
