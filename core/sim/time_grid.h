#pragma once

#include <cstdint>
#include <optional>

namespace ks::sim {

/// The fixed step grid: h = 1 / (fps * substeps). The user speaks in frames, the simulator in
/// integer steps; every conversion between the two goes through here (STYLE §5).
struct TimeGrid
{
    int fps = 30;
    int substeps = 4;

    int stepsPerFrame() const { return substeps; }
    double stepSeconds() const { return 1.0 / (static_cast<double>(fps) * substeps); }

    std::int64_t frameToStep(std::int64_t frame) const { return frame * substeps; }
    double stepToFrame(std::int64_t step) const { return static_cast<double>(step) / substeps; }
    double stepToSeconds(std::int64_t step) const { return static_cast<double>(step) * stepSeconds(); }

    /// The step a time in frames falls on, or nothing when it lies off the grid (e.g. frame 1.3
    /// with 4 substeps) or is not finite.
    std::optional<std::int64_t> stepOfFrame(double frame) const;
};

} // namespace ks::sim
