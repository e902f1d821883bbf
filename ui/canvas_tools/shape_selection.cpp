#include "canvas_tools/shape_selection.h"

#include <algorithm>

namespace ks::ui {

std::optional<std::uint32_t> ShapeSelection::primary() const
{
    return m_ids.empty() ? std::nullopt : std::optional(m_ids.front());
}

bool ShapeSelection::contains(std::uint32_t id) const
{
    return std::find(m_ids.begin(), m_ids.end(), id) != m_ids.end();
}

void ShapeSelection::set(std::optional<std::uint32_t> id)
{
    m_ids.clear();
    if (id)
        m_ids.push_back(*id);
}

void ShapeSelection::set(const std::vector<std::uint32_t>& ids)
{
    m_ids.clear();
    for (std::uint32_t id : ids)
        add(id);
}

void ShapeSelection::add(std::uint32_t id)
{
    if (!contains(id))
        m_ids.push_back(id);
}

bool ShapeSelection::toggle(std::uint32_t id)
{
    if (contains(id)) {
        remove(id);
        return false;
    }
    m_ids.push_back(id);
    return true;
}

void ShapeSelection::remove(std::uint32_t id)
{
    std::erase(m_ids, id);
}

} // namespace ks::ui
