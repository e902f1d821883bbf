#include "density_areas_editor.h"

#include "document/commands/item_commands.h"
#include "document/document.h"
#include "document/document_error.h"
#include "document/fields/item_fields.h"
#include "document/fields/keyframe_fields.h"
#include "field_editor.h"

#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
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
    connect(m_add, &QPushButton::clicked, this, [this] { addArea(doc::AreaKind::Shape); });
    layout->addWidget(m_add);
    auto* solids = new QHBoxLayout;
    m_addBox = new QPushButton(tr("Add box"), this);
    m_addBox->setObjectName(QStringLiteral("addDensityBox"));
    m_addBox->setToolTip(tr("Adds a box in the middle of the view as a target volume"));
    connect(m_addBox, &QPushButton::clicked, this, [this] { addArea(doc::AreaKind::Box); });
    m_addSphere = new QPushButton(tr("Add sphere"), this);
    m_addSphere->setObjectName(QStringLiteral("addDensitySphere"));
    m_addSphere->setToolTip(tr("Adds a sphere in the middle of the view as a target volume"));
    connect(m_addSphere, &QPushButton::clicked, this, [this] { addArea(doc::AreaKind::Sphere); });
    solids->addWidget(m_addBox);
    solids->addWidget(m_addSphere);
    layout->addLayout(solids);
    rebuildRows();
}

void DensityAreasEditor::sync()
{
    const doc::Keyframe& k = keyframeOf(*m_document, m_id);
    std::vector<doc::AreaKind> kinds;
    for (const doc::DensityArea& a : k.density.areas)
        kinds.push_back(a.kind);
    if (kinds != m_shownKinds) {
        rebuildRows();
        return;
    }
    for (std::size_t a = 0; a < k.density.areas.size(); ++a)
        for (const auto& [field, editor] : m_editors[a])
            editor->setValue(field->get(k.density.areas[a]));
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
    m_shownKinds.clear();
    const doc::Keyframe& k = keyframeOf(*m_document, m_id);
    const auto fields = doc::keyframe_fields::areaFields();
    for (std::size_t a = 0; a < k.density.areas.size(); ++a) {
        auto* box = new QGroupBox(tr("Area %1").arg(a + 1), this);
        box->setObjectName(QStringLiteral("densityArea:%1").arg(a));
        auto* form = new QFormLayout(box);
        form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
        std::vector<std::pair<const doc::Field<doc::DensityArea>*, FieldEditor*>> editors;
        for (const doc::Field<doc::DensityArea>* field : fields) {
            if (!field->appliesTo(k.density.areas[a]))
                continue;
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
            editors.emplace_back(field, editor);
            form->addRow(QString::fromUtf8(field->info.label), editor);
        }
        auto* remove = new QPushButton(tr("Remove area"), box);
        remove->setObjectName(QStringLiteral("removeDensityArea:%1").arg(a));
        connect(remove, &QPushButton::clicked, this, [this, a] { removeArea(a); });
        form->addRow(remove);
        m_editors.push_back(std::move(editors));
        m_shownKinds.push_back(k.density.areas[a].kind);
        m_rows->addWidget(box);
    }
    m_add->setEnabled(!m_document->scene().shapes.empty());
}

void DensityAreasEditor::addArea(doc::AreaKind kind)
{
    const doc::Scene& scene = m_document->scene();
    if (kind == doc::AreaKind::Shape && scene.shapes.empty())
        return;
    doc::Keyframe edited = keyframeOf(*m_document, m_id);
    doc::DensityArea area;
    area.kind = kind;
    if (kind == doc::AreaKind::Shape) {
        area.shape = scene.shapes.front().id;
    } else {
        // A solid in the middle of the view, a tenth of its height across.
        const double size = 0.1 * scene.settings.viewHeight;
        area.center = sim::Vec3(scene.settings.viewCenterX, scene.settings.viewCenterY, 0.0);
        if (kind == doc::AreaKind::Box)
            area.halfExtents = sim::Vec3::Constant(size);
        else
            area.radius = size;
    }
    // A new area takes an even share: the shares of a fraction-split keyframe keep summing to one.
    const bool byFraction = edited.density.areas.empty() || edited.density.areas.front().count == 0;
    edited.density.areas.push_back(area);
    if (byFraction)
        for (doc::DensityArea& a : edited.density.areas)
            a.fraction = 1.0 / static_cast<double>(edited.density.areas.size());
    push(edited, kind == doc::AreaKind::Shape ? tr("Add density area")
                 : kind == doc::AreaKind::Box     ? tr("Add density box")
                                                  : tr("Add density sphere"));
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
