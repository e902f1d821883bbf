#include "lights_editor.h"

#include "document/commands/light_commands.h"
#include "document/document.h"
#include "document/document_error.h"
#include "document/fields/item_fields.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QUndoStack>
#include <QVBoxLayout>

namespace ks::ui {

namespace {

QDoubleSpinBox* spin(QWidget* parent, double lo, double hi, double value, const QString& name)
{
    auto* box = new QDoubleSpinBox(parent);
    box->setObjectName(name);
    box->setRange(lo, hi);
    box->setDecimals(3);
    box->setSingleStep(0.1);
    box->setValue(value);
    box->setKeyboardTracking(false);
    return box;
}

} // namespace

LightsEditor::LightsEditor(doc::Document* document, QWidget* parent) : QWidget(parent), m_document(document)
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    m_rows = new QVBoxLayout;
    layout->addLayout(m_rows);
    auto* add = new QPushButton(tr("Add Light"), this);
    add->setObjectName(QStringLiteral("addLight"));
    add->setToolTip(tr("Adds a light to the volumetric look (at most %1)").arg(render::kMaxLights));
    connect(add, &QPushButton::clicked, this, [this] { push([this] { return doc::ChangeLights::addLight(m_document); }); });
    layout->addWidget(add);
    rebuildRows();
}

void LightsEditor::sync()
{
    if (m_document->scene().settings.lights != m_shown)
        rebuildRows();
}

void LightsEditor::rebuildRows()
{
    while (QLayoutItem* item = m_rows->takeAt(0)) {
        if (QWidget* w = item->widget()) {
            w->hide();
            for (QObject* child : w->findChildren<QObject*>())
                child->setObjectName(QString()); // no stale row answers to its name
            w->setObjectName(QString());
            w->deleteLater(); // the widget whose signal led here may still be on the call stack
        }
        delete item;
    }
    m_widgets.clear();
    m_shown = m_document->scene().settings.lights;
    if (m_shown.empty()) {
        auto* hint = new QLabel(tr("No lights: with volumetric shading only the ambient light and the emission "
                                   "show the particles."),
                                this);
        hint->setWordWrap(true);
        m_rows->addWidget(hint);
        return;
    }
    for (std::size_t i = 0; i < m_shown.size(); ++i) {
        const render::Light& light = m_shown[i];
        const QString n = QString::number(i);
        auto* box = new QWidget(this);
        box->setObjectName(QStringLiteral("light:") + n);
        auto* form = new QFormLayout(box);
        form->setContentsMargins(0, 4, 0, 4);
        Row row;
        row.kind = new QComboBox(box);
        row.kind->setObjectName(QStringLiteral("lightKind:") + n);
        row.kind->addItem(tr("Directional"), static_cast<int>(render::LightKind::Directional));
        row.kind->addItem(tr("Point"), static_cast<int>(render::LightKind::Point));
        row.kind->setCurrentIndex(light.kind == render::LightKind::Point ? 1 : 0);
        auto* head = new QHBoxLayout;
        head->addWidget(row.kind, 1);
        auto* remove = new QPushButton(tr("Remove"), box);
        remove->setObjectName(QStringLiteral("removeLight:") + n);
        remove->setToolTip(tr("Removes light %1").arg(i + 1));
        head->addWidget(remove);
        form->addRow(tr("Light %1").arg(i + 1), head);

        const bool point = light.kind == render::LightKind::Point;
        const Eigen::Vector3d& v = point ? light.position : light.direction;
        auto* vectorRow = new QHBoxLayout;
        auto* colorRow = new QHBoxLayout;
        for (int c = 0; c < 3; ++c) {
            row.vector[c] = spin(box, -1e6, 1e6, v[c], QStringLiteral("lightVector:%1:%2").arg(n).arg(c));
            vectorRow->addWidget(row.vector[c]);
            row.color[c] = spin(box, 0.0, 1000.0, light.color[c], QStringLiteral("lightColor:%1:%2").arg(n).arg(c));
            colorRow->addWidget(row.color[c]);
        }
        form->addRow(point ? tr("Position") : tr("Direction"), vectorRow);
        form->addRow(tr("Colour (RGB)"), colorRow);
        row.intensity = spin(box, 0.0, 1e6, light.intensity, QStringLiteral("lightIntensity:") + n);
        form->addRow(tr("Intensity"), row.intensity);
        m_rows->addWidget(box);
        m_widgets.push_back(row);

        connect(remove, &QPushButton::clicked, this,
                [this, i] { push([this, i] { return doc::ChangeLights::removeLight(m_document, i); }); });
        connect(row.kind, &QComboBox::activated, this, [this, i] { edited(i); });
        for (QDoubleSpinBox* s : {row.vector[0], row.vector[1], row.vector[2], row.color[0], row.color[1], row.color[2],
                                  row.intensity})
            connect(s, &QDoubleSpinBox::valueChanged, this, [this, i] { edited(i); });
    }
}

void LightsEditor::edited(std::size_t index)
{
    if (index >= m_widgets.size() || index >= m_shown.size())
        return;
    const Row& row = m_widgets[index];
    render::Light light = m_shown[index];
    const auto kind = static_cast<render::LightKind>(row.kind->currentData().toInt());
    const bool kindChanged = kind != light.kind;
    light.kind = kind;
    if (!kindChanged) { // a new kind keeps the other vector it had
        Eigen::Vector3d& v = kind == render::LightKind::Point ? light.position : light.direction;
        for (int c = 0; c < 3; ++c)
            v[c] = row.vector[c]->value();
    }
    for (int c = 0; c < 3; ++c)
        light.color[c] = row.color[c]->value();
    light.intensity = row.intensity->value();
    // The row already shows the edit: it is kept (and keeps the focus) unless the kind changed,
    // which shows the other vector, or the document refused the change.
    if (!kindChanged)
        m_shown[index] = light;
    push([this, index, light] { return doc::ChangeLights::editLight(m_document, index, light); });
}

void LightsEditor::push(const std::function<QUndoCommand*()>& make)
{
    try {
        if (QUndoCommand* command = make())
            m_document->undoStack()->push(command);
    } catch (const doc::DocumentError& e) {
        emit refused(doc::describeError(m_document->scene(), e));
    }
    sync();
}

} // namespace ks::ui
