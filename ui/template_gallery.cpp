#include "template_gallery.h"

#include "document/document_error.h"

#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

namespace ks::ui {

TemplateGallery::TemplateGallery(QWidget* parent) : QDialog(parent)
{
    setObjectName(QString::fromLatin1(kObjectName));
    setWindowTitle(tr("New from Template"));
    m_list = new QListWidget(this);
    m_list->setObjectName(QStringLiteral("templateList"));
    for (const doc::TemplateInfo& t : doc::templates()) {
        auto* item = new QListWidgetItem(t.title, m_list);
        item->setData(Qt::UserRole, static_cast<int>(t.kind));
        item->setData(Qt::UserRole + 1, t.description);
        item->setData(Qt::UserRole + 2, t.asksForText);
        item->setData(Qt::UserRole + 3, static_cast<qulonglong>(t.particles));
        item->setToolTip(t.description);
    }
    m_description = new QLabel(this);
    m_description->setWordWrap(true);

    const doc::TemplateOptions defaults;
    m_text = new QLineEdit(defaults.text, this);
    m_text->setObjectName(QStringLiteral("templateText"));
    m_text->setPlaceholderText(tr("the word the smoke forms"));
    m_particles = new QSpinBox(this);
    m_particles->setObjectName(QStringLiteral("templateParticles"));
    m_particles->setRange(100, 1000000);
    m_particles->setSingleStep(1000);
    m_particles->setGroupSeparatorShown(true);
    m_particles->setValue(static_cast<int>(defaults.particles));
    auto* form = new QFormLayout;
    form->addRow(tr("&Text"), m_text);
    form->addRow(tr("&Particles"), m_particles);

    m_error = new QLabel(this);
    m_error->setObjectName(QStringLiteral("templateError"));
    m_error->setWordWrap(true);
    m_error->hide();

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Create"));
    buttons->button(QDialogButtonBox::Ok)->setDefault(true);
    connect(buttons, &QDialogButtonBox::accepted, this, &TemplateGallery::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(m_list, &QListWidget::currentRowChanged, this, &TemplateGallery::onCurrentChanged);
    connect(m_list, &QListWidget::itemDoubleClicked, this, &TemplateGallery::accept);

    auto* layout = new QVBoxLayout(this);
    layout->addWidget(m_list, 1);
    layout->addWidget(m_description);
    layout->addLayout(form);
    layout->addWidget(m_error);
    layout->addWidget(buttons);
    m_list->setCurrentRow(0);
    m_list->setFocus();
}

doc::TemplateKind TemplateGallery::kind() const
{
    const QListWidgetItem* item = m_list->currentItem();
    return item ? static_cast<doc::TemplateKind>(item->data(Qt::UserRole).toInt()) : doc::TemplateKind::Empty;
}

doc::TemplateOptions TemplateGallery::options() const
{
    doc::TemplateOptions o;
    o.text = m_text->text();
    o.particles = static_cast<std::uint64_t>(m_particles->value());
    return o;
}

void TemplateGallery::onCurrentChanged()
{
    const QListWidgetItem* item = m_list->currentItem();
    m_description->setText(item ? item->data(Qt::UserRole + 1).toString() : QString());
    const bool text = item && item->data(Qt::UserRole + 2).toBool();
    m_text->setEnabled(text);
    if (item)
        m_particles->setValue(static_cast<int>(item->data(Qt::UserRole + 3).toULongLong()));
    m_particles->setEnabled(kind() != doc::TemplateKind::Empty);
    m_error->hide();
}

void TemplateGallery::accept()
{
    try {
        m_scene = doc::makeTemplate(kind(), options());
    } catch (const doc::DocumentError& e) {
        m_error->setText(QString::fromStdString(e.what()));
        m_error->show();
        return;
    }
    QDialog::accept();
}

} // namespace ks::ui
