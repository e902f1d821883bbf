#include "document/commands/marker_commands.h"

#include "document/document_error.h"
#include "document/fields/field_json.h"
#include "document/fields/item_fields.h"
#include "document/fields/settings_fields.h"

#include <algorithm>

namespace ks::doc {

namespace {

auto markerAt(std::vector<Marker>& markers, std::int64_t frame)
{
    return std::lower_bound(markers.begin(), markers.end(), frame,
                            [](const Marker& m, std::int64_t f) { return m.frame < f; });
}

bool hasMarker(std::vector<Marker>& markers, std::int64_t frame)
{
    const auto at = markerAt(markers, frame);
    return at != markers.end() && at->frame == frame;
}

/// "M1", "M2", ...: the first that no marker has.
QString freeName(const std::vector<Marker>& markers)
{
    for (int n = 1;; ++n) {
        const QString name = QStringLiteral("M%1").arg(n);
        if (std::none_of(markers.begin(), markers.end(), [&](const Marker& m) { return m.name == name; }))
            return name;
    }
}

} // namespace

ChangeMarkers* ChangeMarkers::add(Document* document, std::int64_t frame, QString name)
{
    std::vector<Marker> markers = document->scene().settings.markers;
    if (hasMarker(markers, frame))
        return nullptr;
    if (name.isEmpty())
        name = freeName(markers);
    const auto at = markerAt(markers, frame);
    markers.insert(at, Marker{frame, name});
    return new ChangeMarkers(document, QObject::tr("Add Marker “%1” at Frame %2").arg(name).arg(frame),
                             std::move(markers));
}

ChangeMarkers* ChangeMarkers::rename(Document* document, std::int64_t frame, const QString& name)
{
    std::vector<Marker> markers = document->scene().settings.markers;
    const auto at = markerAt(markers, frame);
    if (at == markers.end() || at->frame != frame || at->name == name)
        return nullptr;
    const QString old = at->name;
    at->name = name;
    return new ChangeMarkers(document, QObject::tr("Rename Marker “%1” to “%2”").arg(old, name), std::move(markers));
}

ChangeMarkers* ChangeMarkers::move(Document* document, std::int64_t from, std::int64_t to)
{
    const Settings& s = document->scene().settings;
    std::vector<Marker> markers = s.markers;
    const auto at = markerAt(markers, from);
    if (at == markers.end() || at->frame != from || from == to)
        return nullptr;
    const QString path =
        pathOf(pathAt(pathOf(QStringLiteral("settings"), settings_fields::markers.info), at - markers.begin()),
               settings_fields::markerFields().front()->info);
    if (to < 0 || to >= s.durationFrames)
        throw DocumentError(path, QStringLiteral("must be in [0, %1] (got %2)").arg(s.durationFrames - 1).arg(to));
    if (hasMarker(markers, to))
        throw DocumentError(path, QStringLiteral("another marker is at frame %1").arg(to));
    Marker moved = *at;
    moved.frame = to;
    markers.erase(at);
    markers.insert(markerAt(markers, to), moved);
    return new ChangeMarkers(document, QObject::tr("Move Marker “%1” to Frame %2").arg(moved.name).arg(to),
                             std::move(markers));
}

ChangeMarkers* ChangeMarkers::remove(Document* document, std::int64_t frame)
{
    std::vector<Marker> markers = document->scene().settings.markers;
    const auto at = markerAt(markers, frame);
    if (at == markers.end() || at->frame != frame)
        return nullptr;
    const QString name = at->name;
    markers.erase(at);
    return new ChangeMarkers(document, QObject::tr("Delete Marker “%1”").arg(name), std::move(markers));
}

ChangeMarkers::ChangeMarkers(Document* document, const QString& text, std::vector<Marker> markers)
    : QUndoCommand(text), m_document(document), m_before(document->scene().settings.markers),
      m_after(std::move(markers))
{
    Scene probe = document->scene();
    probe.settings.markers = m_after;
    checkEdit(probe, ItemKind::Settings, 0);
}

void ChangeMarkers::apply(const std::vector<Marker>& markers)
{
    Settings s = m_document->scene().settings;
    s.markers = markers;
    m_document->replaceSettings(s, QString::fromLatin1(settings_fields::markers.info.key));
}

void ChangeMarkers::redo()
{
    apply(m_after);
}

void ChangeMarkers::undo()
{
    apply(m_before);
}

} // namespace ks::doc
