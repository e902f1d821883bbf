#include "sim/time_grid.h"

#include <cmath>

namespace ks::sim {

std::optional<std::int64_t> TimeGrid::stepOfFrame(double frame) const
{
    if (!std::isfinite(frame) || std::abs(frame) > 1e12)
        return std::nullopt;
    const double steps = frame * substeps;
    const double rounded = std::round(steps);
    if (std::abs(steps - rounded) > 1e-6)
        return std::nullopt;
    return static_cast<std::int64_t>(rounded);
}

} // namespace ks::sim
