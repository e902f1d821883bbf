#pragma once

#include "item_ref.h"

#include <QSet>
#include <QWidget>
#include <optional>

class QAction;
class QTreeView;

namespace ks::doc {
class Document;
}

namespace ks::ui {

class ItemActions;
class ItemSelection;
class OutlinerModel;

/// The outliner dock's widget: every item of the scene in a tree grouped by kind (OutlinerModel).
/// Selecting a row selects the item everywhere (ItemSelection), and an item selected elsewhere is
/// selected here. Rename in place (F2, double-click or the context menu: one undo step), the check
/// box switches forces, keyframes and obstacles on and off, rows are dragged within their group to
/// reorder, and the context menu has the Edit
/// menu's item actions (ItemActions: duplicate, delete, cut / copy / paste, move up / down).
class Outliner : public QWidget
{
    Q_OBJECT
public:
    Outliner(doc::Document* document, ItemSelection* selection, ItemActions* actions,
             QWidget* parent = nullptr);

    QTreeView* view() const { return m_view; }
    OutlinerModel* model() const { return m_model; }
    /// Opens the name editor of the selected item's row.
    void renameSelected();

signals:
    /// An edit was refused; the message says why in words.
    void rejected(const QString& message);

private:
    void showSelection(std::optional<ItemRef> item);
    void restoreAfterReset();
    void showContextMenu(QPoint pos);

    OutlinerModel* m_model;
    ItemSelection* m_selection;
    ItemActions* m_actions;
    QTreeView* m_view;
    QAction* m_rename;
    QSet<int> m_collapsed; // groups (ItemKind values) the user folded
    bool m_syncing = false;
};

} // namespace ks::ui
