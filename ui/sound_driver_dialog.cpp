#include "sound_driver_dialog.h"

#include "audio/audio_analysis.h"
#include "document/animation_json.h"
#include "document/limits.h"
#include "document/scene.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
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

} // namespace

SoundDriverDialog::SoundDriverDialog(const doc::FieldInfo& field, const doc::Settings& settings,
                                     const sim::AudioDriver& initial, QWidget* parent)
    : QDialog(parent), m_signal(new QComboBox(this))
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
    m_min = box(QStringLiteral("driverMin"), field.lo, field.hi, 4, unit, this);
    m_max = box(QStringLiteral("driverMax"), field.lo, field.hi, 4, unit, this);
    m_attack = box(QStringLiteral("driverAttack"), 0.0, doc::kMaxDriverSeconds, 3, tr("s"), this);
    m_release = box(QStringLiteral("driverRelease"), 0.0, doc::kMaxDriverSeconds, 3, tr("s"), this);
    m_attack->setSingleStep(0.01);
    m_release->setSingleStep(0.01);
    m_min->setValue(initial.min[0]);
    m_max->setValue(initial.max[0]);
    m_attack->setValue(initial.attack);
    m_release->setValue(initial.release);
    m_min->setToolTip(tr("The value in silence (the signal at 0)"));
    m_max->setToolTip(tr("The value at the signal's loudest (1); below Min inverts the signal"));
    m_attack->setToolTip(tr("Seconds to rise towards a louder signal (0: at once)"));
    m_release->setToolTip(tr("Seconds to fall back towards a quieter one (0: at once)"));

    auto* bands = new QLabel(tr("Bands of this scene: low below %1 Hz, mid %1 to %2 Hz, high above %2 Hz "
                                "(Scene settings, Sound).")
                                 .arg(settings.audioLowHz)
                                 .arg(settings.audioHighHz),
                             this);
    bands->setObjectName(QStringLiteral("driverBands"));
    bands->setWordWrap(true);

    auto* form = new QFormLayout;
    form->addRow(tr("Signal"), m_signal);
    form->addRow(bands);
    form->addRow(tr("Min"), m_min);
    form->addRow(tr("Max"), m_max);
    form->addRow(tr("Attack"), m_attack);
    form->addRow(tr("Release"), m_release);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(buttons);
}

sim::AudioDriver SoundDriverDialog::driver() const
{
    sim::AudioDriver d;
    d.signal = m_signal->currentData().toString().toStdString();
    d.min[0] = m_min->value();
    d.max[0] = m_max->value();
    d.attack = m_attack->value();
    d.release = m_release->value();
    return d;
}

sim::AudioDriver firstDriver(const doc::FieldInfo& field, double value)
{
    sim::AudioDriver d;
    d.signal = audio::audioSignalName(audio::AudioSignal::Low);
    d.min[0] = std::clamp(value, field.lo, field.hi);
    d.max[0] = std::clamp(value != 0.0 ? 2.0 * value : value + 1.0, field.lo, field.hi);
    return d;
}

QString driverWords(const sim::AudioDriver& d)
{
    const auto s = audio::audioSignalFromName(d.signal);
    const QString signal = s ? signalWords(*s).toLower() : QString::fromStdString(d.signal);
    return QObject::tr("%1 (%2 to %3, attack %4 s, release %5 s)")
        .arg(signal)
        .arg(d.min[0])
        .arg(d.max[0])
        .arg(d.attack)
        .arg(d.release);
}

} // namespace ks::ui
