#pragma once

#include <QString>

class QUndoCommand;
class QUndoStack;

namespace ks::ui {

/// One mouse drag = one undo step. The document's commands merge with the previous command of
/// the same item and property (QUndoCommand::mergeWith), which alone would also fold two separate
/// drags of the same item into one step. A gesture puts the commands of one drag into a macro:
/// inside it they still merge into one child, and a finished macro never merges with what
/// follows, so the next drag is a step of its own.
class UndoGesture
{
public:
    explicit UndoGesture(QUndoStack* stack) : m_stack(stack) {}
    UndoGesture(const UndoGesture&) = delete;
    UndoGesture& operator=(const UndoGesture&) = delete;
    ~UndoGesture() { end(); }

    /// Pushes `command` into the open gesture, opening it (named `text`) on the first push, so a
    /// click without a change leaves no empty step.
    void push(QUndoCommand* command, const QString& text);
    /// Closes the gesture (mouse release); harmless when none is open.
    void end();
    bool active() const { return m_open; }

private:
    QUndoStack* m_stack;
    bool m_open = false;
};

} // namespace ks::ui
