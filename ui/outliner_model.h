#pragma once

#include "document/change_event.h"
#include "item_ref.h"

#include <QAbstractItemModel>
#include <array>
#include <optional>
#include <vector>

namespace ks::doc {
class Document;
}

namespace ks::ui {

/// The scene as a two-level tree: a group row per kind ("Sources (2)", ..., kItemKinds' order) with
/// a row per item in list order, shown by name (kind and id when unnamed). Names are editable (one
/// doc::SetField each), items with an `enabled` field have a check box. Follows every document
/// change: a change that keeps the same items in the same order only updates the rows (an open
/// editor and the view's selection stay), any other resets the model. Rows are dragged within their
/// group to reorder (dropped on the group heading: to its end).
class OutlinerModel : public QAbstractItemModel
{
    Q_OBJECT
public:
    explicit OutlinerModel(doc::Document* document, QObject* parent = nullptr);

    QModelIndex index(int row, int column, const QModelIndex& parent = {}) const override;
    QModelIndex parent(const QModelIndex& child) const override;
    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role) override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    // Drag and drop reorders an item within its group (one doc::MoveItem).
    QStringList mimeTypes() const override;
    QMimeData* mimeData(const QModelIndexList& indexes) const override;
    bool canDropMimeData(const QMimeData* data, Qt::DropAction action, int row, int column,
                         const QModelIndex& parent) const override;
    bool dropMimeData(const QMimeData* data, Qt::DropAction action, int row, int column,
                      const QModelIndex& parent) override;
    Qt::DropActions supportedDropActions() const override { return Qt::MoveAction; }
    Qt::DropActions supportedDragActions() const override { return Qt::MoveAction; }

    /// The item a row shows (nothing for a group row), and the row of an item.
    std::optional<ItemRef> itemAt(const QModelIndex& index) const;
    QModelIndex indexOf(ItemRef item) const;
    QModelIndex groupIndex(doc::ItemKind kind) const;

signals:
    /// An edit was refused; the message says why in words.
    void rejected(const QString& message);

private:
    /// The dragged item of `data` and the list index a drop at (row, parent) moves it to.
    std::optional<std::pair<ItemRef, int>> dropTarget(const QMimeData* data, int row,
                                                      const QModelIndex& parent) const;
    using Ids = std::array<std::vector<std::uint32_t>, std::size(kItemKinds)>;
    Ids sceneIds() const;
    void onChanged(const doc::ChangeEvent& event);

    doc::Document* m_document;
    Ids m_ids; // the rows: each group's item ids in list order
};

} // namespace ks::ui
