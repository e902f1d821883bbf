#include "render/shutter_samples.h"

#include <algorithm>
#include <cmath>

namespace ks::render {

ShutterSamples::ShutterSamples(std::vector<double> seconds)
    : m_seconds(std::move(seconds)), m_cameraMap(m_seconds.size())
{
    setParticleCount(1);
}

void ShutterSamples::setParticleCount(std::size_t particles)
{
    const int n = count();
    if (n < 2) {
        m_maxPieces = 1;
        return;
    }
    const std::size_t share = kInstantBudget / std::max<std::size_t>(particles, 1);
    const int cap = static_cast<int>(std::min<std::size_t>(share, static_cast<std::size_t>(kMaxInstants)));
    m_maxPieces = std::max(1, (cap - 1) / (n - 1));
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
