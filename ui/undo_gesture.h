#pragma once

#include <QString>

class QUndoCommand;
class QUndoStack;

namespace ks::ui {

/// One mouse drag = one undo step. A gesture puts the commands of one drag into a macro: commands
/// made with the gesture's id() merge into one child inside it (QUndoCommand::mergeWith), and a
/// finished macro never merges with what follows, so the next drag is a step of its own.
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
    /// A number for the open gesture (a new one per gesture): commands made with it merge with
    /// each other (doc::SetField's and doc::ReplaceItem's `gesture`).
    int id() const { return m_id; }

private:
    QUndoStack* m_stack;
    bool m_open = false;
    int m_id = 1;
};

} // namespace ks::ui
