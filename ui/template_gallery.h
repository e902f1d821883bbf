#pragma once

#include "document/scene.h"
#include "document/templates.h"

#include <QDialog>

class QLabel;
class QLineEdit;
class QListWidget;
class QSpinBox;

namespace ks::ui {

/// File > New: the templates of doc::templates() in a list, the first one selected, so Enter picks
/// it. The text template asks for its string (and every template for a particle count) below the
/// list; a bad value keeps the dialog open with the reason shown.
class TemplateGallery : public QDialog
{
    Q_OBJECT
public:
    static constexpr const char* kObjectName = "templateGallery";

    explicit TemplateGallery(QWidget* parent = nullptr);

    /// The template chosen and what it is made with.
    doc::TemplateKind kind() const;
    doc::TemplateOptions options() const;
    /// The scene the choice makes (valid after the dialog was accepted).
    const doc::Scene& scene() const { return m_scene; }

    void accept() override;

private:
    void onCurrentChanged();

    QListWidget* m_list = nullptr;
    QLabel* m_description = nullptr;
    QLineEdit* m_text = nullptr;
    QSpinBox* m_particles = nullptr;
    QLabel* m_error = nullptr;
    doc::Scene m_scene;
};

} // namespace ks::ui
