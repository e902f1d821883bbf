#include "render/depth_of_field.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ks::render {

double DepthOfField::circleOfConfusionPx(const DepthOfFieldSettings& settings, const Camera3D& camera,
                                         int height, double depth)
{
    if (!settings.enabled() || camera.projection != Projection::Perspective || !(depth > 0.0))
        return 0.0;
    const double f = 0.5 * kSensorHeight / std::tan(camera.fovDegrees * std::numbers::pi / 360.0);
    const double aperture = f / static_cast<double>(settings.fStop);
    const double s = static_cast<double>(settings.focusDistance);
    // Focused nearer than the focal length the lens makes no image; treat it as focused just beyond.
    const double sMinusF = std::max(s - f, 1e-3 * f);
    const double onSensor = aperture * f * std::fabs(depth - s) / (depth * sMinusF);
    return onSensor / kSensorHeight * static_cast<double>(height);
}

ParticleView DepthOfField::apply(const ParticleView& p, const DepthOfFieldSettings& settings,
                                 const Camera& camera, const RenderSettings& look)
{
    if (!settings.enabled() || p.count == 0 || !camera.view3d ||
        camera.view3d->projection != Projection::Perspective || !camera.view3d->validate().isEmpty() ||
        !(look.sizeMultiplier > 0.0f))
        return p;
    const Projector projector(*camera.view3d, camera.width, camera.height);
    const std::size_t n = p.count;
    m_size.resize(n);
    m_a.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        m_size[i] = p.size[i];
        m_a[i] = p.a[i];
        const Eigen::Vector3d at(p.x[i], p.y[i], p.z ? p.z[i] : 0.0f);
        double px = 0.0, py = 0.0, scale = 0.0;
        if (!std::isfinite(p.size[i]) || !std::isfinite(p.a[i]) || !at.allFinite() ||
            !projector.toPixel(at, &px, &py, &scale))
            continue; // the renderer skips it as it is
        const double coc = circleOfConfusionPx(settings, *camera.view3d, camera.height, projector.depth(at));
        if (!(coc > 0.0) || !std::isfinite(coc))
            continue;
        // The radius the renderer would draw, grown by the circle's radius.
        const double pixelScale = scale * static_cast<double>(look.sizeMultiplier);
        const double radius = std::max(static_cast<double>(std::fabs(p.size[i])) * pixelScale,
                                       static_cast<double>(look.minRadiusPx));
        const double grown = radius + 0.5 * coc;
        const double alpha = std::clamp(static_cast<double>(p.a[i]), 0.0, 1.0);
        m_size[i] = static_cast<float>(grown / pixelScale);
        m_a[i] = static_cast<float>(alpha * (radius * radius) / (grown * grown));
    }
    ParticleView out = p;
    out.size = m_size.data();
    out.a = m_a.data();
    return out;
}

} // namespace ks::render
