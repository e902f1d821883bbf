#pragma once

#include "document/change_event.h"
#include "document/fields/field.h"
#include "document/scene.h"

#include <QString>
#include <cstdint>
#include <vector>

namespace ks::ui {

/// One item of the scene by kind and id: what the editor's views select.
struct ItemRef
{
    doc::ItemKind kind = doc::ItemKind::Shape;
    std::uint32_t id = 0;
    friend bool operator==(const ItemRef&, const ItemRef&) = default;
};

/// The item kinds of a scene, in the outliner's order.
inline constexpr doc::ItemKind kItemKinds[] = {doc::ItemKind::Source, doc::ItemKind::Force,
                                               doc::ItemKind::Shape, doc::ItemKind::Keyframe,
                                               doc::ItemKind::Obstacle};

/// The ids of a kind's items in list order (the order the engine applies them in).
std::vector<std::uint32_t> itemIds(const doc::Scene& scene, doc::ItemKind kind);
/// The item's place in its list, -1 when it is not there.
int itemIndex(const doc::Scene& scene, ItemRef item);
/// "Sources", "Forces", ... (the outliner's group headings).
QString kindPlural(doc::ItemKind kind);
/// The item's name, or its kind and id when it has none ("keyframe 12").
QString displayName(const doc::Scene& scene, ItemRef item);
/// A name no other item of `kind` has, for a copy of an item named `name`: the name itself when it
/// is free (a paste into another document), else its stem numbered from 2 ("form Hi" -> "form Hi 2",
/// a copy of "form Hi 2" -> "form Hi 3"; a trailing number or " copy" is the stem's count, not
/// part of it). An empty name stays empty (shown by kind and id).
QString copyName(const doc::Scene& scene, doc::ItemKind kind, const QString& name);
/// The next free "<kind word> <n>" from 1 for a new item: "polygon 1", "polygon 2", "text 1".
QString numberedName(const doc::Scene& scene, doc::ItemKind kind, const QString& word);
/// The field holding the item's name, and its on/off switch (nullptr: the kind has none).
const doc::FieldInfo* nameField(doc::ItemKind kind);
const doc::FieldInfo* enabledField(doc::ItemKind kind);

} // namespace ks::ui
