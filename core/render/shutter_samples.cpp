#include "render/shutter_samples.h"

#include <cmath>

namespace ks::render {

ShutterSamples::ShutterSamples(std::vector<double> seconds)
    : m_seconds(std::move(seconds)), m_cameraMap(m_seconds.size())
{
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
