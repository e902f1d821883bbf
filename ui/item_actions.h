#pragma once

#include "document/document.h"
#include "item_ref.h"

#include <QObject>
#include <optional>

class QAction;
class QWidget;

namespace ks::ui {

class ItemSelection;

/// The Edit menu's item actions on the selected item, each one undo step: Cut (Ctrl+X), Copy
/// (Ctrl+C), Paste (Ctrl+V), Duplicate (Ctrl+D), Delete (Del), Move Up / Move Down in its list
/// (Alt+Up / Alt+Down where they are added: the outliner). The clipboard holds the item as the document's own
/// JSON of it (doc::writeItemJson) under kMimeType; a paste gets a new id, keeps its references to shapes and
/// sources when the document has them, and is refused with the reason when it does not.
class ItemActions : public QObject
{
    Q_OBJECT
public:
    static constexpr const char* kMimeType = "application/x-keyswarm-item";

    /// The actions are children of `owner` (window-wide shortcuts once added to it).
    ItemActions(doc::Document* document, ItemSelection* selection, QWidget* owner);

    QAction* cutAction() const { return m_cut; }
    QAction* copyAction() const { return m_copy; }
    QAction* pasteAction() const { return m_paste; }
    QAction* duplicateAction() const { return m_duplicate; }
    QAction* deleteAction() const { return m_delete; }
    QAction* moveUpAction() const { return m_moveUp; }
    QAction* moveDownAction() const { return m_moveDown; }
    /// The ones whose shortcuts work window-wide (not Move Up / Move Down).
    QList<QAction*> windowActions() const;

    bool copy();
    bool cut();
    /// The new item's id, or nothing (with rejected()) when the clipboard holds no item or the
    /// document refuses it.
    std::optional<std::uint32_t> paste();
    std::optional<std::uint32_t> duplicate();
    bool remove();
    /// Moves the selected item `delta` places within its list.
    bool move(int delta);

signals:
    /// An action was refused; the message says why in words.
    void rejected(const QString& message);

private:
    /// Adds `item` (given a new id) after `after` when that is of its kind, else at the end; selects it.
    std::optional<std::uint32_t> insertCopy(doc::Item item, std::optional<ItemRef> after,
                                            const QString& text);
    void updateEnabled();

    doc::Document* m_document;
    ItemSelection* m_selection;
    QAction* m_cut;
    QAction* m_copy;
    QAction* m_paste;
    QAction* m_duplicate;
    QAction* m_delete;
    QAction* m_moveUp;
    QAction* m_moveDown;
};

} // namespace ks::ui
