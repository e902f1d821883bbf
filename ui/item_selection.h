#pragma once

#include "document/change_event.h"
#include "item_ref.h"

#include <QObject>
#include <optional>

namespace ks::doc {
class Document;
}

namespace ks::ui {

/// The selected item, shared by the canvas, the timeline, the inspector and the outliner (a ui-side
/// session object: the document holds no selection). Cleared when the item is removed or the
/// document replaced.
class ItemSelection : public QObject
{
    Q_OBJECT
public:
    explicit ItemSelection(doc::Document* document, QObject* parent = nullptr);

    std::optional<ItemRef> current() const { return m_current; }
    /// Emits changed() when it differs from the current one.
    void select(std::optional<ItemRef> item);

signals:
    void changed(std::optional<ks::ui::ItemRef> item);

private:
    void onChanged(const doc::ChangeEvent& event);

    std::optional<ItemRef> m_current;
};

} // namespace ks::ui
