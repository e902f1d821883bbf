#include "timeline_markers.h"

#include "document/commands/marker_commands.h"
#include "document/commands/set_play_range_command.h"
#include "document/document.h"
#include "document/document_error.h"
#include "timeline.h"

#include <QStatusBar>
#include <QUndoStack>

namespace ks::ui {

TimelineMarkers::TimelineMarkers(doc::Document* document, Timeline* timeline, QStatusBar* status, QObject* parent)
    : QObject(parent), m_document(document), m_timeline(timeline), m_status(status)
{
    connect(m_timeline, &Timeline::addMarkerRequested, this, &TimelineMarkers::addAt);
    connect(m_timeline, &Timeline::markerMoved, this,
            [this](int from, int to) { run([=, this] { return doc::ChangeMarkers::move(m_document, from, to); }); });
    connect(m_timeline, &Timeline::markerRenamed, this, [this](int frame, const QString& name) {
        run([=, this] { return doc::ChangeMarkers::rename(m_document, frame, name); });
    });
    connect(m_timeline, &Timeline::markerDeleteRequested, this,
            [this](int frame) { run([=, this] { return doc::ChangeMarkers::remove(m_document, frame); }); });
    connect(m_timeline, &Timeline::playRangeEdited, this, [this](int in, int out) {
        const auto inFrame = in >= 0 ? std::optional<std::int64_t>(in) : std::nullopt;
        const auto outFrame = out >= 0 && in >= 0 ? std::optional<std::int64_t>(out) : std::nullopt;
        run([=, this]() -> QUndoCommand* {
            return doc::SetPlayRange::holds(m_document, inFrame, outFrame)
                       ? nullptr
                       : new doc::SetPlayRange(m_document, inFrame, outFrame);
        });
    });
}

void TimelineMarkers::run(const std::function<QUndoCommand*()>& make)
{
    // The command factories check the edit (DocumentError) before anything is pushed.
    try {
        if (QUndoCommand* command = make())
            m_document->undoStack()->push(command);
    } catch (const doc::DocumentError& e) {
        m_status->showMessage(QString::fromStdString(e.what()), 8000);
    }
    sync();
}

void TimelineMarkers::addAt(int frame)
{
    try {
        QUndoCommand* command = doc::ChangeMarkers::add(m_document, frame);
        if (!command) {
            m_status->showMessage(tr("A marker is already at frame %1.").arg(frame), 5000);
            return;
        }
        const QString text = command->text();
        m_document->undoStack()->push(command);
        sync();
        m_status->showMessage(tr("%1: double-click its flag to rename it.").arg(text), 5000);
    } catch (const doc::DocumentError& e) {
        m_status->showMessage(QString::fromStdString(e.what()), 8000);
        sync();
    }
}

void TimelineMarkers::addAtPlayhead()
{
    addAt(m_timeline->currentFrame());
}

void TimelineMarkers::sync()
{
    const doc::Settings& s = m_document->scene().settings;
    QVector<TimelineMarker> markers;
    for (const doc::Marker& m : s.markers)
        markers.push_back({static_cast<int>(m.frame), m.name});
    m_timeline->setMarkers(markers);
    if (s.playIn && s.playOut)
        m_timeline->setPlayRange(static_cast<int>(*s.playIn), static_cast<int>(*s.playOut));
    else
        m_timeline->setPlayRange(-1, -1);
}

} // namespace ks::ui
