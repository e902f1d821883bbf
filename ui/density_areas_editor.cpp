#include "density_areas_editor.h"

#include "document/commands/item_commands.h"
#include "document/document.h"
#include "document/document_error.h"
#include "document/fields/item_fields.h"
#include "document/fields/keyframe_fields.h"
#include "field_editor.h"

#include <QFormLayout>
#include <QGroupBox>
#include <QPushButton>
#include <QUndoStack>
#include <QVBoxLayout>

namespace ks::ui {

namespace {

/// The edited keyframe (the inspector shows this editor only while it exists).
const doc::Keyframe& keyframeOf(const doc::Document& d, std::uint32_t id)
{
    return *d.scene().findKeyframe(id);
}

} // namespace

DensityAreasEditor::DensityAreasEditor(doc::Document* document, std::uint32_t keyframeId, QWidget* parent)
    : QWidget(parent), m_document(document), m_id(keyframeId)
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    m_rows = new QVBoxLayout;
    layout->addLayout(m_rows);
    m_add = new QPushButton(tr("Add area"), this);
    m_add->setObjectName(QStringLiteral("addDensityArea"));
    m_add->setToolTip(tr("Adds a target area on the scene's first shape"));
    connect(m_add, &QPushButton::clicked, this, &DensityAreasEditor::addArea);
    layout->addWidget(m_add);
    rebuildRows();
}

void DensityAreasEditor::sync()
{
    const doc::Keyframe& k = keyframeOf(*m_document, m_id);
    if (k.density.areas.size() != m_shownAreas) {
        rebuildRows();
        return;
    }
    const auto fields = doc::keyframe_fields::areaFields();
    for (std::size_t a = 0; a < k.density.areas.size(); ++a)
        for (std::size_t f = 0; f < fields.size(); ++f)
            m_editors[a][f]->setValue(fields[f]->get(k.density.areas[a]));
    m_add->setEnabled(!m_document->scene().shapes.empty());
}

void DensityAreasEditor::rebuildRows()
{
    while (QLayoutItem* item = m_rows->takeAt(0)) {
        if (QWidget* w = item->widget()) {
            w->hide();
            w->deleteLater(); // the editor whose signal led here may still be on the call stack
        }
        delete item;
    }
    m_editors.clear();
    const doc::Keyframe& k = keyframeOf(*m_document, m_id);
    const auto fields = doc::keyframe_fields::areaFields();
    for (std::size_t a = 0; a < k.density.areas.size(); ++a) {
        auto* box = new QGroupBox(tr("Area %1").arg(a + 1), this);
        box->setObjectName(QStringLiteral("densityArea:%1").arg(a));
        auto* form = new QFormLayout(box);
        form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
        std::vector<FieldEditor*> editors;
        for (const doc::Field<doc::DensityArea>* field : fields) {
            FieldEditor* editor = FieldEditor::create(field->info, m_document->scene(), box);
            editor->setObjectName(QStringLiteral("densityArea:%1:%2").arg(a).arg(QLatin1String(field->info.key)));
            editor->setValue(field->get(k.density.areas[a]));
            connect(editor, &FieldEditor::edited, this, [this, a, field](const doc::FieldValue& v) {
                doc::Keyframe edited = keyframeOf(*m_document, m_id);
                if (a >= edited.density.areas.size())
                    return;
                field->set(edited.density.areas[a], v);
                push(edited, tr("Change %1 of area %2").arg(QString::fromUtf8(field->info.label)).arg(a + 1));
            });
            editors.push_back(editor);
            form->addRow(QString::fromUtf8(field->info.label), editor);
        }
        auto* remove = new QPushButton(tr("Remove area"), box);
        remove->setObjectName(QStringLiteral("removeDensityArea:%1").arg(a));
        connect(remove, &QPushButton::clicked, this, [this, a] { removeArea(a); });
        form->addRow(remove);
        m_editors.push_back(std::move(editors));
        m_rows->addWidget(box);
    }
    m_shownAreas = k.density.areas.size();
    m_add->setEnabled(!m_document->scene().shapes.empty());
}

void DensityAreasEditor::addArea()
{
    const doc::Scene& scene = m_document->scene();
    if (scene.shapes.empty())
        return;
    doc::Keyframe edited = keyframeOf(*m_document, m_id);
    doc::DensityArea area;
    area.shape = scene.shapes.front().id;
    // A new area takes an even share: the shares of a fraction-split keyframe keep summing to one.
    const bool byFraction = edited.density.areas.empty() || edited.density.areas.front().count == 0;
    edited.density.areas.push_back(area);
    if (byFraction)
        for (doc::DensityArea& a : edited.density.areas)
            a.fraction = 1.0 / static_cast<double>(edited.density.areas.size());
    push(edited, tr("Add density area"));
}

void DensityAreasEditor::removeArea(std::size_t index)
{
    doc::Keyframe edited = keyframeOf(*m_document, m_id);
    if (index >= edited.density.areas.size())
        return;
    edited.density.areas.erase(edited.density.areas.begin() + static_cast<std::ptrdiff_t>(index));
    push(edited, tr("Remove density area")); // refused for the last area: a density keyframe needs one
}

void DensityAreasEditor::push(const doc::Keyframe& edited, const QString& text)
{
    try {
        m_document->undoStack()->push(new doc::ReplaceItem(m_document, edited, text));
    } catch (const doc::DocumentError& e) {
        emit refused(doc::describeError(m_document->scene(), e));
        sync(); // snap the rows back to the document's values
    }
}

} // namespace ks::ui
