#pragma once

#include "document/document.h"
#include "item_ref.h"
#include "timeline.h"

#include <QVector>
#include <optional>

class QUndoCommand;

namespace ks::ui {

/// The timeline's lanes for `scene`: one per keyframe (travel, hold, release), force (its active
/// span; no end: to the last frame), source (its emission: a rate source from its start until the
/// last particle is out, an all-at-start one a single frame) and, when the camera has keys, one
/// lane of camera keys. An item's lane carries its animated fields' keys, merged and per field.
/// Frames are rounded to whole frames, as the timeline draws them.
QVector<TimelineLane> lanesOf(const doc::Scene& scene);

/// The item a lane shows; nullopt for the camera lane (its keys belong to the settings).
std::optional<ItemRef> itemOfLane(const TimelineLane& lane);

/// The command that gives the document the times the dragged `lane` shows (one edge or the whole
/// lane; a camera key), nullptr when they already agree. Commands that merge carry `gesture`.
/// Throws DocumentError, naming the field, when the document refuses the times.
QUndoCommand* laneEditCommand(doc::Document* document, const TimelineLane& lane, int gesture);

} // namespace ks::ui
