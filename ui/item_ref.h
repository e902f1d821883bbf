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
/// The field holding the item's name, and its on/off switch (nullptr: the kind has none).
const doc::FieldInfo* nameField(doc::ItemKind kind);
const doc::FieldInfo* enabledField(doc::ItemKind kind);

} // namespace ks::ui
