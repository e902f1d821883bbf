#pragma once

#include "document/scene.h"

#include <QWidget>
#include <cstdint>
#include <vector>

class QVBoxLayout;
class QPushButton;

namespace ks::doc {
class Document;
}

namespace ks::ui {

class FieldEditor;

/// The inspector's rows for a density keyframe's target areas (doc::keyframe_fields::densityAreas):
/// one group per area with an editor for each of its fields (doc::keyframe_fields::areaFields(): the
/// area's shape, depth, particle count and share), a button that removes the area and one that
/// adds an area on the first shape of the scene. Every change replaces the keyframe through one
/// doc::ReplaceItem command, checked as reading a file would check it.
class DensityAreasEditor : public QWidget
{
    Q_OBJECT
public:
    DensityAreasEditor(doc::Document* document, std::uint32_t keyframeId, QWidget* parent);

    /// Shows the document's areas: values in place when the number of areas is unchanged.
    void sync();

signals:
    /// A change the document refused, and why in words (doc::describeError).
    void refused(const QString& message);

private:
    void rebuildRows();
    void addArea();
    void removeArea(std::size_t index);
    void push(const doc::Keyframe& edited, const QString& text);

    doc::Document* m_document;
    std::uint32_t m_id;
    QVBoxLayout* m_rows = nullptr;
    QPushButton* m_add = nullptr;
    std::size_t m_shownAreas = 0;
    std::vector<std::vector<FieldEditor*>> m_editors; ///< per area, per field of areaFields()
};

} // namespace ks::ui
