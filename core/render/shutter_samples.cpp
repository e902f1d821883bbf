#include "render/shutter_samples.h"

#include <algorithm>
#include <cmath>

namespace ks::render {

ShutterSamples::ShutterSamples(std::vector<double> seconds)
    : m_seconds(std::move(seconds)), m_cameraMap(m_seconds.size())
{
    const int n = count();
    m_maxPieces = n < 2 ? 1 : std::max(1, (kMaxInstants - 1) / (n - 1));
}

double ShutterSamples::budgetScale(std::size_t particles, std::uint64_t extraPieces) const
{
    const int n = count();
    if (n < 2 || extraPieces == 0)
        return 1.0;
    const std::uint64_t segments = static_cast<std::uint64_t>(n - 1);
    const std::uint64_t base = static_cast<std::uint64_t>(particles) * static_cast<std::uint64_t>(n);
    if (base + extraPieces * segments <= kInstantBudget)
        return 1.0;
    const std::uint64_t spare = base < kInstantBudget ? (kInstantBudget - base) / segments : 0;
    return static_cast<double>(spare) / static_cast<double>(extraPieces);
}

int ShutterSamples::scaledPieces(int pieces, double scale)
{
    if (!(scale < 1.0) || pieces <= 1)
        return pieces;
    return 1 + static_cast<int>(std::floor(static_cast<double>(pieces - 1) * scale));
}

int ShutterSamples::piecesFor(double stepPx, double radiusPx) const
{
    // Half the footprint's radius (the disc's, radius + half a pixel of anti-aliasing) apart: the
    // sum of the drawn sprites is then flat along the streak to within a few percent.
    const double spacing = 0.5 * (std::max(radiusPx, 0.0) + 0.5);
    const double pieces = std::ceil(stepPx / spacing);
    if (!(pieces > 1.0)) // still, slow, or not a number
        return 1;
    return pieces < static_cast<double>(m_maxPieces) ? static_cast<int>(pieces) : m_maxPieces;
}

Eigen::Vector3d ShutterSamples::positionAt(const ParticleView& p, std::size_t i, int k) const
{
    const float z = p.z ? p.z[i] : 0.0f;
    const float vx = p.vx ? p.vx[i] : 0.0f;
    const float vy = p.vy ? p.vy[i] : 0.0f;
    const float vz = p.vz ? p.vz[i] : 0.0f;
    const bool moving = std::isfinite(vx) && std::isfinite(vy) && std::isfinite(vz);
    const double t = moving ? m_seconds[static_cast<std::size_t>(k)] : 0.0;
    Eigen::Vector3d at(static_cast<double>(p.x[i]) + static_cast<double>(vx) * t,
                       static_cast<double>(p.y[i]) + static_cast<double>(vy) * t,
                       static_cast<double>(z) + static_cast<double>(vz) * t);
    if (const std::optional<Eigen::Affine3d>& map = m_cameraMap[static_cast<std::size_t>(k)])
        at = *map * at;
    return at;
}

} // namespace ks::render
