#pragma once

#include <QString>

#include <cstdint>

namespace ks::doc {

/// What kind of thing a change touched.
enum class ItemKind { Settings, ExportSettings, Source, Force, Shape, Keyframe, Obstacle };

enum class ChangeAction { Added, Removed, Modified, Reset };

/// The one notification Document emits per model change. The editor invalidates only cached
/// frames at or after `firstFrame` (0 for anything that changes the whole simulation).
struct ChangeEvent
{
    ItemKind kind = ItemKind::Settings;
    ChangeAction action = ChangeAction::Modified;
    std::uint32_t id = 0;   ///< the item's id (unused for Settings / ExportSettings / Reset)
    QString property;       ///< JSON path inside the item, e.g. hold.durationFrames; "" = all
    std::int64_t firstFrame = 0;
    bool affectsSimulation = true; ///< false for export settings and names
};

} // namespace ks::doc
