#pragma once

#include "document/fields/field.h"
#include "document/scene.h"

#include <QWidget>
#include <cstdint>
#include <utility>
#include <vector>

class QVBoxLayout;
class QPushButton;

namespace ks::doc {
class Document;
}

namespace ks::ui {

class FieldEditor;

/// The inspector's rows for a density keyframe's target areas (doc::keyframe_fields::densityAreas):
/// one group per area with an editor for each of its fields that applies to its kind
/// (doc::keyframe_fields::areaFields(): a shape area's shape and depth, a box's centre and half
/// size, a sphere's centre and radius; the particle count and share), a button that removes the
/// area, one that adds an area on the first shape of the scene and ones that add a box or a sphere
/// in the middle of the view. Every change replaces the keyframe through one doc::ReplaceItem
/// command, checked as reading a file would check it.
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
    void addArea(doc::AreaKind kind);
    void removeArea(std::size_t index);
    void push(const doc::Keyframe& edited, const QString& text);

    doc::Document* m_document;
    std::uint32_t m_id;
    QVBoxLayout* m_rows = nullptr;
    QPushButton* m_add = nullptr;
    QPushButton* m_addBox = nullptr;
    QPushButton* m_addSphere = nullptr;
    std::vector<doc::AreaKind> m_shownKinds; ///< the kind of each area shown
    /// Per area, its shown fields (those of areaFields() that apply) with their editors.
    std::vector<std::vector<std::pair<const doc::Field<doc::DensityArea>*, FieldEditor*>>> m_editors;
};

} // namespace ks::ui
