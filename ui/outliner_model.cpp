#include "outliner_model.h"

#include "document/commands/item_commands.h"
#include "document/commands/rename_command.h"
#include "document/commands/set_field_command.h"
#include "document/document.h"
#include "document/document_error.h"
#include "document/fields/item_fields.h"

#include <QMimeData>
#include <QUndoStack>

namespace ks::ui {

namespace {

constexpr char kRowMimeType[] = "application/x-keyswarm-outliner-row"; // "<kind> <id>"

// Group rows carry internalId 0; item rows the group's number + 1.
constexpr quintptr kGroupRow = 0;
constexpr int kGroups = static_cast<int>(std::size(kItemKinds));

} // namespace

OutlinerModel::OutlinerModel(doc::Document* document, QObject* parent)
    : QAbstractItemModel(parent), m_document(document)
{
    connect(m_document, &doc::Document::changed, this, &OutlinerModel::onChanged);
    m_ids = sceneIds();
}

OutlinerModel::Ids OutlinerModel::sceneIds() const
{
    Ids ids;
    for (int g = 0; g < kGroups; ++g)
        ids[static_cast<std::size_t>(g)] = itemIds(m_document->scene(), kItemKinds[g]);
    return ids;
}

void OutlinerModel::onChanged(const doc::ChangeEvent&)
{
    Ids now = sceneIds();
    if (now != m_ids) {
        // Items came, went or moved: the rows are rebuilt (the outliner restores its selection).
        beginResetModel();
        m_ids = std::move(now);
        endResetModel();
        return;
    }
    for (int g = 0; g < kGroups; ++g) {
        const QModelIndex group = index(g, 0);
        const int n = rowCount(group);
        emit dataChanged(group, group);
        if (n > 0)
            emit dataChanged(index(0, 0, group), index(n - 1, 0, group));
    }
}

QModelIndex OutlinerModel::index(int row, int column, const QModelIndex& parent) const
{
    if (column != 0 || row < 0)
        return {};
    if (!parent.isValid())
        return row < kGroups ? createIndex(row, 0, kGroupRow) : QModelIndex();
    if (parent.internalId() != kGroupRow)
        return {};
    const auto& ids = m_ids[static_cast<std::size_t>(parent.row())];
    return row < static_cast<int>(ids.size()) ? createIndex(row, 0, static_cast<quintptr>(parent.row() + 1))
                                              : QModelIndex();
}

QModelIndex OutlinerModel::parent(const QModelIndex& child) const
{
    if (!child.isValid() || child.internalId() == kGroupRow)
        return {};
    return createIndex(static_cast<int>(child.internalId() - 1), 0, kGroupRow);
}

int OutlinerModel::rowCount(const QModelIndex& parent) const
{
    if (!parent.isValid())
        return kGroups;
    if (parent.internalId() != kGroupRow)
        return 0;
    return static_cast<int>(m_ids[static_cast<std::size_t>(parent.row())].size());
}

int OutlinerModel::columnCount(const QModelIndex&) const
{
    return 1;
}

std::optional<ItemRef> OutlinerModel::itemAt(const QModelIndex& index) const
{
    if (!index.isValid() || index.internalId() == kGroupRow)
        return std::nullopt;
    const auto group = static_cast<std::size_t>(index.internalId() - 1);
    return ItemRef{kItemKinds[group], m_ids[group][static_cast<std::size_t>(index.row())]};
}

QModelIndex OutlinerModel::groupIndex(doc::ItemKind kind) const
{
    for (int g = 0; g < kGroups; ++g)
        if (kItemKinds[g] == kind)
            return index(g, 0);
    return {};
}

QModelIndex OutlinerModel::indexOf(ItemRef item) const
{
    const QModelIndex group = groupIndex(item.kind);
    if (!group.isValid())
        return {};
    const auto& ids = m_ids[static_cast<std::size_t>(group.row())];
    const auto it = std::find(ids.begin(), ids.end(), item.id);
    return it == ids.end() ? QModelIndex() : index(static_cast<int>(it - ids.begin()), 0, group);
}

QVariant OutlinerModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid())
        return {};
    const doc::Scene& scene = m_document->scene();
    const auto item = itemAt(index);
    if (!item) {
        if (role == Qt::DisplayRole) {
            const doc::ItemKind kind = kItemKinds[index.row()];
            return tr("%1 (%2)").arg(kindPlural(kind)).arg(itemIds(scene, kind).size());
        }
        return {};
    }
    switch (role) {
    case Qt::DisplayRole:
    case Qt::ToolTipRole:
        return displayName(scene, *item);
    case Qt::EditRole:
        return doc::itemName(scene, item->kind, item->id);
    case Qt::CheckStateRole:
        if (const doc::FieldInfo* enabled = enabledField(item->kind)) {
            const auto value = doc::fieldValue(scene, item->kind, item->id, *enabled);
            return static_cast<int>(value && std::get<bool>(*value) ? Qt::Checked : Qt::Unchecked);
        }
        return {};
    default:
        return {};
    }
}

