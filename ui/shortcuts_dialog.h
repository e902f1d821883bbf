#pragma once

#include <QDialog>

class QMainWindow;
class QTreeWidget;

namespace ks::ui {

/// Help > Keyboard Shortcuts: every action of the window that has a shortcut, made from the
/// QActions themselves when the dialog opens (nothing is listed by hand, so the list cannot drift
/// from the keys that work): grouped by the menu that holds the action ("Edit", "Add › Force"),
/// then the ones no menu holds (the outliner's, the viewport's) under "Elsewhere". A column per
/// action: what it does, its shortcuts as the platform writes them.
class ShortcutsDialog : public QDialog
{
    Q_OBJECT
public:
    explicit ShortcutsDialog(QMainWindow* window);

    QTreeWidget* tree() const { return m_tree; }

private:
    QTreeWidget* m_tree;
};

} // namespace ks::ui
