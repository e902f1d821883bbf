#pragma once

#include <cstdint>
#include <optional>
#include <vector>

namespace ks::ui {

/// The shapes picked on the canvas, in the order they were picked: the first is the primary one
/// (its handles, the inspector, the minuend of a difference). Plain data; the canvas draws it.
class ShapeSelection
{
public:
    const std::vector<std::uint32_t>& ids() const { return m_ids; }
    std::optional<std::uint32_t> primary() const;
    bool contains(std::uint32_t id) const;
    std::size_t size() const { return m_ids.size(); }
    bool empty() const { return m_ids.empty(); }
    bool several() const { return m_ids.size() > 1; }

    /// Only `id` (nothing: empty).
    void set(std::optional<std::uint32_t> id);
    /// These, in this order, each once.
    void set(const std::vector<std::uint32_t>& ids);
    /// Appended when new.
    void add(std::uint32_t id);
    /// Shift+click: added when new, removed when already picked. Returns whether it is picked now.
    bool toggle(std::uint32_t id);
    void remove(std::uint32_t id);

    friend bool operator==(const ShapeSelection&, const ShapeSelection&) = default;

private:
    std::vector<std::uint32_t> m_ids;
};

} // namespace ks::ui
