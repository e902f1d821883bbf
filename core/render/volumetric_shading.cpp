#include "render/volumetric_shading.h"

#include <algorithm>
#include <cmath>
#include <thread>

namespace ks::render {

namespace {

float clampUnit(float v)
{
    return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
}

/// Henyey-Greenstein over its isotropic value: (1 - g^2) / (1 + g^2 - 2 g cos)^(3/2).
float phase(float g, float cosTheta)
{
    if (g == 0.0f)
        return 1.0f;
    const float denom = 1.0f + g * g - 2.0f * g * cosTheta;
    return (1.0f - g * g) / (denom * std::sqrt(denom));
}

} // namespace

bool VolumetricShader::shade(const ParticleView& p, const Camera& camera, const RenderSettings& s,
                             int threads, const RenderStop& stop)
{
    const std::size_t n = p.count;
    const std::size_t lights = s.lights.size();
    m_transmittance.resize(lights);
    for (std::size_t l = 0; l < lights; ++l)
        if (!m_attenuation.compute(p, s.lights[l], s.sizeMultiplier, s.absorption, s.attenuationMapSize,
                                   threads, m_transmittance[l], stop))
            return false;
    if (stop.requested())
        return false;
    m_radiance.resize(n * 3);

    // The way from a particle to the camera: fixed for the flat camera (it looks down -z) and an
    // orthographic one, from the particle to the eye for a perspective one.
    std::optional<Projector> projector;
    if (camera.view3d)
        projector.emplace(*camera.view3d, camera.width, camera.height);
    const bool perspective = projector && projector->perspective;
    const Eigen::Vector3d fixedView = projector ? Eigen::Vector3d(-projector->forward) : Eigen::Vector3d::UnitZ();

    struct Prepared
    {
        Eigen::Vector3d direction; // unit travel (directional)
        Eigen::Vector3d position;
        float r, g, b;
        bool point;
    };
    std::vector<Prepared> prepared;
    for (const Light& light : s.lights) {
        const float k = static_cast<float>(light.intensity);
        prepared.push_back({light.direction.normalized(), light.position, static_cast<float>(light.color[0]) * k,
                            static_cast<float>(light.color[1]) * k, static_cast<float>(light.color[2]) * k,
                            light.kind == LightKind::Point});
    }
    const float g = s.phaseG;
    const float baseR = s.emission + s.ambient[0];
    const float baseG = s.emission + s.ambient[1];
    const float baseB = s.emission + s.ambient[2];

    auto job = [&](int t) {
        for (std::size_t i = n * t / threads, end = n * (t + 1) / threads; i < end; ++i) {
            float lr = baseR, lg = baseG, lb = baseB;
            const Eigen::Vector3d x(p.x[i], p.y[i], p.z ? p.z[i] : 0.0f);
            Eigen::Vector3d view = fixedView;
            if (perspective) {
                view = projector->eye - x;
                const double len = view.norm();
                view = len > 0.0 ? Eigen::Vector3d(view / len) : fixedView;
            }
            for (std::size_t l = 0; l < lights; ++l) {
                const Prepared& light = prepared[l];
                float falloff = 1.0f;
                Eigen::Vector3d travel = light.direction;
                if (light.point) {
                    travel = x - light.position;
                    const double d2 = travel.squaredNorm();
                    if (!(d2 > 1e-18))
                        continue;
                    travel /= std::sqrt(d2);
                    falloff = static_cast<float>(1.0 / d2);
                }
                const float w = m_transmittance[l][i] * falloff * phase(g, static_cast<float>(travel.dot(view)));
                lr += light.r * w;
                lg += light.g * w;
                lb += light.b * w;
            }
            float* out = m_radiance.data() + i * 3;
            const float cr = std::isfinite(p.r[i]) ? clampUnit(p.r[i]) : 0.0f;
            const float cg = std::isfinite(p.g[i]) ? clampUnit(p.g[i]) : 0.0f;
            const float cb = std::isfinite(p.b[i]) ? clampUnit(p.b[i]) : 0.0f;
            out[0] = cr * lr;
            out[1] = cg * lg;
            out[2] = cb * lb;
        }
    };
    threads = std::max(1, std::min<int>(threads, static_cast<int>(std::max<std::size_t>(n / 4096, 1))));
    if (threads <= 1) {
        job(0);
        return true;
    }
    std::vector<std::thread> workers;
    for (int t = 1; t < threads; ++t)
        workers.emplace_back([&job, t] { job(t); });
    job(0);
    for (std::thread& w : workers)
        w.join();
    return true;
}

} // namespace ks::render
