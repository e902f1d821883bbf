#include "render/motion_blur.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <thread>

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
                                double frame, const Camera& camera, const CameraAt& cameraAt, int threads)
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

    // The camera of every instant first (cameraAt need not be thread-safe), then the copies,
    // sample by sample, each thread over its own contiguous range of them: every value is a
    // function of (sample, particle) alone, so the bits do not depend on the thread count.
    std::vector<double> seconds(static_cast<std::size_t>(samples));
    std::vector<std::optional<CameraCompensation>> compensate(static_cast<std::size_t>(samples));
    for (int k = 0; k < samples; ++k) {
        const double offset = sampleOffset(k, samples, settings.shutterDegrees);
        seconds[static_cast<std::size_t>(k)] = offset / fps;
        if (camera.view3d && cameraAt) {
            const std::optional<Camera3D> at = cameraAt(frame + offset);
            if (at && *at != *camera.view3d && at->validate().isEmpty())
                compensate[static_cast<std::size_t>(k)].emplace(*at, *camera.view3d, camera.width,
                                                                camera.height);
        }
    }
    const auto copyRange = [&](std::size_t begin, std::size_t end) {
        for (std::size_t o = begin; o < end; ++o) {
            const std::size_t k = o / n;
            const std::size_t i = o - k * n;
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
            const double t = moving ? seconds[k] : 0.0;
            Eigen::Vector3d at(static_cast<double>(p.x[i]) + static_cast<double>(vx) * t,
                               static_cast<double>(p.y[i]) + static_cast<double>(vy) * t,
                               static_cast<double>(z) + static_cast<double>(vz) * t);
            if (compensate[k])
                at = compensate[k]->map(at);
            m_x[o] = static_cast<float>(at.x());
            m_y[o] = static_cast<float>(at.y());
            m_z[o] = static_cast<float>(at.z());
            m_a[o] = clampUnit(p.a[i]) * weight;
        }
    };
    const std::size_t slices = static_cast<std::size_t>(std::clamp(threads, 1, 64));
    if (slices == 1 || total < 65536) {
        copyRange(0, total);
    } else {
        std::vector<std::thread> workers;
        for (std::size_t t = 1; t < slices; ++t)
            workers.emplace_back([&, t] { copyRange(total * t / slices, total * (t + 1) / slices); });
        copyRange(0, total / slices);
        for (std::thread& w : workers)
            w.join();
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
