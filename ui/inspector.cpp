#include "inspector.h"

#include "document/commands/set_value_command.h"
#include "document/document.h"
#include "document/document_error.h"
#include "document/scene_writer.h"
#include "sim/obstacle_def.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QJsonArray>
#include <QLabel>
#include <QLineEdit>
#include <QScrollArea>
#include <QSpinBox>
#include <QUndoStack>
#include <QVBoxLayout>
#include <limits>
#include <set>

namespace ks::ui {

namespace {

enum class FieldType
{
    Real,
    Integer,
    Bool,
    Text,
    ShapeRef, ///< an optional shape id, chosen by name ("none" removes the key)
};

/// A property the inspector always shows, whether or not the file spells it out.
struct FieldSpec
{
    const char* path;
    const char* label;
    FieldType type;
    const char* unit;
    double min;
    double max;
    double defaultValue;
};

constexpr double kBig = 1e9;

const std::vector<FieldSpec>& specsFor(doc::ItemKind kind)
{
    // Defaults shown for keys the file leaves out: the engine's own.
    static const sim::PlausibilityDef pl;
    static const sim::ObstacleDef ob;
    static const std::vector<FieldSpec> settings = {
        {"fps", "Frame rate", FieldType::Integer, "fps", 1, 240, 30},
        {"substeps", "Substeps", FieldType::Integer, "per frame", 1, 64, 4},
        {"durationFrames", "Duration", FieldType::Integer, "frames", 1, 1e6, 240},
        {"seed", "Seed", FieldType::Integer, "", 0, 2147483647, 1},
        {"width", "Frame width", FieldType::Integer, "px", 1, 16384, 1280},
        {"height", "Frame height", FieldType::Integer, "px", 1, 16384, 720},
        {"view.height", "View height", FieldType::Real, "u", 1e-6, kBig, 2.0},
        {"look.softness", "Softness", FieldType::Real, "of radius", 0, 1, 0.6},
        {"look.exposure", "Exposure", FieldType::Real, "x", 0, 1000, 1.0},
        {"look.sizeMultiplier", "Size multiplier", FieldType::Real, "x", 0, 1000, 1.0},
        {"look.minRadiusPx", "Minimum radius", FieldType::Real, "px", 0, 100, 0.75},
    };
    static const std::vector<FieldSpec> source = {
        {"name", "Name", FieldType::Text, "", 0, 0, 0},
        {"count", "Particles", FieldType::Integer, "", 0, 1e8, 1000},
        {"radius", "Radius", FieldType::Real, "u", 0, kBig, 1.0},
        {"size", "Particle size", FieldType::Real, "u", 0, kBig, 1.0},
        {"sizeJitter", "Size jitter", FieldType::Real, "fraction", 0, 1, 0},
        {"colorJitter", "Colour jitter", FieldType::Real, "", 0, 1, 0},
        {"velocityJitter", "Velocity jitter", FieldType::Real, "u/s", 0, kBig, 0},
        {"positionJitter", "Position jitter", FieldType::Real, "u", 0, kBig, 0},
        {"rate", "Emission rate", FieldType::Real, "1/s", 0, kBig, 1000},
        {"startFrame", "Start", FieldType::Real, "frames", 0, 1e6, 0},
    };
    static const std::vector<FieldSpec> force = {
        {"name", "Name", FieldType::Text, "", 0, 0, 0},
        {"enabled", "Enabled", FieldType::Bool, "", 0, 1, 1},
        {"strength", "Strength", FieldType::Real, "u/s\u00b2", -kBig, kBig, 1.0},
        {"falloff", "Falloff", FieldType::Real, "u", 1e-9, kBig, 0.1},
        {"linear", "Linear drag", FieldType::Real, "1/s", 0, kBig, 0.5},
        {"quadratic", "Quadratic drag", FieldType::Real, "1/u", 0, kBig, 0},
        {"frequency", "Frequency", FieldType::Real, "1/u", 0, kBig, 1.0},
        {"octaves", "Octaves", FieldType::Integer, "", 1, 8, 1},
        {"speed", "Evolution speed", FieldType::Real, "1/s", 0, kBig, 1.0},
        {"decay", "Buoyancy decay", FieldType::Real, "s", 1e-9, kBig, 1.0},
        {"startFrame", "Start", FieldType::Real, "frames", 0, 1e6, 0},
    };
    static const std::vector<FieldSpec> keyframe = {
        {"name", "Name", FieldType::Text, "", 0, 0, 0},
        {"enabled", "Enabled", FieldType::Bool, "", 0, 1, 1},
        {"activation", "Activation", FieldType::Real, "frames", 0, 1e6, 0},
        {"arrival", "Arrival", FieldType::Real, "frames", 0, 1e6, 1},
        {"rMin", "Randomness r min", FieldType::Real, "", 0, 0.999, 0},
        {"weight.value", "Weight value", FieldType::Real, "", 0, 1, 1},
        {"selection.fraction", "Selected fraction", FieldType::Real, "", 0, 1, 1},
        {"selection.count", "Selected count", FieldType::Integer, "particles", 0, 1e8, 0},
        {"selection.seed", "Selection seed", FieldType::Integer, "", 0, 2147483647, 0},
        {"hold.durationFrames", "Hold", FieldType::Real, "frames", 0, 1e6, 0},
        {"hold.stiffness", "Hold stiffness", FieldType::Real, "1/s\u00b2", 1e-9, kBig, 200},
        {"hold.jitter", "Hold jitter", FieldType::Real, "u/s\u00b2", 0, kBig, 0},
        {"target.morphFrom", "Morph from shape", FieldType::ShapeRef, "", 0, 0, 0},
        // Plausibility (paper \u00a76): window and cadence count simulation STEPS, not frames.
        {"plausibility.enabled", "Plausibility", FieldType::Bool, "", 0, 1, 0},
        {"plausibility.window", "Look-ahead window", FieldType::Integer, "steps (0 = to arrival)", 0, 1e6,
         double(pl.window)},
        {"plausibility.cadence", "Re-evaluate every", FieldType::Integer, "steps", 1, 1e6,
         double(pl.cadence)},
        {"plausibility.maxAttempts", "Candidates", FieldType::Integer, "per evaluation", 1, 64,
         double(pl.maxAttempts)},
        {"plausibility.threshold", "Replace when g ratio >", FieldType::Real, "", 1e-9, kBig, pl.threshold},
        {"plausibility.level", "Plausibility level", FieldType::Real, "g", 1e-9, 1, pl.level},
        {"plausibility.sigmaD", "g(d) width \u03c3d", FieldType::Real, "of target size", 1e-9, kBig,
         pl.sigmaD},
        {"plausibility.k", "hs sharpness k", FieldType::Real, "", 0, kBig, pl.k},
        {"plausibility.c", "g(v) sharpness c", FieldType::Real, "", 0, kBig, pl.c},
        {"plausibility.viability", "Avoid obstacles (hc)", FieldType::Bool, "", 0, 1,
         pl.viability ? 1.0 : 0.0},
        {"plausibility.detour", "Detour", FieldType::Real, "u/s\u00b2", 0, kBig, pl.detour},
    };
    static const std::vector<FieldSpec> obstacle = {
        {"name", "Name", FieldType::Text, "", 0, 0, 0},
        {"enabled", "Enabled", FieldType::Bool, "", 0, 1, 1},
        {"radius", "Radius", FieldType::Real, "u", 1e-9, kBig, ob.radius},
        {"restitution", "Restitution", FieldType::Real, "of normal speed", 0, 1, ob.restitution},
        {"friction", "Friction", FieldType::Real, "of tangential speed", 0, 1, ob.friction},
    };
    static const std::vector<FieldSpec> shape = {
        {"name", "Name", FieldType::Text, "", 0, 0, 0},
        {"placement.scale", "Scale", FieldType::Real, "x", 1e-9, kBig, 1.0},
        {"placement.rotationDegrees", "Rotation", FieldType::Real, "\u00b0", -3600, 3600, 0},
        {"placement.fitMargin", "Fit margin", FieldType::Real, "u", 0, kBig, 0},
    };
    static const std::vector<FieldSpec> none;
    switch (kind) {
    case doc::ItemKind::Settings:
        return settings;
    case doc::ItemKind::Source:
        return source;
    case doc::ItemKind::Force:
        return force;
    case doc::ItemKind::Keyframe:
        return keyframe;
    case doc::ItemKind::Shape:
        return shape;
    case doc::ItemKind::Obstacle:
        return obstacle;
    case doc::ItemKind::ExportSettings:
        return none;
    }
    return none;
}

QJsonValue valueAt(const QJsonObject& root, const QString& path)
{
    QJsonValue v = root;
    for (const QString& key : path.split(QLatin1Char('.'))) {
        if (!v.isObject())
            return {};
        v = v.toObject().value(key);
    }
    return v;
}

/// Scalar leaves of a JSON object (not under arrays), as dotted paths.
void collectLeaves(const QJsonObject& o, const QString& prefix,
                   std::vector<std::pair<QString, QJsonValue>>& out)
{
    for (auto it = o.begin(); it != o.end(); ++it) {
        const QString path = prefix.isEmpty() ? it.key() : prefix + QLatin1Char('.') + it.key();
        if (it->isObject())
            collectLeaves(it->toObject(), path, out);
        else if (it->isDouble() || it->isString() || it->isBool())
            out.emplace_back(path, *it);
    }
}

QString kindTitle(doc::ItemKind kind)
{
    switch (kind) {
    case doc::ItemKind::Settings:
        return QObject::tr("Scene settings");
    case doc::ItemKind::ExportSettings:
        return QObject::tr("Export settings");
    case doc::ItemKind::Source:
        return QObject::tr("Source");
    case doc::ItemKind::Force:
        return QObject::tr("Force");
    case doc::ItemKind::Shape:
        return QObject::tr("Shape");
    case doc::ItemKind::Keyframe:
        return QObject::tr("Keyframe");
    case doc::ItemKind::Obstacle:
        return QObject::tr("Obstacle");
    }
    return {};
}

} // namespace

Inspector::Inspector(doc::Document* document, QWidget* parent) : QWidget(parent), m_document(document)
{
    auto* layout = new QVBoxLayout(this);
    m_title = new QLabel(this);
    QFont bold = m_title->font();
    bold.setBold(true);
    m_title->setFont(bold);
    m_error = new QLabel(this);
    m_error->setObjectName(QStringLiteral("inspectorError"));
    m_error->setWordWrap(true);
    m_error->setStyleSheet(QStringLiteral("color: #d33;"));
    auto* scroll = new QScrollArea(this);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    m_form = new QWidget(scroll);
    scroll->setWidget(m_form);
    layout->addWidget(m_title);
    layout->addWidget(m_error);
    layout->addWidget(scroll, 1);
    m_diagnostics = new QLabel(this);
    m_diagnostics->setObjectName(QStringLiteral("keyframeDiagnostics"));
    m_diagnostics->setWordWrap(true);
    m_diagnostics->setTextFormat(Qt::RichText);
    m_diagnostics->hide();
    layout->addWidget(m_diagnostics);
    setDiagnostics(std::nullopt);
    connect(m_document, &doc::Document::changed, this, &Inspector::onChanged);
    rebuild();
}

QString Inspector::lastError() const
{
    return m_error->text();
}

void Inspector::showItem(doc::ItemKind kind, std::uint32_t id)
{
    m_kind = kind;
    m_id = id;
    m_error->clear();
    rebuild();
}

QJsonObject Inspector::currentJson() const
{
    const doc::Scene& scene = m_document->scene();
    switch (m_kind) {
    case doc::ItemKind::Settings:
        return doc::SceneWriter::settingsJson(scene.settings);
    case doc::ItemKind::ExportSettings:
        return doc::SceneWriter::exportSettingsJson(scene.exportSettings);
    case doc::ItemKind::Source:
        if (const auto* s = scene.findSource(m_id))
            return doc::SceneWriter::sourceJson(*s);
        break;
    case doc::ItemKind::Force:
        if (const auto* f = scene.findForce(m_id))
            return doc::SceneWriter::forceJson(*f);
        break;
    case doc::ItemKind::Shape:
        if (const auto* s = scene.findShape(m_id))
            return doc::SceneWriter::shapeJson(*s);
        break;
    case doc::ItemKind::Keyframe:
        if (const auto* k = scene.findKeyframe(m_id))
            return doc::SceneWriter::keyframeJson(*k);
        break;
    case doc::ItemKind::Obstacle:
        if (const auto* o = scene.findObstacle(m_id))
            return doc::SceneWriter::obstacleJson(*o);
        break;
    }
    return {};
}

bool Inspector::edit(const QString& property, const QJsonValue& value)
{
    try {
        m_document->undoStack()->push(new doc::SetValue(m_document, m_kind, m_id, property, value));
    } catch (const doc::DocumentError& e) {
        m_error->setText(QString::fromStdString(e.what()));
        rebuild(); // snap the field back to the document's value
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
    rebuild();
}

void Inspector::rebuild()
{
    if (m_rebuilding)
        return;
    m_rebuilding = true;
    QJsonObject json = currentJson();
    const bool exists =
        m_kind == doc::ItemKind::Settings || m_kind == doc::ItemKind::ExportSettings || !json.isEmpty();
    if (!exists) {
        m_kind = doc::ItemKind::Settings;
        m_id = 0;
        json = currentJson();
    }
    m_title->setText(m_kind == doc::ItemKind::Settings ? kindTitle(m_kind)
                                                       : tr("%1 %2").arg(kindTitle(m_kind)).arg(m_id));
    delete m_form->layout();
    // deleteLater: the editor whose signal triggered this rebuild is still on the call stack.
    for (QWidget* w : m_form->findChildren<QWidget*>(Qt::FindDirectChildrenOnly)) {
        w->hide();
        w->setObjectName(QString());
        w->deleteLater();
    }
    auto* form = new QFormLayout(m_form);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);

    std::set<QString> shown;
    const auto addField = [&](const QString& path, const QString& label, FieldType type, const QString& unit,
                              double min, double max, const QJsonValue& value) {
        shown.insert(path);
        QWidget* editor = nullptr;
        switch (type) {
        case FieldType::Real: {
            auto* box = new QDoubleSpinBox(m_form);
            box->setRange(min, max);
            box->setDecimals(4);
            box->setKeyboardTracking(false);
            box->setValue(value.toDouble());
            if (!unit.isEmpty())
                box->setSuffix(QLatin1Char(' ') + unit);
            connect(box, &QDoubleSpinBox::valueChanged, this, [this, path](double v) { edit(path, v); });
            editor = box;
            break;
        }
        case FieldType::Integer: {
            auto* box = new QSpinBox(m_form);
            box->setRange(static_cast<int>(std::max(min, -2147483647.0)),
                          static_cast<int>(std::min(max, 2147483647.0)));
            box->setKeyboardTracking(false);
            box->setValue(value.toInt());
            if (!unit.isEmpty())
                box->setSuffix(QLatin1Char(' ') + unit);
            connect(box, &QSpinBox::valueChanged, this, [this, path](int v) { edit(path, v); });
            editor = box;
            break;
        }
        case FieldType::Bool: {
            auto* box = new QCheckBox(m_form);
            box->setChecked(value.toBool());
            connect(box, &QCheckBox::toggled, this, [this, path](bool v) { edit(path, v); });
            editor = box;
            break;
        }
        case FieldType::ShapeRef: {
            auto* combo = new QComboBox(m_form);
            combo->addItem(tr("none"), QVariant());
            for (const doc::Shape& shape : m_document->scene().shapes)
                combo->addItem(tr("%1 (%2)").arg(QString::fromStdString(shape.name)).arg(shape.id),
                               QVariant::fromValue(shape.id));
            const int at =
                value.isDouble()
                    ? combo->findData(QVariant::fromValue(static_cast<std::uint32_t>(value.toDouble())))
                    : 0;
            combo->setCurrentIndex(std::max(0, at));
            connect(combo, &QComboBox::activated, this, [this, path, combo](int index) {
                const QVariant id = combo->itemData(index);
                edit(path, id.isValid() ? QJsonValue(static_cast<double>(id.toUInt())) : QJsonValue());
            });
            editor = combo;
            break;
        }
        case FieldType::Text: {
            auto* line = new QLineEdit(value.toString(), m_form);
            connect(line, &QLineEdit::editingFinished, this, [this, path, line] {
                if (line->isModified())
                    edit(path, line->text());
            });
            editor = line;
            break;
        }
        }
        editor->setObjectName(QStringLiteral("field:") + path);
        if (max > min && type != FieldType::Bool && type != FieldType::Text)
            editor->setToolTip(tr("%1 (%2 to %3 %4)").arg(path).arg(min).arg(max).arg(unit));
        else
            editor->setToolTip(path);
        form->addRow(label, editor);
    };

    // Fields that mean nothing for this item's kind stay out of the form.
    const QString itemKind = json.value(QStringLiteral("kind")).toString();
    const auto applies = [&](const QString& path) {
        if (m_kind == doc::ItemKind::Keyframe && path.startsWith(QStringLiteral("plausibility.")))
            return itemKind != QLatin1String("attribute");
        if (m_kind == doc::ItemKind::Keyframe && path == QLatin1String("target.morphFrom"))
            return itemKind == QLatin1String("position") &&
                   valueAt(json, QStringLiteral("target.kind")).toString() == QLatin1String("shape");
        if (m_kind == doc::ItemKind::Obstacle && path == QLatin1String("radius"))
            return itemKind == QLatin1String("circle");
        return true;
    };
    for (const FieldSpec& f : specsFor(m_kind)) {
        const QString path = QString::fromLatin1(f.path);
        if (!applies(path)) {
            shown.insert(path);
            continue;
        }
        QJsonValue v = valueAt(json, path);
        if (v.isUndefined() || v.isNull())
            v = f.type == FieldType::Text       ? QJsonValue(QString())
                : f.type == FieldType::Bool     ? QJsonValue(f.defaultValue != 0.0)
                : f.type == FieldType::ShapeRef ? QJsonValue()
                                                : QJsonValue(f.defaultValue);
        addField(path, tr(f.label), f.type, QString::fromLatin1(f.unit), f.min, f.max, v);
    }
    std::vector<std::pair<QString, QJsonValue>> leaves;
    collectLeaves(json, QString(), leaves);
    bool moreHeader = false;
    for (const auto& [path, value] : leaves) {
        if (shown.count(path) || path == QLatin1String("id"))
            continue;
        if (!moreHeader) {
            form->addRow(new QLabel(tr("<b>More</b>"), m_form));
            moreHeader = true;
        }
        const FieldType type = value.isBool()     ? FieldType::Bool
                               : value.isString() ? FieldType::Text
                                                  : FieldType::Real;
        addField(path, path, type, QString(), -kBig, kBig, value);
    }
    m_diagnostics->setVisible(m_kind == doc::ItemKind::Keyframe && itemKind != QLatin1String("attribute"));
    m_rebuilding = false;
}

void Inspector::setDiagnostics(const std::optional<sim::KeyframeDiagnostics>& d)
{
    if (!d) {
        m_diagnostics->setText(tr("<b>Diagnostics</b><br>not simulated yet at the playhead"));
        return;
    }
    m_diagnostics->setText(
        tr("<b>Diagnostics</b> (at the playhead)<br>"
           "mean g %1, min g %2<br>acceptance %3%, attempts %4 mean / %5 max (%6 evaluations)<br>"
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
    return m_diagnostics->isHidden() ? QString() : m_diagnostics->text();
}

} // namespace ks::ui
