#pragma once

#include "document/fields/field.h"
#include "sim/animation.h"
#include "sim/audio_driver.h"

#include <QDialog>
#include <vector>

class QComboBox;
class QDoubleSpinBox;

namespace ks::doc {
struct Settings;
}

namespace ks::ui {

/// "Drive with Sound…" / "Edit Driver…" (issue 28): the signal a field follows (envelope, low /
/// mid / high band, onsets, beats), the values at silence and at full signal (min, max, in the
/// field's range and unit; a vector or colour field has one box per component, all driven
/// together) and the attack and release in seconds, and the document's band cut-offs
/// (settings.audio.lowHz / highHz, boxes made from their field descriptions: label, unit, range,
/// help; the bands they make said under them, OK disabled while low is not below high). Object
/// names: soundDriverDialog, driverSignal, driverMin / driverMax (a number; a vector's or colour's
/// component k is driverMin.k / driverMax.k), driverAttack, driverRelease, driverLowHz,
/// driverHighHz, driverBands.
class SoundDriverDialog : public QDialog
{
    Q_OBJECT
public:
    SoundDriverDialog(const doc::FieldInfo& field, const doc::Settings& settings,
                      const sim::AudioDriver& initial, QWidget* parent);

    /// The driver as the dialog shows it.
    sim::AudioDriver driver() const;
    /// The band cut-offs as the dialog shows them (Hz).
    double lowHz() const;
    double highHz() const;

private:
    QComboBox* m_signal;
    int m_components;
    std::vector<QDoubleSpinBox*> m_min; ///< one per component
    std::vector<QDoubleSpinBox*> m_max;
    QDoubleSpinBox* m_attack;
    QDoubleSpinBox* m_release;
    QDoubleSpinBox* m_lowHz;
    QDoubleSpinBox* m_highHz;
};

/// A new driver's first values for a field now at `value`: the low band, each component from its
/// value (at silence) to twice it (1 above it when it is 0), in the field's range, no smoothing.
sim::AudioDriver firstDriver(const doc::FieldInfo& field, const sim::AnimationValue& value);

/// "the low band (0.5 to 3, attack 0.05 s, release 0.3 s)": a driver of a field with `components`
/// components in words, for tooltips (a vector's ends in parentheses).
QString driverWords(const sim::AudioDriver& driver, int components);

/// "low band (bass)": the signal a driver follows, in words.
QString signalName(const sim::AudioDriver& driver);

} // namespace ks::ui
