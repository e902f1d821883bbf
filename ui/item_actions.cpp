#include "item_actions.h"

#include "document/commands/item_commands.h"
#include "document/document.h"
#include "document/document_error.h"
#include "document/fields/item_fields.h"
#include "document/item_json.h"
#include "item_selection.h"

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QMimeData>
#include <QUndoStack>
#include <QWidget>

namespace ks::ui {

namespace {

void setId(doc::Item& item, std::uint32_t id)
{
    std::visit(
        [id](auto& x) {
            using T = std::decay_t<decltype(x)>;
            if constexpr (std::is_same_v<T, doc::Shape> || std::is_same_v<T, doc::Keyframe>)
                x.id = id;
            else
                x.def.id = id;
        },
        item);
}

QString nameOf(const doc::Item& item)
{
    return std::visit(
        [](const auto& x) {
            using T = std::decay_t<decltype(x)>;
            if constexpr (std::is_same_v<T, doc::Shape> || std::is_same_v<T, doc::Keyframe>)
                return QString::fromStdString(x.name);
            else
                return QString::fromStdString(x.def.name);
        },
        item);
}

template <typename T> void insertAt(std::vector<T>& list, const T& x, int index)
{
    list.insert(list.begin() + std::clamp<std::ptrdiff_t>(index, 0, static_cast<std::ptrdiff_t>(list.size())),
                x);
}

/// The scene with `item` inserted at `index` of its list: what the document would hold after the add.
doc::Scene withItem(doc::Scene scene, const doc::Item& item, int index)
{
    std::visit(
        [&](const auto& x) {
            using T = std::decay_t<decltype(x)>;
            if constexpr (std::is_same_v<T, doc::Source>)
                insertAt(scene.sources, x, index);
            else if constexpr (std::is_same_v<T, doc::Force>)
                insertAt(scene.forces, x, index);
            else if constexpr (std::is_same_v<T, doc::Shape>)
                insertAt(scene.shapes, x, index);
            else if constexpr (std::is_same_v<T, doc::Keyframe>)
                insertAt(scene.keyframes, x, index);
            else
                insertAt(scene.obstacles, x, index);
        },
        item);
    return scene;
}

} // namespace

ItemActions::ItemActions(doc::Document* document, ItemSelection* selection, QWidget* owner)
    : QObject(owner), m_document(document), m_selection(selection)
{
    const auto make = [owner](const char* name, const QString& text, const QList<QKeySequence>& keys) {
        auto* a = new QAction(text, owner);
        a->setObjectName(QString::fromLatin1(name));
        a->setShortcuts(keys);
        return a;
    };
    m_cut = make("actionCut", tr("Cu&t"), QKeySequence::keyBindings(QKeySequence::Cut));
    m_copy = make("actionCopy", tr("&Copy"), QKeySequence::keyBindings(QKeySequence::Copy));
    m_paste = make("actionPaste", tr("&Paste"), QKeySequence::keyBindings(QKeySequence::Paste));
    m_duplicate = make("actionDuplicate", tr("D&uplicate"), {QKeySequence(Qt::CTRL | Qt::Key_D)});
    m_delete = make("actionDelete", tr("&Delete"), {QKeySequence(Qt::Key_Delete)});
    m_moveUp = make("actionMoveUp", tr("Move &Up"), {QKeySequence(Qt::ALT | Qt::Key_Up)});
    m_moveDown = make("actionMoveDown", tr("Move Do&wn"), {QKeySequence(Qt::ALT | Qt::Key_Down)});
    // Only where they are added (the outliner): elsewhere Alt+Down opens a combo box.
    m_moveUp->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    m_moveDown->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    connect(m_cut, &QAction::triggered, this, &ItemActions::cut);
    connect(m_copy, &QAction::triggered, this, &ItemActions::copy);
    connect(m_paste, &QAction::triggered, this, &ItemActions::paste);
    connect(m_duplicate, &QAction::triggered, this, &ItemActions::duplicate);
    connect(m_delete, &QAction::triggered, this, &ItemActions::remove);
    connect(m_moveUp, &QAction::triggered, this, [this] { move(-1); });
    connect(m_moveDown, &QAction::triggered, this, [this] { move(1); });
    connect(m_selection, &ItemSelection::changed, this, &ItemActions::updateEnabled);
    connect(m_document, &doc::Document::changed, this, &ItemActions::updateEnabled);
    connect(QApplication::clipboard(), &QClipboard::dataChanged, this, &ItemActions::updateEnabled);
    updateEnabled();
}

QList<QAction*> ItemActions::windowActions() const
{
    return {m_cut, m_copy, m_paste, m_duplicate, m_delete};
}

void ItemActions::updateEnabled()
{
    const auto sel = m_selection->current();
    const int index = sel ? itemIndex(m_document->scene(), *sel) : -1;
    const bool has = index >= 0;
    for (QAction* a : {m_cut, m_copy, m_duplicate, m_delete})
        a->setEnabled(has);
    m_moveUp->setEnabled(has && index > 0);
    m_moveDown->setEnabled(has &&
                           index + 1 < static_cast<int>(itemIds(m_document->scene(), sel->kind).size()));
    const QMimeData* mime = QApplication::clipboard()->mimeData();
    m_paste->setEnabled(mime && mime->hasFormat(QString::fromLatin1(kMimeType)));
}

bool ItemActions::copy()
{
    const auto sel = m_selection->current();
    if (!sel || itemIndex(m_document->scene(), *sel) < 0)
        return false;
    auto* mime = new QMimeData;
    mime->setData(QString::fromLatin1(kMimeType), doc::writeItemJson(m_document->item(sel->kind, sel->id)));
    QApplication::clipboard()->setMimeData(mime);
    return true;
}

bool ItemActions::cut()
{
    const auto sel = m_selection->current();
    if (!sel)
        return false;
    // Checked before the clipboard changes: a shape still in use is neither cut nor copied.
    doc::RemoveItem* remove = nullptr;
    try {
        remove = new doc::RemoveItem(m_document, sel->kind, sel->id);
    } catch (const doc::DocumentError& e) {
        emit rejected(
            tr("Cannot cut %1: %2").arg(displayName(m_document->scene(), *sel), QString::fromUtf8(e.what())));
        return false;
    }
    copy();
    remove->setText(tr("Cut %1").arg(displayName(m_document->scene(), *sel)));
    m_document->undoStack()->push(remove);
    return true;
}

std::optional<std::uint32_t> ItemActions::paste()
{
    const QMimeData* mime = QApplication::clipboard()->mimeData();
    if (!mime || !mime->hasFormat(QString::fromLatin1(kMimeType))) {
        emit rejected(tr("The clipboard holds no item to paste."));
        return std::nullopt;
    }
    try {
        doc::Item item =
            doc::readItemJson(mime->data(QString::fromLatin1(kMimeType)), m_document->scene().settings);
        const doc::ItemKind kind = doc::kindOf(item);
        const doc::Scene& scene = m_document->scene();
        // A second paste of "form Hi" is "form Hi 2": every item keeps a name of its own.
        doc::setField(item, *nameField(kind), copyName(scene, kind, nameOf(item)));
        return insertCopy(std::move(item), m_selection->current(), tr("Paste %1"));
    } catch (const doc::DocumentError& e) {
        emit rejected(tr("Cannot paste: %1").arg(QString::fromUtf8(e.what())));
        return std::nullopt;
    }
}

std::optional<std::uint32_t> ItemActions::duplicate()
{
    const auto sel = m_selection->current();
    if (!sel || itemIndex(m_document->scene(), *sel) < 0)
        return std::nullopt;
    doc::Item item = m_document->item(sel->kind, sel->id);
    doc::setField(item, *nameField(sel->kind),
                  copyName(m_document->scene(), sel->kind, doc::itemName(m_document->scene(), sel->kind, sel->id)));
    return insertCopy(std::move(item), sel, tr("Duplicate %1"));
}

std::optional<std::uint32_t> ItemActions::insertCopy(doc::Item item, std::optional<ItemRef> after,
                                                     const QString& text)
{
    const doc::Scene& scene = m_document->scene();
    const std::uint32_t id = scene.nextId();
    setId(item, id);
    const doc::ItemKind kind = doc::kindOf(item);
    const int index = after && after->kind == kind && itemIndex(scene, *after) >= 0
                          ? itemIndex(scene, *after) + 1
                          : static_cast<int>(itemIds(scene, kind).size());
    // The references it carries (a shape to emit from, a source to select) must name items of
    // this document: checked on the scene it would make, before anything is pushed.
    const doc::Scene probe = withItem(scene, item, index);
    try {
        doc::checkEdit(probe, kind, id);
    } catch (const doc::DocumentError& e) {
        emit rejected(tr("Cannot add it here: %1").arg(doc::describeError(probe, e)));
        return std::nullopt;
    }
    const QString name = displayName(probe, ItemRef{kind, id});
    m_document->undoStack()->push(new doc::AddItem(m_document, std::move(item), text.arg(name), index));
    m_selection->select(ItemRef{kind, id});
    return id;
}

bool ItemActions::remove()
{
    const auto sel = m_selection->current();
    if (!sel)
        return false;
    try {
        auto* command = new doc::RemoveItem(m_document, sel->kind, sel->id);
        command->setText(tr("Delete %1").arg(displayName(m_document->scene(), *sel)));
        m_document->undoStack()->push(command);
    } catch (const doc::DocumentError& e) {
        emit rejected(tr("Cannot delete %1: %2")
                          .arg(displayName(m_document->scene(), *sel), QString::fromUtf8(e.what())));
        return false;
    }
    return true;
}

bool ItemActions::move(int delta)
{
    const auto sel = m_selection->current();
    if (!sel)
        return false;
    const int index = itemIndex(m_document->scene(), *sel);
    const int to = index + delta;
    if (index < 0 || to < 0 || to >= static_cast<int>(itemIds(m_document->scene(), sel->kind).size()))
        return false;
    m_document->undoStack()->push(new doc::MoveItem(m_document, sel->kind, sel->id, to));
    return true;
}

} // namespace ks::ui
