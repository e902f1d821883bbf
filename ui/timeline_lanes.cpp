#include "timeline_lanes.h"

#include "document/commands/item_commands.h"
#include "document/commands/keyframe_commands.h"
#include "document/commands/set_field_command.h"
#include "document/fields/force_fields.h"
#include "document/fields/item_fields.h"
#include "document/fields/keyframe_fields.h"
#include "document/fields/source_fields.h"
#include "graph_editor/animated_fields.h"
#include "timeline_scene_lanes.h"

#include <QCoreApplication>
#include <algorithm>
#include <cmath>

namespace ks::ui {

namespace {

int whole(double frames)
{
    return static_cast<int>(std::lround(frames));
}

QString tr(const char* text)
{
    return QCoreApplication::translate("ks::ui::TimelineLanes", text);
}

/// How many particles a source emits when the document alone says so (an image or shape source
/// learns its count from the shape): nullopt then.
std::optional<double> emittedCount(const doc::Source& s)
{
    if (s.fromShape)
        return std::nullopt;
    if (s.def.shape == sim::SourceShape::Points)
        return static_cast<double>(s.def.points.size());
    return static_cast<double>(s.def.count);
}

TimelineLane keyframeLane(const doc::Keyframe& k)
{
    TimelineLane lane;
    lane.id = k.id;
    lane.label = k.name.empty() ? tr("keyframe %1").arg(k.id) : QString::fromStdString(k.name);
    lane.activation = whole(k.activation);
    lane.arrival = whole(k.arrival);
    lane.hold = whole(k.hold.durationFrames);
    lane.releases = k.kind != sim::KeyframeKind::Attribute;
    return lane;
}

TimelineLane forceLane(const doc::Force& f, int last)
{
    TimelineLane lane;
    lane.id = f.def.id;
    lane.label = f.def.name.empty() ? tr("force %1").arg(f.def.id) : QString::fromStdString(f.def.name);
    lane.kind = TimelineLane::Kind::Force;
    lane.activation = whole(f.startFrame);
    lane.arrival = f.endFrame ? whole(*f.endFrame) : last;
    return lane;
}

TimelineLane sourceLane(const doc::Source& s, int fps)
{
    TimelineLane lane;
    lane.id = s.def.id;
    lane.label = s.def.name.empty() ? tr("source %1").arg(s.def.id) : QString::fromStdString(s.def.name);
    lane.kind = TimelineLane::Kind::Source;
    lane.activation = whole(s.startFrame);
    // The start edge moves the emission whole; a rate source's end edge sets how fast it emits.
    lane.startEdge = false;
    const std::optional<double> count = emittedCount(s);
    const bool rate = s.def.emission == sim::EmissionMode::Rate && count && s.def.rate > 0.0;
    lane.endEdge = rate;
    lane.arrival = lane.activation + (rate ? std::max(1, whole(*count / s.def.rate * fps)) : 1);
    return lane;
}

QUndoCommand* keyframeEdit(doc::Document* document, const doc::Keyframe& k, const TimelineLane& lane, int gesture)
{
    const double duration = k.arrival - k.activation;
    if (lane.activation != k.activation && std::abs((lane.arrival - lane.activation) - duration) < 1e-9)
        return new doc::MoveKeyframe(document, k.id, lane.activation - k.activation);
    const auto set = [&](const doc::FieldInfo& field, int frames) {
        return new doc::SetField(document, doc::ItemKind::Keyframe, k.id, field, frames, gesture);
    };
    if (lane.activation != k.activation)
        return set(doc::keyframe_fields::activation.info, lane.activation);
    if (lane.arrival != k.arrival)
        return set(doc::keyframe_fields::arrival.info, lane.arrival);
    if (lane.hold != k.hold.durationFrames)
        return set(doc::keyframe_fields::holdDuration.info, lane.hold);
    return nullptr;
}

QUndoCommand* forceEdit(doc::Document* document, const doc::Force& f, const TimelineLane& lane, int gesture, int last)
{
    const TimelineLane now = forceLane(f, last);
    if (lane.activation != now.activation && lane.arrival - lane.activation == now.arrival - now.activation) {
        // The whole span moved: both ends in one edit (a force without an end keeps none).
        doc::Force moved = f;
        moved.startFrame = lane.activation;
        if (moved.endFrame)
            moved.endFrame = lane.arrival;
        return new doc::ReplaceItem(document, moved, tr("Move %1").arg(lane.label), gesture);
    }
    if (lane.activation != now.activation)
        return new doc::SetField(document, doc::ItemKind::Force, f.def.id, doc::force_fields::startFrame.info,
                                 lane.activation, gesture);
    if (lane.arrival != now.arrival)
        return new doc::SetField(document, doc::ItemKind::Force, f.def.id, doc::force_fields::endFrame.info,
                                 lane.arrival, gesture);
    return nullptr;
}

QUndoCommand* sourceEdit(doc::Document* document, const doc::Source& s, const TimelineLane& lane, int gesture)
{
    const TimelineLane now = sourceLane(s, document->scene().settings.fps);
    if (lane.activation != now.activation)
        return new doc::SetField(document, doc::ItemKind::Source, s.def.id, doc::source_fields::startFrame.info,
                                 lane.activation, gesture);
    if (lane.arrival != now.arrival && now.endEdge) {
        // The last particle leaves at the end edge: count / rate seconds after the start.
        const double seconds = (lane.arrival - lane.activation) / static_cast<double>(document->scene().settings.fps);
        return new doc::SetField(document, doc::ItemKind::Source, s.def.id, doc::source_fields::rate.info,
                                 *emittedCount(s) / seconds, gesture);
    }
    return nullptr;
}

} // namespace

QVector<TimelineLane> lanesOf(const doc::Scene& scene)
{
    const int last = static_cast<int>(std::max<std::int64_t>(1, scene.settings.durationFrames)) - 1;
    QVector<TimelineLane> lanes;
    for (const doc::Keyframe& k : scene.keyframes)
        lanes.push_back(keyframeLane(k));
    for (const doc::Force& f : scene.forces)
        lanes.push_back(forceLane(f, last));
    for (const doc::Source& s : scene.sources)
        lanes.push_back(sourceLane(s, scene.settings.fps));
    // The items' animated fields' keys (issue 25), as diamonds along their lanes (every field's
    // keys merged) and each animated field's own, for the lane's field rows.
    for (TimelineLane& lane : lanes)
        if (const auto item = itemOfLane(lane))
            addAnimationRows(lane, scene, item->kind, item->id, animatableFields(scene, item->kind, item->id));
    // The scene settings' look and camera keys (issue 25).
    lanes += sceneLanes(scene);
    return lanes;
}

std::optional<ItemRef> itemOfLane(const TimelineLane& lane)
{
    switch (lane.kind) {
    case TimelineLane::Kind::Keyframe: return ItemRef{doc::ItemKind::Keyframe, lane.id};
    case TimelineLane::Kind::Force: return ItemRef{doc::ItemKind::Force, lane.id};
    case TimelineLane::Kind::Source: return ItemRef{doc::ItemKind::Source, lane.id};
    case TimelineLane::Kind::Look:
    case TimelineLane::Kind::Camera: break;
    }
    return std::nullopt;
}

std::optional<LaneFields> laneFields(const doc::Scene& scene, const TimelineLane& lane)
{
    if (lane.isScene())
        return LaneFields{ItemRef{doc::ItemKind::Settings, 0}, sceneLaneFields(scene, lane.kind)};
    if (const auto item = itemOfLane(lane))
        return LaneFields{*item, animatableFields(scene, item->kind, item->id)};
    return std::nullopt;
}

void addAnimationRows(TimelineLane& lane, const doc::Scene& scene, doc::ItemKind kind, std::uint32_t id,
                      const std::vector<const doc::FieldInfo*>& fields)
{
    std::vector<int> frames;
    for (const doc::FieldInfo* f : fields)
        if (const sim::Animation* a = editableKeys(scene, kind, id, *f)) { // a driver: no row
            TimelineFieldRow row{QString::fromLatin1(f->key), QString::fromUtf8(f->label), {}};
            for (const sim::AnimationKey& k : a->keys) {
                row.keys.push_back(whole(k.time));
                frames.push_back(whole(k.time));
            }
            lane.fields.push_back(row);
        }
    std::sort(frames.begin(), frames.end());
    frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
    lane.animationKeys = QVector<int>(frames.begin(), frames.end());
}

QUndoCommand* laneEditCommand(doc::Document* document, const TimelineLane& lane, int gesture)
{
    const doc::Scene& scene = document->scene();
    switch (lane.kind) {
    case TimelineLane::Kind::Keyframe:
        if (const doc::Keyframe* k = scene.findKeyframe(lane.id))
            return keyframeEdit(document, *k, lane, gesture);
        return nullptr;
    case TimelineLane::Kind::Force:
        if (const doc::Force* f = scene.findForce(lane.id))
            return forceEdit(document, *f, lane, gesture,
                             static_cast<int>(std::max<std::int64_t>(1, scene.settings.durationFrames)) - 1);
        return nullptr;
    case TimelineLane::Kind::Source:
        if (const doc::Source* s = scene.findSource(lane.id))
            return sourceEdit(document, *s, lane, gesture);
        return nullptr;
    case TimelineLane::Kind::Look:
    case TimelineLane::Kind::Camera: return nullptr;
    }
    return nullptr;
}

} // namespace ks::ui
