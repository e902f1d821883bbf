#include "timeline_scene_lanes.h"

#include "document/fields/settings_fields.h"
#include "graph_editor/animated_fields.h"
#include "item_ref.h"
#include "timeline_lanes.h"

#include <QCoreApplication>
#include <algorithm>

namespace ks::ui {

namespace {

bool isCameraField(const doc::FieldInfo* f)
{
    const auto camera = doc::settings_fields::cameraMotionFields();
    return std::any_of(camera.begin(), camera.end(),
                       [&](const doc::settings_fields::CameraMotionField& m) { return &m.field->info == f; });
}

/// `id`, or the first id below it that no item of the scene has and `used` does not hold: a file
/// may give an item any id, and the timeline tells lanes apart by id.
std::uint32_t freeId(const doc::Scene& scene, std::uint32_t id, std::vector<std::uint32_t> used)
{
    for (const doc::ItemKind kind : kItemKinds)
        for (const std::uint32_t i : itemIds(scene, kind))
            used.push_back(i);
    while (std::find(used.begin(), used.end(), id) != used.end())
        --id;
    return id;
}

TimelineLane sceneLane(const doc::Scene& scene, TimelineLane::Kind kind)
{
    TimelineLane lane;
    lane.kind = kind;
    const bool look = kind == TimelineLane::Kind::Look;
    const std::uint32_t lookId = freeId(scene, TimelineLane::kLookId, {});
    lane.id = look ? lookId : freeId(scene, TimelineLane::kCameraId, {lookId});
    lane.label = QCoreApplication::translate("ks::ui::TimelineLanes", look ? "Look" : "Camera");
    addAnimationRows(lane, scene, doc::ItemKind::Settings, 0, sceneLaneFields(scene, kind));
    if (!lane.animationKeys.isEmpty()) {
        lane.activation = lane.animationKeys.front();
        lane.arrival = lane.animationKeys.back();
    }
    return lane;
}

} // namespace

std::vector<const doc::FieldInfo*> sceneLaneFields(const doc::Scene& scene, TimelineLane::Kind kind)
{
    std::vector<const doc::FieldInfo*> out;
    if (kind != TimelineLane::Kind::Look && kind != TimelineLane::Kind::Camera)
        return out;
    for (const doc::FieldInfo* f : animatableFields(scene, doc::ItemKind::Settings, 0))
        if (isCameraField(f) == (kind == TimelineLane::Kind::Camera))
            out.push_back(f);
    return out;
}

QVector<TimelineLane> sceneLanes(const doc::Scene& scene)
{
    QVector<TimelineLane> lanes;
    for (const TimelineLane::Kind kind : {TimelineLane::Kind::Look, TimelineLane::Kind::Camera})
        if (TimelineLane lane = sceneLane(scene, kind); !lane.animationKeys.isEmpty())
            lanes.push_back(lane);
    return lanes;
}

} // namespace ks::ui
