#pragma once

#include <QObject>

namespace ks::ui {

/// Ctrl+Z (and the redo keys) typed into an inspector field undoes the document, not the field's
/// text: the field is committed first (its typed value becomes an undo step), then the window's
/// Undo runs, so one keystroke takes back what was just typed — as in Blender and After Effects.
/// Without it the line edit inside the spin box took the key for its own text undo and the
/// document's step stayed. Fields outside `scope` (dialogs, the timeline's frame box) keep their
/// own undo.
class UndoKeyGuard : public QObject
{
    Q_OBJECT
public:
    /// Watches the fields inside `scope` (and the ones created there later).
    static void install(QWidget* scope);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    explicit UndoKeyGuard(QWidget* scope);
    QWidget* m_scope;
};

} // namespace ks::ui
