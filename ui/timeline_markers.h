#pragma once

#include <QObject>

#include <functional>

class QStatusBar;
class QUndoCommand;

namespace ks::doc {
class Document;
}

namespace ks::ui {

class Timeline;

/// Keeps the timeline's markers and in/out play range and the document's (settings.markers,
/// settings.playRange) the same: the document's are shown, and every marker gesture (add at the
/// playhead, rename in place, drag, delete) and play range change on the timeline becomes one
/// undo command (doc::ChangeMarkers, doc::SetPlayRange). A refused edit is said in the status bar
/// and the timeline shows the document's again.
class TimelineMarkers : public QObject
{
    Q_OBJECT
public:
    TimelineMarkers(doc::Document* document, Timeline* timeline, QStatusBar* status, QObject* parent = nullptr);

    /// Shows the document's markers and play range on the timeline (after any document change).
    void sync();

public slots:
    /// A marker at the playhead (Timeline > Add Marker, M); the status bar names it.
    void addAtPlayhead();

private:
    void run(const std::function<QUndoCommand*()>& make);
    void addAt(int frame);

    doc::Document* m_document;
    Timeline* m_timeline;
    QStatusBar* m_status;
};

} // namespace ks::ui
