#pragma once

#include "item_ref.h"
#include "sim/animation.h"
#include "timeline.h"

#include <QObject>
#include <QString>
#include <QVector>

#include <functional>
#include <optional>
#include <vector>

class QStatusBar;
class QUndoCommand;

namespace ks::doc {
class Document;
struct FieldInfo;
} // namespace ks::doc

namespace ks::ui {

/// Animation keys copied from the timeline (issue 25): every animated field's key at each copied
/// frame of each item, its time relative to the earliest copied frame (interpolation and handles
/// kept).
struct CopiedKeys
{
    struct Key
    {
        ItemRef item;
        const doc::FieldInfo* field = nullptr;
        sim::AnimationKey key; ///< time: frames after the earliest copied key
    };
    std::vector<Key> keys;
    bool empty() const { return keys.empty(); }
};

/// A selected key of an item: at `frame`, of `field`, or when nullptr of every field of `row` (a
/// lane's row: the look lane's are the settings' look fields), of every animated field of the item
/// when `row` is empty too.
struct SelectedKey
{
    ItemRef item;
    int frame = 0;
    const doc::FieldInfo* field = nullptr;
    std::vector<const doc::FieldInfo*> row;
};
using KeySelection = std::vector<SelectedKey>;

/// The keys of `selection` in `scene`.
CopiedKeys copyKeys(const doc::Scene& scene, const KeySelection& selection);
/// One undo step removing the selected keys (a field left without keys becomes plain); nullptr
/// when there is none.
QUndoCommand* removeKeysCommand(doc::Document* document, const KeySelection& selection, const QString& text);
/// One undo step pasting `keys` with the earliest at `frame` (a key already at a frame is
/// replaced), onto their own items, or all onto `target` when given (the fields it has); nullptr
/// when nothing applies. DocumentError when the document refuses the result.
QUndoCommand* pasteKeysCommand(doc::Document* document, const CopiedKeys& keys, int frame,
                               const std::optional<ItemRef>& target, const QString& text);

/// Connects the timeline's key gestures to the document, for items' lanes and the scene's look and
/// camera lanes alike: a dragged diamond moves its keys (a lane row's: every field's of the lane
/// at that frame; a field row's: that field's), Delete removes the selected
/// keys, Ctrl+C copies them, Ctrl+V pastes them at the playhead (onto the selected lane's item when
/// the keys came from one item of its kind, else onto their own items), each one undo step.
class TimelineKeys : public QObject
{
    Q_OBJECT
public:
    TimelineKeys(doc::Document* document, Timeline* timeline, QStatusBar* status, QObject* parent = nullptr);

    const CopiedKeys& clipboard() const { return m_clipboard; }

private:
    KeySelection itemsOf(const QVector<TimelineKeyRef>& keys) const;
    void moveKeys(const TimelineLane& lane, const QString& field, int from, int to);
    /// Pushes what `make` returns; a refusal (DocumentError) is said in the status bar.
    void push(const std::function<QUndoCommand*()>& make);

    doc::Document* m_document;
    Timeline* m_timeline;
    QStatusBar* m_status;
    CopiedKeys m_clipboard;
};

} // namespace ks::ui
