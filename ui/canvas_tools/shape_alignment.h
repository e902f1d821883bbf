#pragma once

#include <QPointF>
#include <QRectF>

#include <cstdint>
#include <utility>
#include <vector>

namespace ks::ui {

/// Align and distribute the selected shapes (Inkscape's Align and Distribute, relative to the
/// selection's bounds). Scene units, y up: Top is the largest y (QRectF::bottom()).
enum class Alignment
{
    Left,
    Centre,  ///< horizontal centres on the selection's
    Right,
    Top,
    Middle,  ///< vertical centres on the selection's
    Bottom,
    DistributeHorizontally, ///< centres evenly spaced between the leftmost and the rightmost
    DistributeVertically,   ///< centres evenly spaced between the lowest and the highest
};

/// How far each shape moves (its bounds `boxes`, in selection order) for `how`; shapes that stay
/// put are left out. Distributing fewer than three shapes moves nothing.
std::vector<std::pair<std::uint32_t, QPointF>> alignmentMoves(const std::vector<std::pair<std::uint32_t, QRectF>>& boxes,
                                                              Alignment how);

} // namespace ks::ui
