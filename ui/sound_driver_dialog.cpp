#include "sound_driver_dialog.h"

#include "audio/audio_analysis.h"
#include "document/animation_json.h"
#include "document/fields/settings_fields.h"
#include "document/limits.h"
#include "document/scene.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QStringList>
#include <QVBoxLayout>
#include <algorithm>

namespace ks::ui {

namespace {

QString signalWords(audio::AudioSignal s)
{
    switch (s) {
    case audio::AudioSignal::Envelope:
        return QObject::tr("Envelope (loudness)");
    case audio::AudioSignal::Low:
        return QObject::tr("Low band (bass)");
    case audio::AudioSignal::Mid:
        return QObject::tr("Mid band");
    case audio::AudioSignal::High:
        return QObject::tr("High band (treble)");
    case audio::AudioSignal::Onsets:
        return QObject::tr("Onsets (hits)");
    case audio::AudioSignal::Beats:
        return QObject::tr("Beats");
    }
    return {};
}

QDoubleSpinBox* box(const QString& name, double lo, double hi, int decimals, const QString& suffix,
                    QWidget* parent)
{
    auto* b = new QDoubleSpinBox(parent);
    b->setObjectName(name);
    lo = std::max(lo, -doc::kMaxCoordinate); // an unbounded field: a box still needs ends
    hi = std::min(hi, doc::kMaxCoordinate);
    b->setKeyboardTracking(false);
    b->setDecimals(decimals);
    b->setRange(lo, hi);
    b->setSingleStep(0.1);
    if (!suffix.isEmpty())
        b->setSuffix(QLatin1Char(' ') + suffix);
    return b;
}

/// "0.5" for a number, "(1, 0, 0, 1)" for a vector or colour.
QString valueWords(const sim::DriverValue& v, int components)
{
    if (components == 1)
        return QString::number(v[0]);
    QStringList parts;
    for (int i = 0; i < components; ++i)
        parts << QString::number(v[static_cast<std::size_t>(i)]);
    return QLatin1Char('(') + parts.join(QStringLiteral(", ")) + QLatin1Char(')');
}

/// One box per component, side by side (a number: the box itself).
QWidget* componentRow(const std::vector<QDoubleSpinBox*>& boxes, QWidget* parent)
{
    if (boxes.size() == 1)
        return boxes.front();
    auto* row = new QWidget(parent);
    auto* h = new QHBoxLayout(row);
    h->setContentsMargins(0, 0, 0, 0);
    for (QDoubleSpinBox* b : boxes)
        h->addWidget(b);
    return row;
}

} // namespace

SoundDriverDialog::SoundDriverDialog(const doc::FieldInfo& field, const doc::Settings& settings,
                                     const sim::AudioDriver& initial, QWidget* parent)
    : QDialog(parent), m_signal(new QComboBox(this)), m_components(std::max(1, doc::animationComponents(field)))
{
    setObjectName(QStringLiteral("soundDriverDialog"));
    setWindowTitle(tr("Drive %1 with Sound").arg(QString::fromUtf8(field.label)));
    m_signal->setObjectName(QStringLiteral("driverSignal"));
    for (int i = 0; i < audio::kAudioSignalCount; ++i) {
        const auto s = static_cast<audio::AudioSignal>(i);
        m_signal->addItem(signalWords(s), QString::fromLatin1(audio::audioSignalName(s)));
    }
    m_signal->setCurrentIndex(std::max(0, m_signal->findData(QString::fromStdString(initial.signal))));
    const QString unit = QString::fromUtf8(field.unit);
    for (int i = 0; i < m_components; ++i) {
        const QString suffix = m_components == 1 ? QString() : QStringLiteral(".%1").arg(i);
        m_min.push_back(box(QStringLiteral("driverMin") + suffix, field.lo, field.hi, 4, unit, this));
        m_max.push_back(box(QStringLiteral("driverMax") + suffix, field.lo, field.hi, 4, unit, this));
        m_min.back()->setValue(initial.min[static_cast<std::size_t>(i)]);
        m_max.back()->setValue(initial.max[static_cast<std::size_t>(i)]);
        m_min.back()->setToolTip(tr("The value in silence (the signal at 0)"));
        m_max.back()->setToolTip(tr("The value at the signal's loudest (1); below Min inverts the signal"));
    }
    m_attack = box(QStringLiteral("driverAttack"), 0.0, doc::kMaxDriverSeconds, 3, tr("s"), this);
    m_release = box(QStringLiteral("driverRelease"), 0.0, doc::kMaxDriverSeconds, 3, tr("s"), this);
    m_attack->setSingleStep(0.01);
    m_release->setSingleStep(0.01);
    m_attack->setValue(initial.attack);
    m_release->setValue(initial.release);
    m_attack->setToolTip(tr("Seconds to rise towards a louder signal (0: at once)"));
    m_release->setToolTip(tr("Seconds to fall back towards a quieter one (0: at once)"));

    // The cut-offs are the scene's (every low / mid / high driver follows them), edited here through
    // their field descriptions as the inspector would.
    const auto bandBox = [&](const doc::FieldInfo& f, const char* name, double value) {
        QDoubleSpinBox* b = box(QString::fromLatin1(name), f.lo, f.hi, 0, QString::fromUtf8(f.unit), this);
        b->setRange(f.lo, f.hi); // Hz, beyond box()'s coordinate bounds
        b->setSingleStep(10.0);
        b->setValue(value);
        b->setToolTip(QString::fromUtf8(f.help));
        return std::pair{b, QString::fromUtf8(f.label)};
    };
    const auto [low, lowLabel] = bandBox(doc::settings_fields::audioLowHz.info, "driverLowHz", settings.audioLowHz);
    const auto [high, highLabel] = bandBox(doc::settings_fields::audioHighHz.info, "driverHighHz", settings.audioHighHz);
    m_lowHz = low;
    m_highHz = high;
    auto* bands = new QLabel(this);
    bands->setObjectName(QStringLiteral("driverBands"));
    bands->setWordWrap(true);

    auto* form = new QFormLayout;
    form->addRow(tr("Signal"), m_signal);
    form->addRow(lowLabel, m_lowHz);
    form->addRow(highLabel, m_highHz);
    form->addRow(bands);
    form->addRow(tr("Min"), componentRow(m_min, this));
    form->addRow(tr("Max"), componentRow(m_max, this));
    form->addRow(tr("Attack"), m_attack);
    form->addRow(tr("Release"), m_release);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    const auto sayBands = [this, bands, buttons] {
        const double lo = m_lowHz->value(), hi = m_highHz->value();
        const bool ordered = hi > lo;
        bands->setText(ordered ? tr("Bands of this scene (every driver's): low below %1 Hz, mid %1 to %2 Hz, "
                                    "high above %2 Hz.")
                                     .arg(lo)
                                     .arg(hi)
                               : tr("The high band must start above the low band's cut-off (%1 Hz).").arg(lo));
        buttons->button(QDialogButtonBox::Ok)->setEnabled(ordered);
    };
    connect(m_lowHz, &QDoubleSpinBox::valueChanged, this, sayBands);
    connect(m_highHz, &QDoubleSpinBox::valueChanged, this, sayBands);
    sayBands();
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(buttons);
}

sim::AudioDriver SoundDriverDialog::driver() const
{
    sim::AudioDriver d;
    d.signal = m_signal->currentData().toString().toStdString();
    for (std::size_t i = 0; i < m_min.size(); ++i) {
        d.min[i] = m_min[i]->value();
        d.max[i] = m_max[i]->value();
    }
    d.attack = m_attack->value();
    d.release = m_release->value();
    return d;
}

double SoundDriverDialog::lowHz() const
{
    return m_lowHz->value();
}

double SoundDriverDialog::highHz() const
{
    return m_highHz->value();
}

sim::AudioDriver firstDriver(const doc::FieldInfo& field, const sim::AnimationValue& value)
{
    sim::AudioDriver d;
    d.signal = audio::audioSignalName(audio::AudioSignal::Low);
    for (std::size_t i = 0; i < static_cast<std::size_t>(std::max(1, doc::animationComponents(field))); ++i) {
        d.min[i] = std::clamp(value[i], field.lo, field.hi);
        d.max[i] = std::clamp(value[i] != 0.0 ? 2.0 * value[i] : value[i] + 1.0, field.lo, field.hi);
    }
    return d;
}

QString signalName(const sim::AudioDriver& d)
{
    const auto s = audio::audioSignalFromName(d.signal);
    return s ? signalWords(*s).toLower() : QString::fromStdString(d.signal);
}

QString driverWords(const sim::AudioDriver& d, int components)
{
    const QString signal = signalName(d);
    return QObject::tr("%1 (%2 to %3, attack %4 s, release %5 s)")
        .arg(signal)
        .arg(valueWords(d.min, components))
        .arg(valueWords(d.max, components))
        .arg(d.attack)
        .arg(d.release);
}

} // namespace ks::ui
