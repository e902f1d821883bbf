#include "camera_keys_editor.h"

#include "document/commands/camera_key_commands.h"
#include "document/document.h"
#include "document/document_error.h"
#include "document/fields/item_fields.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QUndoStack>
#include <QVBoxLayout>

namespace ks::ui {

CameraKeysEditor::CameraKeysEditor(doc::Document* document, QWidget* parent) : QWidget(parent), m_document(document)
{
    m_rows = new QVBoxLayout(this);
    m_rows->setContentsMargins(0, 0, 0, 0);
    rebuildRows();
}

void CameraKeysEditor::sync()
{
    if (m_document->scene().settings.cameraKeys != m_shown)
        rebuildRows();
}

void CameraKeysEditor::rebuildRows()
{
    while (QLayoutItem* item = m_rows->takeAt(0)) {
        if (QWidget* w = item->widget()) {
            w->hide();
            w->deleteLater(); // the button whose click led here may still be on the call stack
        }
        delete item;
    }
    m_shown = m_document->scene().settings.cameraKeys;
    if (m_shown.empty()) {
        auto* hint = new QLabel(tr("No camera keys: the camera stands still. Orbit the viewport to a view and "
                                   "choose View > Set Camera Key at Current Frame."),
                                this);
        hint->setWordWrap(true);
        m_rows->addWidget(hint);
        return;
    }
    for (const render::CameraKey& key : m_shown) {
        auto* row = new QWidget(this);
        row->setObjectName(QStringLiteral("cameraKey:%1").arg(key.frame));
        auto* layout = new QHBoxLayout(row);
        layout->setContentsMargins(0, 0, 0, 0);
        auto* label = new QLabel(tr("Frame %1: eye (%2, %3, %4)")
                                     .arg(key.frame)
                                     .arg(key.position.x(), 0, 'g', 3)
                                     .arg(key.position.y(), 0, 'g', 3)
                                     .arg(key.position.z(), 0, 'g', 3),
                                 row);
        label->setWordWrap(true);
        layout->addWidget(label, 1);
        auto* remove = new QPushButton(tr("Remove"), row);
        remove->setObjectName(QStringLiteral("removeCameraKey:%1").arg(key.frame));
        remove->setToolTip(tr("Removes the camera key at frame %1").arg(key.frame));
        const std::int64_t frame = key.frame;
        connect(remove, &QPushButton::clicked, this, [this, frame] { removeKey(frame); });
        layout->addWidget(remove);
        m_rows->addWidget(row);
    }
}

void CameraKeysEditor::removeKey(std::int64_t frame)
{
    try {
        if (QUndoCommand* command = doc::ChangeCameraKeys::removeKey(m_document, frame))
            m_document->undoStack()->push(command);
    } catch (const doc::DocumentError& e) {
        emit refused(doc::describeError(m_document->scene(), e));
    }
}

} // namespace ks::ui
