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

/// The keys of `selection` (items and frames) in `scene`.
CopiedKeys copyKeys(const doc::Scene& scene, const std::vector<std::pair<ItemRef, int>>& selection);
/// One undo step removing every animated field's key at the selected frames of the selected items
/// (a field left without keys becomes plain); nullptr when there is none.
QUndoCommand* removeKeysCommand(doc::Document* document, const std::vector<std::pair<ItemRef, int>>& selection,
                                const QString& text);
/// One undo step pasting `keys` with the earliest at `frame` (a key already at a frame is
/// replaced), onto their own items, or all onto `target` when given (the fields it has); nullptr
/// when nothing applies. DocumentError when the document refuses the result.
QUndoCommand* pasteKeysCommand(doc::Document* document, const CopiedKeys& keys, int frame,
                               const std::optional<ItemRef>& target, const QString& text);

/// Connects the timeline's key selection gestures to the document: Delete removes the selected
/// keys, Ctrl+C copies them, Ctrl+V pastes them at the playhead (onto the selected lane's item when
/// the keys came from one item of its kind, else onto their own items), each one undo step.
class TimelineKeys : public QObject
{
    Q_OBJECT
public:
    TimelineKeys(doc::Document* document, Timeline* timeline, QStatusBar* status, QObject* parent = nullptr);

    const CopiedKeys& clipboard() const { return m_clipboard; }

private:
    std::vector<std::pair<ItemRef, int>> itemsOf(const QVector<TimelineKeyRef>& keys) const;
    /// Pushes what `make` returns; a refusal (DocumentError) is said in the status bar.
    void push(const std::function<QUndoCommand*()>& make);

    doc::Document* m_document;
    Timeline* m_timeline;
    QStatusBar* m_status;
    CopiedKeys m_clipboard;
};

} // namespace ks::ui
