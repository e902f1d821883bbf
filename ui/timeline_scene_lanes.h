#pragma once

#include "document/scene.h"
#include "timeline.h"

#include <QVector>
#include <vector>

namespace ks::doc {
struct FieldInfo;
}

namespace ks::ui {

/// The timeline's lanes of the scene settings (issue 25), after the items' under a "Scene" header:
/// "Look" when any look field (exposure, size multiplier, glow, depth of field...) has keys, and
/// "Camera" when any camera field has; each carries its fields' keys merged (the row's diamonds)
/// and per field (the rows it expands into), as an item's lane does.
QVector<TimelineLane> sceneLanes(const doc::Scene& scene);

/// The settings' animatable fields a look or camera lane stands for, in the inspector's order:
/// the camera's (settings_fields::cameraMotionFields) for Camera, every other one for Look.
std::vector<const doc::FieldInfo*> sceneLaneFields(const doc::Scene& scene, TimelineLane::Kind kind);

} // namespace ks::ui