bool OutlinerModel::setData(const QModelIndex& index, const QVariant& value, int role)
{
    const auto item = itemAt(index);
    if (!item)
        return false;
    const doc::FieldInfo* field = nullptr;
    doc::FieldValue typed;
    if (role == Qt::EditRole) {
        field = nameField(item->kind);
        typed = value.toString().trimmed();
    } else if (role == Qt::CheckStateRole) {
        field = enabledField(item->kind);
        typed = value.toInt() == Qt::Checked;
    }
    if (!field)
        return false;
    if (doc::fieldValue(m_document->scene(), item->kind, item->id, *field) == typed)
        return false; // no change, no undo step
    try {
        if (role == Qt::EditRole) // a renamed shape takes the keyframes named after it along
            m_document->undoStack()->push(new doc::RenameItem(m_document, item->kind, item->id, std::get<QString>(typed)));
        else
            m_document->undoStack()->push(new doc::SetField(m_document, item->kind, item->id, *field, typed));
    } catch (const doc::DocumentError& e) {
        emit rejected(doc::describeError(m_document->scene(), e));
        return false;
    }
    return true;
}

Qt::ItemFlags OutlinerModel::flags(const QModelIndex& index) const
{
    const auto item = itemAt(index);
    if (!item)
        return index.isValid() ? Qt::ItemIsEnabled | Qt::ItemIsDropEnabled : Qt::NoItemFlags;
    Qt::ItemFlags f = Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsEditable | Qt::ItemIsDragEnabled;
    if (enabledField(item->kind))
        f |= Qt::ItemIsUserCheckable;
    return f;
}

QStringList OutlinerModel::mimeTypes() const
{
    return {QString::fromLatin1(kRowMimeType)};
}

QMimeData* OutlinerModel::mimeData(const QModelIndexList& indexes) const
{
    const auto item = indexes.size() == 1 ? itemAt(indexes.first()) : std::nullopt;
    if (!item)
        return nullptr;
    auto* data = new QMimeData;
    data->setData(QString::fromLatin1(kRowMimeType),
                  QByteArray::number(static_cast<int>(item->kind)) + ' ' + QByteArray::number(item->id));
    return data;
}

std::optional<std::pair<ItemRef, int>> OutlinerModel::dropTarget(const QMimeData* data, int row,
                                                                 const QModelIndex& parent) const
{
    if (!data || !parent.isValid() || itemAt(parent))
        return std::nullopt; // only between the rows of a group (or onto its heading)
    const QList<QByteArray> fields = data->data(QString::fromLatin1(kRowMimeType)).split(' ');
    if (fields.size() != 2)
        return std::nullopt;
    const ItemRef item{static_cast<doc::ItemKind>(fields[0].toInt()), fields[1].toUInt()};
    const int from = itemIndex(m_document->scene(), item);
    if (from < 0 || kItemKinds[parent.row()] != item.kind)
        return std::nullopt;
    const int count = rowCount(parent);
    const int before = row < 0 ? count : row; // the row it lands in front of
    return std::pair(item, before > from ? before - 1 : before);
}

bool OutlinerModel::canDropMimeData(const QMimeData* data, Qt::DropAction action, int row, int,
                                    const QModelIndex& parent) const
{
    return action == Qt::MoveAction && dropTarget(data, row, parent).has_value();
}

bool OutlinerModel::dropMimeData(const QMimeData* data, Qt::DropAction action, int row, int,
                                 const QModelIndex& parent)
{
    const auto target = action == Qt::MoveAction ? dropTarget(data, row, parent) : std::nullopt;
    if (!target || target->second == itemIndex(m_document->scene(), target->first))
        return false;
    m_document->undoStack()->push(
        new doc::MoveItem(m_document, target->first.kind, target->first.id, target->second));
    return true;
}

} // namespace ks::ui
