#pragma once

#include "render/lights.h"

#include <QWidget>
#include <functional>
#include <vector>

class QComboBox;
class QDoubleSpinBox;
class QUndoCommand;
class QVBoxLayout;

namespace ks::doc {
class Document;
}

namespace ks::ui {

/// The inspector's rows for the volumetric look's lights (doc::settings_fields::lights): per light
/// its kind, direction or position, colour and intensity, and a Remove button; an Add Light button
/// under them. Every change is one doc::ChangeLights undo step.
class LightsEditor : public QWidget
{
    Q_OBJECT
public:
    LightsEditor(doc::Document* document, QWidget* parent);

    /// Shows the document's lights (the rows are rebuilt when they changed).
    void sync();

signals:
    /// A change the document refused, and why in words (doc::describeError).
    void refused(const QString& message);

private:
    struct Row
    {
        QComboBox* kind = nullptr;
        QDoubleSpinBox* vector[3] = {};
        QDoubleSpinBox* color[3] = {};
        QDoubleSpinBox* intensity = nullptr;
    };
    void rebuildRows();
    void edited(std::size_t index);
    /// Pushes what make() returns (nothing when null); a DocumentError is reported by refused().
    void push(const std::function<QUndoCommand*()>& make);

    doc::Document* m_document;
    QVBoxLayout* m_rows = nullptr;
    std::vector<Row> m_widgets;
    std::vector<render::Light> m_shown;
};

} // namespace ks::ui
