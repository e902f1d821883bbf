#pragma once

#include "document/document.h"

#include <QUndoCommand>
#include <vector>

namespace ks::doc {

/// Changes the timeline's markers (settings.markers) in one undo step: add, rename, move, remove.
/// Checked in the constructor as reading a file would check it (DocumentError naming the field,
/// e.g. settings.markers[1].frame; nothing pushed). Markers are cosmetic: nothing re-simulates.
class ChangeMarkers : public QUndoCommand
{
public:
    /// A marker at `frame` named `name` (an empty name: "M1", "M2", ... the first free); nullptr
    /// when a marker is already there.
    static ChangeMarkers* add(Document* document, std::int64_t frame, QString name = {});
    /// Renames the marker at `frame`; nullptr when there is none or the name is the same.
    static ChangeMarkers* rename(Document* document, std::int64_t frame, const QString& name);
    /// Moves the marker at `from` to `to` (the ruler's drag); nullptr when there is none at `from`
    /// or `to == from`. DocumentError when another marker is at `to` or `to` is outside the shot.
    static ChangeMarkers* move(Document* document, std::int64_t from, std::int64_t to);
    /// Removes the marker at `frame`; nullptr when there is none.
    static ChangeMarkers* remove(Document* document, std::int64_t frame);

    void redo() override;
    void undo() override;

private:
    ChangeMarkers(Document* document, const QString& text, std::vector<Marker> markers);
    void apply(const std::vector<Marker>& markers);

    Document* m_document;
    std::vector<Marker> m_before, m_after;
};

} // namespace ks::doc
