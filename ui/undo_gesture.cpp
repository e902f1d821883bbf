#include "undo_gesture.h"

#include <QUndoStack>

namespace ks::ui {

void UndoGesture::push(QUndoCommand* command, const QString& text)
{
    if (!m_open) {
        m_stack->beginMacro(text);
        m_open = true;
    }
    m_stack->push(command);
}

void UndoGesture::end()
{
    if (!m_open)
        return;
    m_open = false;
    ++m_id;
    m_stack->endMacro();
}

} // namespace ks::ui
