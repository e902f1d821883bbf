#include "inspector.h"

#include "document/commands/rename_command.h"
#include "document/commands/set_field_command.h"
#include "document/document.h"
#include "document/document_error.h"
#include "document/fields/field_json.h"
#include "document/fields/item_fields.h"
#include "document/fields/keyframe_fields.h"
#include "document/fields/settings_fields.h"
#include "lights_editor.h"
#include "density_areas_editor.h"
#include "field_editor.h"
#include "document/animation_json.h"
#include "graph_editor/animated_fields.h"
#include "key_button.h"
#include "sound_driver_dialog.h"
#include "sound_driver_menu.h"
#include "driver_preview.h"
#include "document/commands/audio_driver_commands.h"
#include "item_ref.h"
#include "wheel_guard.h"

#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QScrollArea>
#include <QScrollBar>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>

namespace ks::ui {

namespace {

QString kindTitle(doc::ItemKind kind)
{
    switch (kind) {
    case doc::ItemKind::Settings: return QObject::tr("Scene settings");
    case doc::ItemKind::ExportSettings: return QObject::tr("Export settings");
    case doc::ItemKind::Source: return QObject::tr("Source");
    case doc::ItemKind::Force: return QObject::tr("Force");
    case doc::ItemKind::Shape: return QObject::tr("Shape");
    case doc::ItemKind::Keyframe: return QObject::tr("Keyframe");
    case doc::ItemKind::Obstacle: return QObject::tr("Obstacle");
    }
    return {};
}

bool exists(const doc::Document& d, doc::ItemKind kind, std::uint32_t id)
{
    if (kind == doc::ItemKind::Settings || kind == doc::ItemKind::ExportSettings)
        return true;
    try {
        d.item(kind, id);
        return true;
    } catch (const doc::DocumentError&) {
        return false;
    }
}

/// A section heading that folds its rows: a flat button with an arrow, checked while open.
QToolButton* headingButton(const QString& section, QWidget* parent)
{
    auto* button = new QToolButton(parent);
    button->setObjectName(QStringLiteral("section:") + section);
    button->setText(section);
    button->setCheckable(true);
    button->setChecked(true);
    button->setAutoRaise(true);
    button->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    button->setArrowType(Qt::DownArrow);
    button->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    QFont bold = button->font();
    bold.setBold(true);
    button->setFont(bold);
    button->setToolTip(QObject::tr("Click to fold or unfold %1").arg(section));
    return button;
}

constexpr const char* kAdvanced = "Advanced";

} // namespace

Inspector::Inspector(doc::Document* document, QWidget* parent) : QWidget(parent), m_document(document)
{
    WheelGuard::install(); // scrolling the form never changes the value under the pointer
    auto* layout = new QVBoxLayout(this);
    m_title = new QLabel(this);
    m_title->setObjectName(QStringLiteral("inspectorTitle"));
    QFont bold = m_title->font();
    bold.setBold(true);
    m_title->setFont(bold);
    m_title->setWordWrap(true);
    m_error = new QLabel(this);
    m_error->setObjectName(QStringLiteral("inspectorError"));
    m_error->setWordWrap(true);
    m_error->setStyleSheet(QStringLiteral("color: #d33;"));
    m_scroll = new QScrollArea(this);
    m_scroll->setWidgetResizable(true);
    m_scroll->setFrameShape(QFrame::NoFrame);
    // Rows fit the dock's width: no sideways scrolling that cuts the labels off.
    m_scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    m_form = new QWidget(m_scroll);
    m_scroll->setWidget(m_form);
    layout->addWidget(m_title);
    layout->addWidget(m_error);
    layout->addWidget(m_scroll, 1);
    // The plausibility figures are for checking a tuning, not for making a scene: folded at first.
    m_diagnosticsHeading = headingButton(tr("Diagnostics"), this);
    m_diagnosticsHeading->setChecked(false);
    m_diagnosticsHeading->setArrowType(Qt::RightArrow);
    m_diagnosticsHeading->hide();
    layout->addWidget(m_diagnosticsHeading);
    m_diagnostics = new QLabel(this);
    m_diagnostics->setObjectName(QStringLiteral("keyframeDiagnostics"));
    m_diagnostics->setWordWrap(true);
    m_diagnostics->setTextFormat(Qt::RichText);
    m_diagnostics->hide();
    layout->addWidget(m_diagnostics);
    connect(m_diagnosticsHeading, &QToolButton::toggled, this, [this](bool open) {
        m_diagnosticsHeading->setArrowType(open ? Qt::DownArrow : Qt::RightArrow);
        m_diagnostics->setVisible(open && !m_diagnosticsHeading->isHidden());
    });
    setDiagnostics(std::nullopt);
    m_soundDrivers = new SoundDriverMenu(m_document, this);
    connect(m_soundDrivers, &SoundDriverMenu::refused, m_error, &QLabel::setText);
    m_driverPreview = new DriverPreview(m_document, this);
    connect(m_driverPreview, &DriverPreview::ready, this, [this] {
        if (exists(*m_document, m_kind, m_id))
            refresh();
    });
    connect(m_document, &doc::Document::changed, this, &Inspector::onChanged);
    rebuild();
}

QString Inspector::lastError() const
{
    return m_error->text();
}

void Inspector::showItem(doc::ItemKind kind, std::uint32_t id)
{
    if (kind != m_kind || id != m_id) {
        m_folded.clear(); // another item opens with the sections as they start
        m_diagnosticsHeading->setChecked(false);
    }
    m_kind = kind;
    m_id = id;
    m_error->clear();
    m_shown.clear();
    rebuild();
    m_scroll->verticalScrollBar()->setValue(0);
}

bool Inspector::edit(const QString& key, const QJsonValue& value)
{
    try {
        m_document->undoStack()->push(doc::SetField::fromJson(m_document, m_kind, m_id, key, value));
    } catch (const doc::DocumentError& e) {
        m_error->setText(doc::describeError(m_document->scene(), e));
        refresh();
        return false;
    }
    m_error->clear();
    return true;
}

KeyButton* Inspector::keyButton(const QString& key) const
{
    for (const auto& [f, button] : m_keyButtons)
        if (QString::fromLatin1(f->key) == key)
            return button;
    return nullptr;
}

void Inspector::setCurrentFrame(int frame)
{
    if (frame == m_frame)
        return;
    m_frame = frame;
    if (!m_keyButtons.empty())
        refresh();
}

void Inspector::toggleKey(const doc::FieldInfo& field)
{
    const doc::Scene& scene = m_document->scene();
    const auto animation = animationOf(scene, m_kind, m_id, field);
    const auto value = doc::fieldValue(scene, m_kind, m_id, field);
    if (!value)
        return;
    const auto toggled = toggledKey(animation, doc::animationComponents(field), doc::animationValue(*value), m_frame);
    const QString label = QString::fromUtf8(field.label);
    const QString text = !animation ? tr("Key %1 at Frame %2").arg(label).arg(m_frame)
                         : keyState(animation, m_frame) == KeyState::OnKey
                             ? tr("Remove %1 Key at Frame %2").arg(label).arg(m_frame)
                             : tr("Key %1 at Frame %2").arg(label).arg(m_frame);
    try {
        if (QUndoCommand* c = setAnimationCommand(m_document, m_kind, m_id, field, toggled, text))
            m_document->undoStack()->push(c);
        m_error->clear();
    } catch (const doc::DocumentError& e) {
        m_error->setText(doc::describeError(m_document->scene(), e));
    }
    refresh();
}

void Inspector::soundMenu(const doc::FieldInfo& field, const QPoint& globalPos)
{
    const doc::Scene& scene = m_document->scene();
    sim::AnimationValue value{};
    if (const auto a = animationOf(scene, m_kind, m_id, field))
        value = a->evaluate(m_frame);
    else if (const auto v = doc::fieldValue(scene, m_kind, m_id, field))
        value = doc::animationValue(*v);
    m_soundDrivers->popup(m_kind, m_id, field, value, globalPos);
}

bool Inspector::apply(const doc::FieldInfo& field, const doc::FieldValue& value)
{
    // Auto-key: an animated field's edit keys the value at the playhead (moves the key there, or
    // adds one), never the plain value underneath.
    if (field.animatable) {
        if (const auto animation = animationOf(m_document->scene(), m_kind, m_id, field)) {
            const sim::Animation keyed = autoKeyed(*animation, doc::animationValue(value), m_frame);
            try {
                if (QUndoCommand* c = setAnimationCommand(m_document, m_kind, m_id, field, keyed,
                                                          tr("Key %1 at Frame %2").arg(QString::fromUtf8(field.label)).arg(m_frame)))
                    m_document->undoStack()->push(c);
            } catch (const doc::DocumentError& e) {
                m_error->setText(doc::describeError(m_document->scene(), e));
                refresh();
                return false;
            }
            m_error->clear();
            return true;
        }
    }
    try {
        // A renamed shape takes the keyframes named after it along ("form Hi"), in the same step.
        if (&field == nameField(m_kind) && std::holds_alternative<QString>(value))
            m_document->undoStack()->push(new doc::RenameItem(m_document, m_kind, m_id, std::get<QString>(value)));
        else
            m_document->undoStack()->push(new doc::SetField(m_document, m_kind, m_id, field, value));
    } catch (const doc::DocumentError& e) {
        m_error->setText(doc::describeError(m_document->scene(), e));
        refresh(); // snap the row back to the document's value
        return false;
    }
    m_error->clear();
    return true;
}

void Inspector::onChanged(const doc::ChangeEvent& event)
{
    if (event.action == doc::ChangeAction::Reset) {
        m_kind = doc::ItemKind::Settings;
        m_id = 0;
        m_error->clear();
    }
    // The same rows (nothing was added or removed that a reference may name, no field started or
    // stopped meaning something): only the values change, so focus and scrolling stay put.
    if (event.action == doc::ChangeAction::Modified && exists(*m_document, m_kind, m_id) && shownFields() == m_shown)
        refresh();
    else
        rebuild();
}

std::vector<const doc::FieldInfo*> Inspector::shownFields() const
{
    std::vector<const doc::FieldInfo*> out;
    // Of the custom fields (lists), the inspector edits a density keyframe's areas and the lights;
    // polygons and point lists are drawn and edited on the canvas. The camera's move is its fields'
    // key buttons (the old key list, settings_fields::cameraKeys, is only read).
    const auto edited = [](const doc::FieldInfo* f) {
        return f->type != doc::FieldType::Custom || f == &doc::keyframe_fields::densityAreas.info
            || f == &doc::settings_fields::lights.info;
    };
    for (const doc::FieldInfo* f : doc::fieldsOf(m_kind))
        if (edited(f) && doc::fieldApplies(m_document->scene(), m_kind, m_id, *f))
            out.push_back(f);
    return out;
}

void Inspector::refresh()
{
    const QString name = doc::itemName(m_document->scene(), m_kind, m_id);
    m_title->setText(name.isEmpty() ? kindTitle(m_kind) : tr("%1 \u201c%2\u201d").arg(kindTitle(m_kind), name));
    const doc::Scene& scene = m_document->scene();
    for (FieldEditor* editor : m_editors) {
        // A driven field is read-only: the sound sets it (its menu edits the driver).
        const sim::AudioDriver* driver
            = editor->field().animatable ? doc::fieldDriver(scene, m_kind, m_id, editor->field()) : nullptr;
        editor->setEnabled(!driver);
        editor->setToolTip(driver ? tr("Driven by the sound: %1. Right-click its key button to edit, bake or remove the driver")
                                        .arg(driverWords(*driver, doc::animationComponents(editor->field())))
                                  : fieldToolTip(editor->field()));
        if (editor->field().animatable)
            editor->setDrivenBy(driver ? signalName(*driver) : QString());
        if (driver) {
            // The sound's value at the playhead, once the soundtrack is analysed (its Min until then).
            const auto now = m_driverPreview->valueAt(*driver, m_frame);
            editor->setValue(doc::fieldValueOf(now.value_or(driver->min), editor->field()));
            continue;
        }
        // An animated field shows its value at the playhead.
        if (editor->field().animatable)
            if (const auto a = animationOf(scene, m_kind, m_id, editor->field())) {
                editor->setValue(doc::fieldValueOf(a->evaluate(m_frame), editor->field()));
                continue;
            }
        if (const auto v = doc::fieldValue(scene, m_kind, m_id, editor->field()))
            editor->setValue(*v);
    }
    for (const auto& [f, button] : m_keyButtons) {
        button->setState(keyState(animationOf(scene, m_kind, m_id, *f), m_frame));
        if (const sim::AudioDriver* driver = doc::fieldDriver(scene, m_kind, m_id, *f))
            button->setToolTip(tr("Driven by the sound: %1. Click to edit, bake or remove the driver")
                                   .arg(driverWords(*driver, doc::animationComponents(*f))));
    }
    if (m_areas)
        m_areas->sync();
    if (m_lights)
        m_lights->sync();
}

QToolButton* Inspector::addHeading(QFormLayout* form, const QString& section, bool foldedFirst)
{
    QToolButton* heading = headingButton(section, m_form);
    const bool folded = m_folded.value(section, foldedFirst);
    heading->setChecked(!folded);
    heading->setArrowType(folded ? Qt::RightArrow : Qt::DownArrow);
    connect(heading, &QToolButton::toggled, this, [this, section](bool open) { fold(section, !open); });
    form->addRow(heading);
    m_sections.push_back({section, heading, {}});
    return heading;
}

void Inspector::fold(const QString& section, bool folded)
{
    m_folded.insert(section, folded);
    auto* form = static_cast<QFormLayout*>(m_form->layout());
    for (const Section& s : m_sections) {
        if (s.name != section)
            continue;
        s.heading->setArrowType(folded ? Qt::RightArrow : Qt::DownArrow);
        for (QWidget* row : s.rows)
            form->setRowVisible(row, !folded);
    }
}

QList<QToolButton*> Inspector::sectionHeadings() const
{
    QList<QToolButton*> out;
    for (const Section& s : m_sections)
        out.append(s.heading);
    if (!m_diagnosticsHeading->isHidden())
        out.append(m_diagnosticsHeading);
    return out;
}

void Inspector::addRow(QFormLayout* form, const doc::FieldInfo& field, std::vector<QWidget*>& rows)
{
    const doc::FieldInfo* f = &field;
    const QString key = QString::fromLatin1(f->key);
    const QString label = QString::fromUtf8(f->label);
    QWidget* row = nullptr;
    if (f->fixed) {
        // The kind is chosen when the item is made (Add menu); shown, not edited.
        const auto v = doc::fieldValue(m_document->scene(), m_kind, m_id, *f);
        QString text;
        if (v && std::holds_alternative<std::int64_t>(*v))
            for (const doc::EnumOption& o : f->options())
                if (o.value == std::get<std::int64_t>(*v))
                    text = enumWords(o.json);
        row = new QLabel(text, m_form);
        row->setToolTip(fieldToolTip(*f));
        form->addRow(label, row);
    } else if (f == &doc::settings_fields::lights.info) {
        m_lights = new LightsEditor(m_document, m_form);
        row = m_lights;
        connect(m_lights, &LightsEditor::refused, m_error, &QLabel::setText);
        form->addRow(label, row);
    } else if (f->type == doc::FieldType::Custom) {
        m_areas = new DensityAreasEditor(m_document, m_id, m_form);
        row = m_areas;
        connect(m_areas, &DensityAreasEditor::refused, m_error, &QLabel::setText);
        form->addRow(row);
    } else {
        FieldEditor* editor = FieldEditor::create(*f, m_document->scene(), m_form);
        row = editor;
        connect(editor, &FieldEditor::edited, this, [this, f](const doc::FieldValue& v) { apply(*f, v); });
        m_editors.push_back(editor);
        if (f->animatable && doc::animationComponents(*f) > 0) {
            // The key button sits in front of the value: the row is both.
            auto* both = new QWidget(m_form);
            auto* h = new QHBoxLayout(both);
            h->setContentsMargins(0, 0, 0, 0);
            h->setSpacing(2);
            auto* button = new KeyButton(both);
            button->setObjectName(QStringLiteral("key:") + key);
            connect(button, &QToolButton::clicked, this, [this, f, button] {
                if (button->state() == KeyState::Driven) // no keys to toggle: the driver's menu
                    soundMenu(*f, button->mapToGlobal(QPoint(0, button->height())));
                else
                    toggleKey(*f);
            });
            button->setContextMenuPolicy(Qt::CustomContextMenu);
            connect(button, &QWidget::customContextMenuRequested, this,
                    [this, f, button](const QPoint& at) { soundMenu(*f, button->mapToGlobal(at)); });
            editor->setParent(both);
            editor->QWidget::show(); // a reparented widget is hidden until shown
            h->addWidget(button);
            h->addWidget(editor, 1);
            m_keyButtons.push_back({f, button});
            editor->setObjectName(QStringLiteral("field:") + key);
            form->addRow(label, both);
            both->setObjectName(QStringLiteral("row:") + key);
            if (QWidget* name = form->labelForField(both))
                name->setToolTip(fieldToolTip(*f));
            rows.push_back(both);
            return;
        }
        form->addRow(label, row);
    }
    row->setObjectName(QStringLiteral("field:") + key);
    // The label says the same as the row: what the value does and means.
    if (QWidget* name = form->labelForField(row))
        name->setToolTip(fieldToolTip(*f));
    rows.push_back(row);
}

void Inspector::rebuild()
{
    if (!exists(*m_document, m_kind, m_id)) {
        m_kind = doc::ItemKind::Settings;
        m_id = 0;
    }
    const int scrolled = m_scroll->verticalScrollBar()->value();
    delete m_form->layout();
    // deleteLater: the editor whose signal triggered this rebuild may still be on the call stack.
    for (QWidget* w : m_form->findChildren<QWidget*>(Qt::FindDirectChildrenOnly)) {
        w->hide();
        w->setObjectName(QString());
        for (QWidget* inner : w->findChildren<QWidget*>()) // a key button's row holds the field's editor
            if (inner->objectName().startsWith(QStringLiteral("field:")) || inner->objectName().startsWith(QStringLiteral("key:")))
                inner->setObjectName(QString());
        w->deleteLater();
    }
    m_editors.clear();
    m_sections.clear();
    m_areas = nullptr;
    m_keyButtons.clear();
    m_lights = nullptr;
    auto* form = new QFormLayout(m_form);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    form->setRowWrapPolicy(QFormLayout::WrapLongRows);

    m_shown = shownFields();
    std::vector<QWidget*> unsectioned; // rows before the first heading never fold
    std::vector<const doc::FieldInfo*> advanced;
    QString section;
    for (const doc::FieldInfo* f : m_shown) {
        if (f->fixed && f->type != doc::FieldType::Enum)
            continue; // ids
        if (f->advanced) {
            advanced.push_back(f);
            continue;
        }
        if (QString::fromUtf8(f->section) != section) {
            section = QString::fromUtf8(f->section);
            if (!section.isEmpty())
                addHeading(form, section, false);
        }
        addRow(form, *f, m_sections.empty() || section.isEmpty() ? unsectioned : m_sections.back().rows);
    }
    if (!advanced.empty()) {
        addHeading(form, QString::fromLatin1(kAdvanced), true);
        // Under "Advanced" each field keeps its own section's name as a plain subheading.
        section.clear();
        for (const doc::FieldInfo* f : advanced) {
            if (QString::fromUtf8(f->section) != section) {
                section = QString::fromUtf8(f->section);
                auto* sub = new QLabel(QStringLiteral("<i>%1</i>").arg(section.toHtmlEscaped()), m_form);
                form->addRow(sub);
                m_sections.back().rows.push_back(sub);
            }
            addRow(form, *f, m_sections.back().rows);
        }
    }
    for (const Section& s : m_sections)
        if (!s.heading->isChecked())
            for (QWidget* row : s.rows)
                form->setRowVisible(row, false);
    refresh();
    const bool driving = m_kind == doc::ItemKind::Keyframe && [&] {
        const doc::Keyframe* k = m_document->scene().findKeyframe(m_id);
        return k && k->kind != sim::KeyframeKind::Attribute;
    }();
    m_diagnosticsHeading->setVisible(driving);
    m_diagnostics->setVisible(driving && m_diagnosticsHeading->isChecked());
    // No row is cut off under the vertical scroll bar: the form never gets narrower than its rows
    // need, so the dock cannot either (rows wrap their label above the editor first).
    m_scroll->setMinimumWidth(m_form->minimumSizeHint().width() + m_scroll->verticalScrollBar()->sizeHint().width()
                              + 2 * m_scroll->frameWidth());
    m_scroll->verticalScrollBar()->setValue(scrolled);
}

void Inspector::setDiagnostics(const std::optional<sim::KeyframeDiagnostics>& d)
{
    if (!d) {
        m_diagnostics->setText(tr("Not simulated yet at the playhead."));
        return;
    }
    m_diagnostics->setText(
        tr("At the playhead:<br>mean g %1, min g %2<br>acceptance %3%, attempts %4 mean / %5 max (%6 evaluations)<br>"
           "p99 |\u0394v|/|v| %7 (%8 steps)<br>obstacle entries %9")
            .arg(d->meanG, 0, 'f', 3)
            .arg(d->minG, 0, 'f', 3)
            .arg(100.0 * d->acceptanceRate, 0, 'f', 1)
            .arg(d->meanAttempts, 0, 'f', 2)
            .arg(d->maxAttemptsUsed)
            .arg(d->evaluations)
            .arg(d->velocityChangeP99, 0, 'g', 3)
            .arg(d->velocitySamples)
            .arg(d->obstacleEntries));
}

QString Inspector::diagnosticsText() const
{
    return m_diagnosticsHeading->isHidden() ? QString() : m_diagnostics->text();
}

} // namespace ks::ui
