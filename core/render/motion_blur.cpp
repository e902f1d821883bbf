#include "render/motion_blur.h"

#include <Eigen/Geometry>
#include <cmath>

namespace ks::render {

namespace {

float clampUnit(float v)
{
    return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
}

bool finiteParticle(const ParticleView& p, std::size_t i)
{
    const float z = p.z ? p.z[i] : 0.0f;
    return std::isfinite(p.x[i]) && std::isfinite(p.y[i]) && std::isfinite(z) && std::isfinite(p.size[i]) &&
           std::isfinite(p.r[i]) && std::isfinite(p.g[i]) && std::isfinite(p.b[i]) && std::isfinite(p.a[i]);
}

/// Moves scene points seen by camera `from` to where camera `to` sees them at the same pixel and
/// depth (the scale of a changed field of view or orthographic height included).
struct CameraCompensation
{
    CameraCompensation(const Camera3D& from, const Camera3D& to, int width, int height)
        : a(from, width, height), b(to, width, height)
    {
        lateral = a.perspective ? b.focalPx / a.focalPx : b.pixelsPerUnit / a.pixelsPerUnit;
    }
    Eigen::Vector3d map(const Eigen::Vector3d& p) const
    {
        const Eigen::Vector3d d = p - a.eye;
        const double vx = d.dot(a.right) / lateral;
        const double vy = d.dot(a.up) / lateral;
        const double vz = d.dot(a.forward);
        return b.eye + b.right * vx + b.up * vy + b.forward * vz;
    }
    Projector a, b;
    double lateral = 1.0;
};

} // namespace

double MotionBlur::sampleOffset(int k, int n, double shutterDegrees)
{
    const double open = shutterDegrees / 360.0; // frames
    return (static_cast<double>(k) / static_cast<double>(n - 1) - 0.5) * open;
}

ParticleView MotionBlur::expand(const ParticleView& p, const MotionBlurSettings& settings, double fps,
                                double frame, const Camera& camera, const CameraAt& cameraAt)
{
    if (!settings.enabled() || p.count == 0 || !(fps > 0.0))
        return p;
    const std::size_t n = p.count;
    const int samples = settings.samples;
    const std::size_t total = n * static_cast<std::size_t>(samples);
    for (auto* v : {&m_x, &m_y, &m_z, &m_r, &m_g, &m_b, &m_a, &m_size, &m_vx, &m_vy, &m_vz})
        v->resize(total);
    m_id.resize(total);
    const float weight = 1.0f / static_cast<float>(samples);

    for (int k = 0; k < samples; ++k) {
        const double offset = sampleOffset(k, samples, settings.shutterDegrees);
        const double seconds = offset / fps;
        std::optional<CameraCompensation> compensate;
        if (camera.view3d && cameraAt) {
            const std::optional<Camera3D> at = cameraAt(frame + offset);
            if (at && *at != *camera.view3d && at->validate().isEmpty())
                compensate.emplace(*at, *camera.view3d, camera.width, camera.height);
        }
        const std::size_t base = static_cast<std::size_t>(k) * n;
        for (std::size_t i = 0; i < n; ++i) {
            const std::size_t o = base + i;
            const float z = p.z ? p.z[i] : 0.0f;
            const float vx = p.vx ? p.vx[i] : 0.0f;
            const float vy = p.vy ? p.vy[i] : 0.0f;
            const float vz = p.vz ? p.vz[i] : 0.0f;
            m_r[o] = p.r[i];
            m_g[o] = p.g[i];
            m_b[o] = p.b[i];
            m_size[o] = p.size[i];
            m_vx[o] = vx;
            m_vy[o] = vy;
            m_vz[o] = vz;
            m_id[o] = p.idAt(i);
            if (!finiteParticle(p, i)) {
                // Drawn (and counted as skipped) once, not once per sample.
                m_x[o] = k == 0 ? p.x[i] : 0.0f;
                m_y[o] = k == 0 ? p.y[i] : 0.0f;
                m_z[o] = k == 0 ? z : 0.0f;
                m_a[o] = k == 0 ? p.a[i] : 0.0f;
                if (k > 0)
                    m_r[o] = m_g[o] = m_b[o] = m_size[o] = 0.0f;
                continue;
            }
            // A non-finite velocity blurs nothing: the particle stays where the frame has it.
            const bool moving = std::isfinite(vx) && std::isfinite(vy) && std::isfinite(vz);
            Eigen::Vector3d at(p.x[i], p.y[i], z);
            if (moving)
                at += Eigen::Vector3d(vx, vy, vz) * seconds;
            if (compensate)
                at = compensate->map(at);
            m_x[o] = static_cast<float>(at.x());
            m_y[o] = static_cast<float>(at.y());
            m_z[o] = static_cast<float>(at.z());
            m_a[o] = clampUnit(p.a[i]) * weight;
        }
    }
    ParticleView out;
    out.x = m_x.data();
    out.y = m_y.data();
    out.z = m_z.data();
    out.r = m_r.data();
    out.g = m_g.data();
    out.b = m_b.data();
    out.a = m_a.data();
    out.size = m_size.data();
    out.id = m_id.data();
    out.vx = m_vx.data();
    out.vy = m_vy.data();
    out.vz = m_vz.data();
    out.count = total;
    return out;
}

} // namespace ks::render
