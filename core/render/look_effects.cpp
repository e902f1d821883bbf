#include "render/look_effects.h"

#include <cmath>

namespace ks::render {

QString MotionBlurSettings::validate() const
{
    if (!(shutterDegrees >= 0.0f && shutterDegrees <= 720.0f))
        return QStringLiteral("render.motionBlur.shutterDegrees: must lie in [0, 720]");
    if (samples < 2 || samples > 64)
        return QStringLiteral("render.motionBlur.samples: %1 is outside 2..64").arg(samples);
    return {};
}

QString DepthOfFieldSettings::validate() const
{
    if (!(focusDistance >= 0.0f) || !std::isfinite(focusDistance))
        return QStringLiteral("render.depthOfField.focusDistance: must be a finite number >= 0");
    if (!(fStop >= 0.0f && fStop <= 1000.0f))
        return QStringLiteral("render.depthOfField.fStop: must lie in [0, 1000]");
    return {};
}

QString GlowSettings::validate() const
{
    if (!(threshold >= 0.0f) || !std::isfinite(threshold))
        return QStringLiteral("render.glow.threshold: must be a finite number >= 0");
    if (!(radius >= 0.0f && radius <= 512.0f))
        return QStringLiteral("render.glow.radius: must lie in [0, 512]");
    if (!(intensity >= 0.0f && intensity <= 100.0f))
        return QStringLiteral("render.glow.intensity: must lie in [0, 100]");
    return {};
}

} // namespace ks::render
