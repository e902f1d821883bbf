#include "item_selection.h"

#include "document/document.h"

namespace ks::ui {

ItemSelection::ItemSelection(doc::Document* document, QObject* parent) : QObject(parent)
{
    connect(document, &doc::Document::changed, this, &ItemSelection::onChanged);
}

void ItemSelection::select(std::optional<ItemRef> item)
{
    if (item == m_current)
        return;
    m_current = item;
    emit changed(m_current);
}

void ItemSelection::onChanged(const doc::ChangeEvent& event)
{
    const bool gone = event.action == doc::ChangeAction::Removed && m_current &&
                      m_current->kind == event.kind && m_current->id == event.id;
    if (gone || event.action == doc::ChangeAction::Reset)
        select(std::nullopt);
}

} // namespace ks::ui
