#include "field_editor.h"

#include "curve_editor.h"

#include "document/fields/field_json.h"
#include "render/srgb.h"

#include <QCheckBox>
#include <QColorDialog>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpressionValidator>
#include <QSignalBlocker>

#include <cmath>
#include <limits>

namespace ks::ui {

namespace {

using doc::Components;
using doc::FieldInfo;
using doc::FieldType;
using doc::FieldValue;

/// A spin box that shows numbers as an artist reads them ("191", "0.25", not "191.0000").
class NumberBox : public QDoubleSpinBox
{
public:
    explicit NumberBox(QWidget* parent) : QDoubleSpinBox(parent) { setKeyboardTracking(false); }
    QString textFromValue(double value) const override
    {
        return locale().toString(value, 'g', std::max(decimals() + 6, 7)).remove(locale().groupSeparator());
    }
};

NumberBox* numberBox(const FieldInfo& f, QWidget* parent)
{
    auto* box = new NumberBox(parent);
    const bool whole = f.type == FieldType::Integer;
    box->setDecimals(whole ? 0 : 6);
    const double step = whole ? 1.0 : std::pow(10.0, -box->decimals());
    const double lo = f.type == FieldType::Frames ? 0.0 : f.lo + (f.loOpen ? step : 0.0);
    const double hi = f.type == FieldType::Frames ? static_cast<double>(doc::kMaxFrames) : f.hi - (f.hiOpen ? step : 0.0);
    box->setRange(lo, hi);
    box->setSingleStep(whole || f.type == FieldType::Frames ? 1.0 : 0.1);
    if (*f.unit)
        box->setSuffix(QLatin1Char(' ') + QString::fromUtf8(f.unit));
    return box;
}

class NumberEditor : public FieldEditor
{
public:
    NumberEditor(const FieldInfo& f, QWidget* parent) : FieldEditor(f, parent), m_box(numberBox(f, this))
    {
        auto* layout = new QHBoxLayout(this);
        layout->setContentsMargins(0, 0, 0, 0);
        layout->addWidget(m_box);
        setFocusProxy(m_box);
        connect(m_box, &QDoubleSpinBox::valueChanged, this, [this](double v) {
            if (showing())
                return;
            if (field().type == FieldType::Integer)
                emit edited(static_cast<std::int64_t>(std::llround(v)));
            else
                emit edited(v);
        });
    }

protected:
    void show(const FieldValue& v) override
    {
        if (const auto* d = std::get_if<double>(&v))
            m_box->setValue(*d);
        else if (const auto* i = std::get_if<std::int64_t>(&v))
            m_box->setValue(static_cast<double>(*i));
    }

private:
    NumberBox* m_box;
};

class BoolEditor : public FieldEditor
{
public:
    BoolEditor(const FieldInfo& f, QWidget* parent) : FieldEditor(f, parent), m_box(new QCheckBox(this))
    {
        auto* layout = new QHBoxLayout(this);
        layout->setContentsMargins(0, 0, 0, 0);
        layout->addWidget(m_box);
        setFocusProxy(m_box);
        connect(m_box, &QCheckBox::toggled, this, [this](bool on) {
            if (!showing())
                emit edited(on);
        });
    }

protected:
    void show(const FieldValue& v) override
    {
        if (const auto* b = std::get_if<bool>(&v))
            m_box->setChecked(*b);
    }

private:
    QCheckBox* m_box;
};

/// Enums, and references to shapes or sources (by name).
class ChoiceEditor : public FieldEditor
{
public:
    ChoiceEditor(const FieldInfo& f, const doc::Scene& scene, QWidget* parent) : FieldEditor(f, parent), m_combo(new QComboBox(this))
    {
        auto* layout = new QHBoxLayout(this);
        layout->setContentsMargins(0, 0, 0, 0);
        layout->addWidget(m_combo);
        setFocusProxy(m_combo);
        if (f.type == FieldType::Enum) {
            for (const doc::EnumOption& o : f.options())
                m_combo->addItem(enumWords(o.json), QVariant::fromValue<qlonglong>(o.value));
        } else {
            if (f.optional)
                m_combo->addItem(tr("none"), QVariant());
            const auto add = [&](const std::string& name, std::uint32_t id) {
                m_combo->addItem(name.empty() ? tr("#%1").arg(id)
                                              : tr("%1 (#%2)").arg(QString::fromStdString(name)).arg(id),
                                 QVariant::fromValue<qlonglong>(id));
            };
            if (f.type == FieldType::ShapeRef)
                for (const doc::Shape& s : scene.shapes)
                    add(s.name, s.id);
            else
                for (const doc::Source& s : scene.sources)
                    add(s.def.name, s.def.id);
        }
        connect(m_combo, &QComboBox::activated, this, [this](int index) {
            const QVariant v = m_combo->itemData(index);
            emit edited(v.isValid() ? FieldValue(static_cast<std::int64_t>(v.toLongLong())) : FieldValue());
        });
    }

protected:
    void show(const FieldValue& v) override
    {
        const auto* i = std::get_if<std::int64_t>(&v);
        const int at = i ? m_combo->findData(QVariant::fromValue<qlonglong>(*i)) : m_combo->findData(QVariant());
        m_combo->setCurrentIndex(std::max(at, 0));
    }

private:
    QComboBox* m_combo;
};

QColor displayColor(const Components& c)
{
    // The document's colours are linear; the dialog and the swatch speak sRGB.
    const auto srgb = [](double v) { return render::linearToSrgb8(static_cast<float>(v)); };
    return QColor(srgb(c[0]), srgb(c[1]), srgb(c[2]), static_cast<int>(std::lround(std::clamp(c[3], 0.0, 1.0) * 255.0)));
}

Components linearColor(const QColor& c)
{
    const auto lin = [](int v) { return static_cast<double>(render::srgb8ToLinear(static_cast<std::uint8_t>(v))); };
    return {lin(c.red()), lin(c.green()), lin(c.blue()), c.alphaF()};
}

/// A colour as an artist types it: a swatch (opens QColorDialog, without its alpha channel so that
/// its HTML field reads #RRGGBB too), the colour as #RRGGBB (sRGB, the web's and After Effects'
/// habit) and the alpha as a separate percentage, 0-100 % (100 % opaque). Each part edits only
/// itself: typing the hex keeps the alpha exactly, changing the alpha keeps the colour exactly.
class ColorEditor : public FieldEditor
{
public:
    ColorEditor(const FieldInfo& f, QWidget* parent)
        : FieldEditor(f, parent), m_button(new QPushButton(this)), m_hex(new QLineEdit(this)), m_alpha(new NumberBox(this))
    {
        auto* layout = new QHBoxLayout(this);
        layout->setContentsMargins(0, 0, 0, 0);
        layout->setSpacing(2);
        layout->addWidget(m_button);
        layout->addWidget(m_hex, 1);
        layout->addWidget(m_alpha, 1);
        setFocusProxy(m_hex);
        m_button->setObjectName(QStringLiteral("colorButton"));
        m_button->setFixedWidth(m_button->fontMetrics().height() * 2);
        m_button->setToolTip(tr("Pick the colour"));
        m_hex->setObjectName(QStringLiteral("colorHex"));
        m_hex->setPlaceholderText(QStringLiteral("#RRGGBB"));
        m_hex->setToolTip(tr("The colour as #RRGGBB (sRGB hex, as on the web); the alpha is the box beside it"));
        static const QRegularExpression hex(QStringLiteral("#?[0-9A-Fa-f]{0,6}"));
        m_hex->setValidator(new QRegularExpressionValidator(hex, m_hex));
        m_hex->setMaxLength(7);
        m_alpha->setObjectName(QStringLiteral("colorAlpha"));
        m_alpha->setDecimals(1);
        m_alpha->setRange(0.0, 100.0);
        m_alpha->setSingleStep(5.0);
        m_alpha->setSuffix(QStringLiteral(" %"));
        m_alpha->setToolTip(tr("Alpha: 0 % transparent, 100 % opaque"));
        connect(m_button, &QPushButton::clicked, this, [this] {
            QColorDialog dialog(displayColor(m_value), this);
            dialog.setObjectName(QStringLiteral("colorDialog"));
            dialog.setWindowTitle(QString::fromUtf8(field().label));
            if (dialog.exec() == QDialog::Accepted)
                emitColor(dialog.currentColor());
        });
        connect(m_hex, &QLineEdit::editingFinished, this, [this] {
            if (!m_hex->isModified())
                return;
            m_hex->setModified(false);
            QString text = m_hex->text().trimmed();
            if (!text.startsWith(QLatin1Char('#')))
                text.prepend(QLatin1Char('#'));
            const QColor typed = QColor::fromString(text);
            if (text.size() != 7 || !typed.isValid()) {
                show(m_value); // not a colour: back to the document's
                return;
            }
            emitColor(typed);
        });
        connect(m_alpha, &QDoubleSpinBox::valueChanged, this, [this](double percent) {
            if (showing())
                return;
            Components c = m_value;
            c[3] = percent / 100.0;
            emit edited(c);
        });
    }

protected:
    void show(const FieldValue& v) override
    {
        if (const auto* c = std::get_if<Components>(&v))
            m_value = *c;
        const QColor shown = displayColor(m_value);
        const QString hex = shown.name(QColor::HexRgb).toUpper();
        m_hex->setText(hex);
        m_hex->setModified(false);
        {
            const QSignalBlocker block(m_alpha);
            m_alpha->setValue(std::clamp(m_value[3], 0.0, 1.0) * 100.0);
        }
        m_button->setStyleSheet(QStringLiteral("background-color: %1;").arg(hex));
    }

private:
    /// An sRGB colour picked or typed: its RGB replaces the value's, the alpha stays.
    void emitColor(const QColor& srgb)
    {
        Components c = linearColor(srgb);
        c[3] = m_value[3];
        emit edited(c);
    }

