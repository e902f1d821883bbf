#include "undo_key_guard.h"

#include <QAbstractSpinBox>
#include <QApplication>
#include <QKeyEvent>
#include <QLineEdit>

namespace ks::ui {

namespace {

bool isUndoOrRedo(const QKeyEvent* key)
{
    const QKeySequence pressed(key->keyCombination());
    for (const QKeySequence::StandardKey which : {QKeySequence::Undo, QKeySequence::Redo})
        for (const QKeySequence& s : QKeySequence::keyBindings(which))
            if (s.matches(pressed) == QKeySequence::ExactMatch)
                return true;
    return QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z).matches(pressed) == QKeySequence::ExactMatch ||
           QKeySequence(Qt::CTRL | Qt::Key_Y).matches(pressed) == QKeySequence::ExactMatch;
}

} // namespace

UndoKeyGuard::UndoKeyGuard(QWidget* scope) : QObject(scope), m_scope(scope) {}

void UndoKeyGuard::install(QWidget* scope)
{
    qApp->installEventFilter(new UndoKeyGuard(scope));
}

bool UndoKeyGuard::eventFilter(QObject* watched, QEvent* event)
{
    if (event->type() != QEvent::ShortcutOverride)
        return false;
    auto* widget = qobject_cast<QWidget*>(watched);
    if (!widget || !m_scope->isAncestorOf(widget) || !isUndoOrRedo(static_cast<QKeyEvent*>(event)))
        return false;
    // Commit what was typed: a spin box (it takes the key itself and hands it to its line edit)
    // reads its text into its value (valueChanged -> the field's edit); a plain field finishes its
    // edit as Enter would.
    auto* spin = qobject_cast<QAbstractSpinBox*>(widget);
    if (!spin)
        spin = qobject_cast<QAbstractSpinBox*>(widget->parentWidget());
    auto* line = qobject_cast<QLineEdit*>(widget);
    if (spin)
        spin->interpretText();
    else if (line && line->isModified())
        emit line->editingFinished();
    else if (!line)
        return false;
    // Not accepted: the key goes on to the window's Undo / Redo shortcut.
    event->ignore();
    return true;
}

} // namespace ks::ui
