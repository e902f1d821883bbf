#pragma once

#include "document/fields/field.h"
#include "document/scene.h"

#include <QWidget>

class QLabel;

namespace ks::ui {

/// The inspector's editor for one field, chosen by the field's type: number boxes with the unit
/// and range, a check box, a combo box of the enum's values, a colour row (a swatch opening
/// QColorDialog, the colour typed as #RRGGBB in sRGB, the alpha as a separate 0-100 % box), vec2/vec3
/// rows, a picker of shapes or sources, a row of curve samples. An optional
/// field gets a "set" check box in front. (The inspector installs ui::WheelGuard, so the wheel
/// never changes an unfocused value.)
class FieldEditor : public QWidget
{
    Q_OBJECT
public:
    /// The editor for `field`; `scene` lists the shapes and sources a reference may name.
    static FieldEditor* create(const doc::FieldInfo& field, const doc::Scene& scene, QWidget* parent);

    const doc::FieldInfo& field() const { return *m_field; }
    /// Shows `value` without emitting edited().
    void setValue(const doc::FieldValue& value);
    /// A sound-driven field (issue 28): "driven by low band (bass)" beside the value (a label
    /// named "drivenBy"); "" hides it.
    void setDrivenBy(const QString& signal);

signals:
    /// The artist set a new value.
    void edited(const ks::doc::FieldValue& value);

protected:
    FieldEditor(const doc::FieldInfo& field, QWidget* parent);
    virtual void show(const doc::FieldValue& value) = 0;
    bool showing() const { return m_showing; }

private:
    const doc::FieldInfo* m_field;
    bool m_showing = false;
    QLabel* m_drivenBy = nullptr;
};

/// "allAtStart" -> "All at start": an enum's JSON name in words.
QString enumWords(const char* json);

/// A field's tooltip: its help text (doc::FieldInfo::help), then its range and unit when it has
/// one ("[0, 1]"). Every editor FieldEditor::create makes carries it.
QString fieldToolTip(const doc::FieldInfo& field);

} // namespace ks::ui
