#include "timeline_scene_lanes.h"

#include "document/fields/settings_fields.h"
#include "graph_editor/animated_fields.h"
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

TimelineLane sceneLane(const doc::Scene& scene, TimelineLane::Kind kind)
{
    TimelineLane lane;
    lane.kind = kind;
    const bool look = kind == TimelineLane::Kind::Look;
    lane.id = look ? TimelineLane::kLookId : TimelineLane::kCameraId;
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
