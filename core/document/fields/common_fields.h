#pragma once

#include "document/fields/field.h"

namespace ks::doc {

/// JSON keys that more than one kind of item has, each spelled once: every kind's table names
/// them from here (a key of one kind only is spelled in that kind's table).
namespace keys {
inline constexpr char id[] = "id";
inline constexpr char name[] = "name";
inline constexpr char kind[] = "kind";
inline constexpr char enabled[] = "enabled";
inline constexpr char center[] = "center";
inline constexpr char radius[] = "radius";
inline constexpr char halfExtents[] = "halfExtents";
inline constexpr char velocity[] = "velocity";
inline constexpr char seed[] = "seed";
inline constexpr char count[] = "count";
inline constexpr char shape[] = "shape";
inline constexpr char fromShape[] = "fromShape";
inline constexpr char startFrame[] = "startFrame";
inline constexpr char color[] = "color";
inline constexpr char direction[] = "direction";
inline constexpr char position[] = "position";
} // namespace keys

/// The fields every item has alike: its id (set when it is made), its name (what the outliner
/// shows; renaming re-simulates nothing) and, for those that can be switched off, "enabled".
inline constexpr FieldInfo kIdInfo{.key = keys::id, .label = "Id",
                                   .help = "The item's number, unique in the document; other items refer to "
                                       "it by this number.",
                                   .type = FieldType::Integer, .lo = 0, .hi = kMaxId,
                                   .required = true, .fixed = true};
inline constexpr FieldInfo kNameInfo{.key = keys::name, .label = "Name",
                                     .help = "What the outliner, the timeline and messages call this item; "
                                         "renaming changes nothing in the simulation.",
                                     .type = FieldType::Text, .cosmetic = true};
inline constexpr FieldInfo kEnabledInfo{.key = keys::enabled, .label = "Enabled",
                                        .help = "Off: the item is kept in the document but has no effect on "
                                            "the particles.",
                                        .type = FieldType::Bool};

} // namespace ks::doc
