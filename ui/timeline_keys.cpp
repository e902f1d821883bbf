#include "timeline_keys.h"

#include "document/animation_json.h"
#include "document/commands/animation_commands.h"
#include "document/document.h"
#include "document/document_error.h"
#include "document/fields/item_fields.h"
#include "graph_editor/animated_fields.h"
#include "timeline_lanes.h"

#include <QStatusBar>
#include <QUndoStack>

#include <algorithm>
#include <memory>

namespace ks::ui {

namespace {

/// The item's animatable field whose key is `key`, nullptr when none.
const doc::FieldInfo* fieldOf(const doc::Scene& scene, ItemRef item, const QString& key)
{
    for (const doc::FieldInfo* f : animatableFields(scene, item.kind, item.id))
        if (QLatin1String(f->key) == key)
            return f;
    return nullptr;
}

/// The fields a selected key stands for: its own, its row's, or every animatable one of its item.
std::vector<const doc::FieldInfo*> fieldsOf(const doc::Scene& scene, const SelectedKey& key)
{
    if (key.field)
        return {key.field};
    if (!key.row.empty())
        return key.row;
    return animatableFields(scene, key.item.kind, key.item.id);
}

// One child per (item, field) holding its whole new animation: children of one parent see the
// scene before the parent runs, so each field is changed by exactly one child.
struct FieldEdit
{
    ItemRef item;
    const doc::FieldInfo* field;
    std::optional<sim::Animation> animation;
};

QUndoCommand* commandOf(doc::Document* document, const std::vector<FieldEdit>& edits, const QString& text)
{
    if (edits.empty())
        return nullptr;
    auto parent = std::make_unique<QUndoCommand>(text);
    for (const FieldEdit& e : edits)
        new doc::SetFieldAnimation(document, e.item.kind, e.item.id, *e.field, e.animation, 0, parent.get());
    return parent.release();
}

// The edit of (item, field) in `edits`, made from the scene's animation when it is not there yet.
FieldEdit& editOf(std::vector<FieldEdit>& edits, const doc::Scene& scene, ItemRef item, const doc::FieldInfo* field)
{
    for (FieldEdit& e : edits)
        if (e.item == item && e.field == field)
            return e;
    edits.push_back({item, field, animationOf(scene, item.kind, item.id, *field)});
    return edits.back();
}

} // namespace

CopiedKeys copyKeys(const doc::Scene& scene, const KeySelection& selection)
{
    CopiedKeys out;
    if (selection.empty())
        return out;
    int first = selection.front().frame;
    for (const SelectedKey& s : selection)
        first = std::min(first, s.frame);
    for (const SelectedKey& s : selection)
        for (const doc::FieldInfo* f : fieldsOf(scene, s)) {
            const sim::Animation* a = editableKeys(scene, s.item.kind, s.item.id, *f);
            const auto at = a ? a->keyAt(s.frame) : std::nullopt;
            // A key selected twice (in its lane's row and in its field's) is copied once.
            const bool copied = std::any_of(out.keys.begin(), out.keys.end(), [&](const CopiedKeys::Key& k) {
                return k.item == s.item && k.field == f && k.key.time == s.frame - first;
            });
            if (at && !copied) {
                CopiedKeys::Key k{s.item, f, a->keys[*at]};
                k.key.time = s.frame - first;
                out.keys.push_back(k);
            }
        }
    return out;
}

QUndoCommand* removeKeysCommand(doc::Document* document, const KeySelection& selection, const QString& text)
{
    const doc::Scene& scene = document->scene();
    std::vector<FieldEdit> edits;
    for (const SelectedKey& s : selection)
        for (const doc::FieldInfo* f : fieldsOf(scene, s)) {
            const sim::Animation* a = editableKeys(scene, s.item.kind, s.item.id, *f);
            if (!a || !a->keyAt(s.frame))
                continue;
            FieldEdit& e = editOf(edits, scene, s.item, f);
            if (!e.animation)
                continue;
            if (const auto at = e.animation->keyAt(s.frame))
                e.animation->keys.erase(e.animation->keys.begin() + static_cast<std::ptrdiff_t>(*at));
            if (e.animation->keys.empty())
                e.animation.reset(); // plain again
        }
    return commandOf(document, edits, text);
}

QUndoCommand* pasteKeysCommand(doc::Document* document, const CopiedKeys& keys, int frame,
                               const std::optional<ItemRef>& target, const QString& text)
{
    const doc::Scene& scene = document->scene();
    std::vector<FieldEdit> edits;
    for (const CopiedKeys::Key& k : keys.keys) {
        const ItemRef item = target.value_or(k.item);
        // The field of the target item (another item of the same kind: the same field, if it applies).
        const auto fields = animatableFields(scene, item.kind, item.id);
        if (std::find(fields.begin(), fields.end(), k.field) == fields.end())
            continue;
        if (const sim::Animation* a = doc::fieldAnimation(scene, item.kind, item.id, *k.field); a && a->audio)
            continue; // the sound sets a driven field: Remove Driver or Bake to Keys first

        FieldEdit& e = editOf(edits, scene, item, k.field);
        sim::AnimationKey key = k.key;
        key.time = frame + k.key.time;
        if (!e.animation) {
            e.animation = sim::Animation{};
            e.animation->components = doc::animationComponents(*k.field);
        }
        e.animation->insertKey(key);
    }
    return commandOf(document, edits, text);
}

TimelineKeys::TimelineKeys(doc::Document* document, Timeline* timeline, QStatusBar* status, QObject* parent)
    : QObject(parent), m_document(document), m_timeline(timeline), m_status(status)
{
    connect(m_timeline, &Timeline::animationKeyMoved, this, &TimelineKeys::moveKeys);
    connect(m_timeline, &Timeline::animationKeysDeleteRequested, this, [this](const QVector<TimelineKeyRef>& keys) {
        push([&] {
            return removeKeysCommand(m_document, itemsOf(keys),
                                     keys.size() == 1 ? tr("Delete Keys at Frame %1").arg(keys.front().frame)
                                                      : tr("Delete %1 Keys").arg(keys.size()));
        });
    });
    connect(m_timeline, &Timeline::animationKeysCopyRequested, this, [this](const QVector<TimelineKeyRef>& keys) {
        m_clipboard = copyKeys(m_document->scene(), itemsOf(keys));
        m_timeline->setKeysCopied(!m_clipboard.empty());
        m_status->showMessage(tr("Copied %n key(s): Ctrl+V pastes them at the playhead.", nullptr,
                                 static_cast<int>(m_clipboard.keys.size())),
                              5000);
    });
    connect(m_timeline, &Timeline::animationKeysPasteRequested, this, [this](int frame) {
        // One item's keys go onto the selected lane's item when it is of the same kind.
        std::optional<ItemRef> target;
        const bool oneItem = !m_clipboard.empty()
                             && std::all_of(m_clipboard.keys.begin(), m_clipboard.keys.end(), [&](const CopiedKeys::Key& k) {
                                    return k.item == m_clipboard.keys.front().item;
                                });
        if (oneItem && m_timeline->selectedLane())
            for (const TimelineLane& lane : m_timeline->lanes())
                if (lane.id == *m_timeline->selectedLane())
                    if (const auto owner = laneFields(m_document->scene(), lane);
                        owner && owner->item.kind == m_clipboard.keys.front().item.kind)
                        target = owner->item;
        push([&] { return pasteKeysCommand(m_document, m_clipboard, frame, target, tr("Paste Keys at Frame %1").arg(frame)); });
    });
}

KeySelection TimelineKeys::itemsOf(const QVector<TimelineKeyRef>& keys) const
{
    const doc::Scene& scene = m_document->scene();
    KeySelection out;
    for (const TimelineKeyRef& k : keys)
        for (const TimelineLane& lane : m_timeline->lanes())
            if (lane.id == k.lane)
                if (const auto owner = laneFields(scene, lane)) {
                    const doc::FieldInfo* field = k.field.isEmpty() ? nullptr : fieldOf(scene, owner->item, k.field);
                    if (k.field.isEmpty())
                        out.push_back({owner->item, k.frame, nullptr, owner->fields});
                    else if (field)
                        out.push_back({owner->item, k.frame, field, {}});
                }
    return out;
}

void TimelineKeys::moveKeys(const TimelineLane& lane, const QString& field, int from, int to)
{
    const auto owner = laneFields(m_document->scene(), lane);
    if (!owner || owner->fields.empty())
        return;
    const doc::FieldInfo* only = field.isEmpty() ? nullptr : fieldOf(m_document->scene(), owner->item, field);
    if (!field.isEmpty() && !only)
        return;
    const QString what =
        only ? QStringLiteral("%1 %2").arg(lane.label, QString::fromUtf8(only->label)) : lane.label;
    push([&] {
        return moveKeysCommand(m_document, owner->item.kind, owner->item.id, from, to,
                               tr("Move %1 Keys to Frame %2").arg(what).arg(to),
                               only ? std::vector<const doc::FieldInfo*>{only} : owner->fields);
    });
    // A refused move leaves the document as it was: the diamond goes back where it has it.
    m_timeline->setLanes(lanesOf(m_document->scene()));
}

void TimelineKeys::push(const std::function<QUndoCommand*()>& make)
{
    try {
        if (QUndoCommand* command = make())
            m_document->undoStack()->push(command);
    } catch (const doc::DocumentError& e) {
        m_status->showMessage(doc::describeError(m_document->scene(), e), 8000);
    }
}

} // namespace ks::ui
