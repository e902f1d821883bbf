#include "render/render_settings.h"

#include <cmath>

namespace ks::render {

QString RenderSettings::validate() const
{
    for (int c = 0; c < 4; ++c) {
        if (!(background[c] >= 0.0f && background[c] <= 1.0f))
            return QStringLiteral("render.background[%1]: must lie in [0, 1]").arg(c);
    }
    if (!(softness >= 0.0f && softness <= 1.0f))
        return QStringLiteral("render.softness: must lie in [0, 1]");
    if (!(exposure >= 0.0f) || !std::isfinite(exposure))
        return QStringLiteral("render.exposure: must be a finite number >= 0");
    if (!(sizeMultiplier >= 0.0f) || !std::isfinite(sizeMultiplier))
        return QStringLiteral("render.sizeMultiplier: must be a finite number >= 0");
    if (!(minRadiusPx >= 0.0f && minRadiusPx <= 1024.0f))
        return QStringLiteral("render.minRadiusPx: must lie in [0, 1024]");
    if (QString problem = validateVolumetric(); !problem.isEmpty())
        return problem;
    if (threads < 0 || threads > 256)
        return QStringLiteral("render.threads: %1 is outside 0..256").arg(threads);
    for (const QString& problem : {motionBlur.validate(), depthOfField.validate(), glow.validate(), sprite.validate()})
        if (!problem.isEmpty())
            return problem;
    return {};
}

QString RenderSettings::validateVolumetric() const
{
    if (lights.size() > static_cast<std::size_t>(kMaxLights))
        return QStringLiteral("render.lights: %1 lights, at most %2").arg(lights.size()).arg(kMaxLights);
    for (std::size_t i = 0; i < lights.size(); ++i) {
        const Light& l = lights[i];
        const QString at = QStringLiteral("render.lights[%1].").arg(i);
        if (!std::isfinite(l.intensity) || l.intensity < 0.0)
            return at + QStringLiteral("intensity: must be a finite number >= 0");
        for (int c = 0; c < 3; ++c)
            if (!std::isfinite(l.color[c]) || l.color[c] < 0.0)
                return at + QStringLiteral("color: must be finite numbers >= 0");
        if (l.kind == LightKind::Directional) {
            if (!l.direction.allFinite() || l.direction.norm() < 1e-12)
                return at + QStringLiteral("direction: must be a finite, non-zero vector");
        } else if (!l.position.allFinite()) {
            return at + QStringLiteral("position: must be finite");
        }
    }
    for (int c = 0; c < 3; ++c)
        if (!std::isfinite(ambient[c]) || ambient[c] < 0.0f)
            return QStringLiteral("render.ambient: must be finite numbers >= 0");
    if (!std::isfinite(absorption) || absorption < 0.0f)
        return QStringLiteral("render.absorption: must be a finite number >= 0");
    if (!(phaseG > -1.0f && phaseG < 1.0f))
        return QStringLiteral("render.phase.g: must lie in (-1, 1)");
    if (!std::isfinite(emission) || emission < 0.0f)
        return QStringLiteral("render.emission: must be a finite number >= 0");
    if (attenuationMapSize < 8 || attenuationMapSize > 4096)
        return QStringLiteral("render.attenuationMapSize: %1 is outside 8..4096").arg(attenuationMapSize);
    return {};
}

} // namespace ks::render
