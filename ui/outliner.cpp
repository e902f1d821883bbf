#include "outliner.h"

#include "item_actions.h"
#include "item_selection.h"
#include "outliner_model.h"

#include <QAction>
#include <QHeaderView>
#include <QMenu>
#include <QTreeView>
#include <QVBoxLayout>

namespace ks::ui {

Outliner::Outliner(doc::Document* document, ItemSelection* selection, ItemActions* actions, QWidget* parent)
    : QWidget(parent), m_model(new OutlinerModel(document, this)), m_selection(selection), m_actions(actions),
      m_view(new QTreeView(this))
{
    m_view->setObjectName(QStringLiteral("outlinerTree"));
    m_view->setModel(m_model);
    m_view->setHeaderHidden(true);
    m_view->setSelectionMode(QAbstractItemView::SingleSelection);
    m_view->setEditTriggers(QAbstractItemView::EditKeyPressed | QAbstractItemView::DoubleClicked);
    m_view->setContextMenuPolicy(Qt::CustomContextMenu);
    m_view->setDragEnabled(true);
    m_view->setAcceptDrops(true);
    m_view->setDropIndicatorShown(true);
    m_view->setDragDropMode(QAbstractItemView::DragDrop); // the model accepts only its own rows
    m_view->setDefaultDropAction(Qt::MoveAction);
    m_view->expandAll();
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_view);

    m_view->addAction(m_actions->moveUpAction()); // their shortcuts work in the tree
    m_view->addAction(m_actions->moveDownAction());

    m_rename = new QAction(tr("&Rename"), this);
    m_rename->setObjectName(QStringLiteral("actionRename"));
    connect(m_rename, &QAction::triggered, this, &Outliner::renameSelected);

    connect(m_model, &OutlinerModel::rejected, this, &Outliner::rejected);
    connect(m_model, &QAbstractItemModel::modelReset, this, &Outliner::restoreAfterReset);
    connect(m_view->selectionModel(), &QItemSelectionModel::selectionChanged, this, [this] {
        if (m_syncing)
            return;
        const QModelIndexList rows = m_view->selectionModel()->selectedIndexes();
        if (!rows.isEmpty())
            m_selection->select(m_model->itemAt(rows.first()));
    });
    connect(m_selection, &ItemSelection::changed, this, &Outliner::showSelection);
    connect(m_view, &QTreeView::collapsed, this, [this](const QModelIndex& group) {
        if (!m_model->itemAt(group))
            m_collapsed.insert(static_cast<int>(kItemKinds[group.row()]));
    });
    connect(m_view, &QTreeView::expanded, this, [this](const QModelIndex& group) {
        if (!m_model->itemAt(group))
            m_collapsed.remove(static_cast<int>(kItemKinds[group.row()]));
    });
    connect(m_view, &QWidget::customContextMenuRequested, this, &Outliner::showContextMenu);
    showSelection(m_selection->current());
}

void Outliner::renameSelected()
{
    if (const auto item = m_selection->current()) {
        const QModelIndex index = m_model->indexOf(*item);
        if (index.isValid())
            m_view->edit(index);
    }
}

void Outliner::showSelection(std::optional<ItemRef> item)
{
    m_syncing = true;
    const QModelIndex index = item ? m_model->indexOf(*item) : QModelIndex();
    if (index.isValid()) {
        m_view->selectionModel()->setCurrentIndex(index, QItemSelectionModel::ClearAndSelect);
        m_view->scrollTo(index);
    } else {
        m_view->selectionModel()->clearSelection();
    }
    m_syncing = false;
}

void Outliner::restoreAfterReset()
{
    // A reset forgets the view's state: fold what the user folded, select what is selected.
    for (int g = 0; g < m_model->rowCount(); ++g)
        m_view->setExpanded(m_model->index(g, 0), !m_collapsed.contains(static_cast<int>(kItemKinds[g])));
    showSelection(m_selection->current());
}

void Outliner::showContextMenu(QPoint pos)
{
    if (const auto item = m_model->itemAt(m_view->indexAt(pos)))
        m_selection->select(item);
    QMenu menu(this);
    menu.setObjectName(QStringLiteral("outlinerMenu"));
    m_rename->setEnabled(m_selection->current().has_value());
    menu.addAction(m_rename);
    menu.addAction(m_actions->duplicateAction());
    menu.addAction(m_actions->deleteAction());
    menu.addSeparator();
    menu.addAction(m_actions->cutAction());
    menu.addAction(m_actions->copyAction());
    menu.addAction(m_actions->pasteAction());
    menu.addSeparator();
    menu.addAction(m_actions->moveUpAction());
    menu.addAction(m_actions->moveDownAction());
    menu.exec(m_view->viewport()->mapToGlobal(pos));
}

} // namespace ks::ui
