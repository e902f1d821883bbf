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
    if (threads < 0 || threads > 256)
        return QStringLiteral("render.threads: %1 is outside 0..256").arg(threads);
    for (const QString& problem : {motionBlur.validate(), depthOfField.validate(), glow.validate()})
        if (!problem.isEmpty())
            return problem;
    return {};
}

} // namespace ks::render