    QPushButton* m_button;
    QLineEdit* m_hex;
    NumberBox* m_alpha;
    Components m_value{1.0, 1.0, 1.0, 1.0};
};

class VectorEditor : public FieldEditor
{
public:
    VectorEditor(const FieldInfo& f, QWidget* parent) : FieldEditor(f, parent)
    {
        auto* layout = new QHBoxLayout(this);
        layout->setContentsMargins(0, 0, 0, 0);
        layout->setSpacing(2);
        const int n = f.type == FieldType::Vec3 ? 3 : 2;
        FieldInfo component = f;
        component.type = FieldType::Real;
        component.unit = "";
        const QString axes = QStringLiteral("xyz");
        for (int i = 0; i < n; ++i) {
            NumberBox* box = numberBox(component, this);
            box->setPrefix(axes.at(i) + QLatin1Char(' '));
            box->setObjectName(axes.at(i));
            layout->addWidget(box, 1);
            m_boxes.push_back(box);
            connect(box, &QDoubleSpinBox::valueChanged, this, [this] {
                if (showing())
                    return;
                Components c = m_value;
                for (std::size_t a = 0; a < m_boxes.size(); ++a)
                    c[a] = m_boxes[a]->value();
                emit edited(c);
            });
        }
        setFocusProxy(m_boxes.front());
    }

protected:
    void show(const FieldValue& v) override
    {
        if (const auto* c = std::get_if<Components>(&v))
            m_value = *c;
        for (std::size_t a = 0; a < m_boxes.size(); ++a)
            m_boxes[a]->setValue(m_value[a]);
    }

private:
    std::vector<NumberBox*> m_boxes;
    Components m_value{};
};

/// Text, and curve samples as "1, 0.5, 0".
class LineEditor : public FieldEditor
{
public:
    LineEditor(const FieldInfo& f, QWidget* parent) : FieldEditor(f, parent), m_line(new QLineEdit(this))
    {
        auto* layout = new QHBoxLayout(this);
        layout->setContentsMargins(0, 0, 0, 0);
        layout->addWidget(m_line);
        setFocusProxy(m_line);
        if (f.type == FieldType::Curve)
            m_line->setPlaceholderText(tr("samples from start to arrival, e.g. 1, 0.5, 0"));
        if (f.fileFilter) {
            // A file field: typed, or chosen (kept absolute, like an import's file; saving makes it
            // relative to the document where it lies below its folder).
            auto* choose = new QPushButton(tr("Choose..."), this);
            choose->setObjectName(QStringLiteral("chooseFile"));
            layout->addWidget(choose);
            connect(choose, &QPushButton::clicked, this, [this] {
                const QFileInfo current(m_line->text());
                const QString chosen = QFileDialog::getOpenFileName(
                    this, tr("Choose the %1").arg(QString::fromUtf8(field().label).toLower()),
                    current.isAbsolute() ? current.absolutePath() : QString(), QString::fromUtf8(field().fileFilter));
                if (chosen.isEmpty())
                    return;
                m_line->setText(QFileInfo(chosen).absoluteFilePath());
                m_line->setModified(false);
                emit edited(m_line->text());
            });
        }
        connect(m_line, &QLineEdit::editingFinished, this, [this] {
            if (!m_line->isModified())
                return;
            m_line->setModified(false);
            if (field().type != FieldType::Curve) {
                emit edited(m_line->text());
                return;
            }
            std::vector<double> samples;
            for (const QString& part : m_line->text().split(QLatin1Char(','), Qt::SkipEmptyParts)) {
                bool ok = false;
                const double v = locale().toDouble(part.trimmed(), &ok);
                samples.push_back(ok ? v : std::numeric_limits<double>::quiet_NaN());
            }
            emit edited(samples);
        });
    }

protected:
    void show(const FieldValue& v) override
    {
        if (const auto* s = std::get_if<QString>(&v)) {
            m_line->setText(*s);
        } else if (const auto* samples = std::get_if<std::vector<double>>(&v)) {
            QStringList parts;
            for (double x : *samples)
                parts << locale().toString(x, 'g', 6);
            m_line->setText(parts.join(QStringLiteral(", ")));
        }
        m_line->setModified(false);
    }

private:
    QLineEdit* m_line;
};

/// An optional field: a "set" box in front of the value's own editor.
class OptionalEditor : public FieldEditor
{
public:
    OptionalEditor(const FieldInfo& f, FieldEditor* inner, FieldValue first, QWidget* parent)
        : FieldEditor(f, parent), m_set(new QCheckBox(this)), m_inner(inner), m_last(std::move(first))
    {
        auto* layout = new QHBoxLayout(this);
        layout->setContentsMargins(0, 0, 0, 0);
        m_set->setObjectName(QStringLiteral("set"));
        m_set->setToolTip(tr("Set this value (unset: not changed by this item)"));
        inner->setParent(this);
        layout->addWidget(m_set);
        layout->addWidget(inner, 1);
        connect(m_set, &QCheckBox::toggled, this, [this](bool on) {
            m_inner->setEnabled(on);
            if (!showing())
                emit edited(on ? m_last : FieldValue());
        });
        connect(inner, &FieldEditor::edited, this, [this](const FieldValue& v) { emit edited(v); });
    }

protected:
    void show(const FieldValue& v) override
    {
        const bool set = !std::holds_alternative<std::monostate>(v);
        if (set)
            m_last = v;
        m_set->setChecked(set);
        m_inner->setEnabled(set);
        m_inner->setValue(m_last);
    }

private:
    QCheckBox* m_set;
    FieldEditor* m_inner;
    FieldValue m_last;
};

/// The value an optional field takes when its "set" box is first ticked.
FieldValue firstValue(const FieldInfo& f, const doc::Scene& scene)
{
    switch (f.type) {
    case FieldType::Color: return Components{1.0, 1.0, 1.0, 1.0};
    case FieldType::Vec2:
    case FieldType::Vec3: return Components{};
    case FieldType::Integer: return static_cast<std::int64_t>(std::max(f.lo, 0.0));
    case FieldType::ShapeRef:
        return scene.shapes.empty() ? FieldValue() : FieldValue(static_cast<std::int64_t>(scene.shapes.front().id));
    case FieldType::SourceRef:
        return scene.sources.empty() ? FieldValue() : FieldValue(static_cast<std::int64_t>(scene.sources.front().def.id));
    case FieldType::Bool: return false;
    case FieldType::Text: return QString();
    case FieldType::Curve: return std::vector<double>{1.0, 0.0};
    default: return std::clamp(1.0, f.lo, f.hi);
    }
}

} // namespace

FieldEditor::FieldEditor(const doc::FieldInfo& field, QWidget* parent) : QWidget(parent), m_field(&field) {}

void FieldEditor::setDrivenBy(const QString& signal)
{
    if (signal.isEmpty() && !m_drivenBy)
        return;
    if (!m_drivenBy) {
        m_drivenBy = new QLabel(this);
        m_drivenBy->setObjectName(QStringLiteral("drivenBy"));
        layout()->addWidget(m_drivenBy);
    }
    m_drivenBy->setText(tr("driven by %1").arg(signal));
    m_drivenBy->setVisible(!signal.isEmpty());
}

void FieldEditor::setValue(const doc::FieldValue& value)
{
    m_showing = true;
    show(value);
    m_showing = false;
}

FieldEditor* FieldEditor::create(const doc::FieldInfo& f, const doc::Scene& scene, QWidget* parent)
{
    FieldEditor* editor = nullptr;
    switch (f.type) {
    case FieldType::Real:
    case FieldType::Integer:
    case FieldType::Frames: editor = new NumberEditor(f, parent); break;
    case FieldType::Bool: editor = new BoolEditor(f, parent); break;
    case FieldType::Enum:
    case FieldType::ShapeRef:
    case FieldType::SourceRef: editor = new ChoiceEditor(f, scene, parent); break;
    case FieldType::Color: editor = new ColorEditor(f, parent); break;
    case FieldType::Vec2:
    case FieldType::Vec3: editor = new VectorEditor(f, parent); break;
    case FieldType::Text: editor = new LineEditor(f, parent); break;
    case FieldType::Curve: editor = new CurveEditor(f, parent); break;
    case FieldType::Custom: return nullptr;
    }
    // References with a "none" entry carry their own unset state.
    if (f.optional && f.type != FieldType::ShapeRef && f.type != FieldType::SourceRef)
        editor = new OptionalEditor(f, editor, firstValue(f, scene), parent);
    editor->setToolTip(fieldToolTip(f));
    return editor;
}

QString fieldToolTip(const doc::FieldInfo& f)
{
    const QString help = QString::fromUtf8(f.help);
    // Colours are typed as hex and a percentage; an unbounded coordinate has no range worth saying.
    const bool unbounded = f.lo <= -doc::kMaxCoordinate && f.hi >= doc::kMaxCoordinate;
    const QString range = f.type == FieldType::Color || unbounded ? QString() : doc::rangeText(f);
    if (range.isEmpty())
        return help;
    return QObject::tr("%1\nRange: %2 %3").arg(help, range, QString::fromUtf8(f.unit)).trimmed();
}

QString enumWords(const char* json)
{
    QString out;
    for (const char* c = json; *c; ++c) {
        const QChar ch = QLatin1Char(*c);
        if (ch.isUpper() && !out.isEmpty())
            out += QLatin1Char(' ') + ch.toLower();
        else
            out += out.isEmpty() ? ch.toUpper() : ch;
    }
    return out;
}

} // namespace ks::ui
