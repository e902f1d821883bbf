#pragma once

#include "document/document.h"
#include "item_ref.h"
#include "timeline.h"

#include <QVector>
#include <optional>
#include <vector>

class QUndoCommand;

namespace ks::ui {

/// The timeline's lanes for `scene`: one per keyframe (travel, hold, release), force (its active
/// span; no end: to the last frame), source (its emission: a rate source from its start until the
/// last particle is out, an all-at-start one a single frame) and, when the camera has keys, one
/// the scene settings' look and camera lanes when they have keys (timeline_scene_lanes). A lane
/// carries its animated fields' keys, merged and per field. Frames are rounded to whole frames, as
/// the timeline draws them.
QVector<TimelineLane> lanesOf(const doc::Scene& scene);

/// The item a lane shows; nullopt for the look and camera lanes (their keys are the settings').
std::optional<ItemRef> itemOfLane(const TimelineLane& lane);

/// Whose keys a lane's row shows: the item (ItemKind::Settings for the look and camera lanes) and
/// the animatable fields its row stands for (an item's: all of them; the look's or the camera's:
/// theirs of the settings').
struct LaneFields
{
    ItemRef item;
    std::vector<const doc::FieldInfo*> fields;
};
std::optional<LaneFields> laneFields(const doc::Scene& scene, const TimelineLane& lane);

/// Gives `lane` the keys of `fields` of the item: merged into its animationKeys and a row per
/// field holding keys (a driven field, whose keys are the sound's, gets none).
void addAnimationRows(TimelineLane& lane, const doc::Scene& scene, doc::ItemKind kind, std::uint32_t id,
                      const std::vector<const doc::FieldInfo*>& fields);

/// The command that gives the document the times the dragged `lane` shows (one edge or the whole
/// lane), nullptr when they already agree (the look and camera lanes have no span: their keys
/// move through timeline_keys). Commands that merge carry `gesture`.
/// Throws DocumentError, naming the field, when the document refuses the times.
QUndoCommand* laneEditCommand(doc::Document* document, const TimelineLane& lane, int gesture);

} // namespace ks::ui
