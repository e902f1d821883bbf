#pragma once

#include <QString>

namespace ks::render {

/// Motion blur (settings.look.motionBlur): every particle is drawn at `samples` instants spread
/// evenly over the open shutter, each with 1/samples of its opacity. The shutter is centred on the
/// frame and open for shutterDegrees / 360 of a frame (180 = half a frame, the film default).
/// Sub-frame positions follow the particle's velocity (what the PLY cache stores too), and a keyed
/// camera is evaluated at the same instants.
struct MotionBlurSettings
{
    float shutterDegrees = 0.0f; ///< 0..720; 0 = off
    int samples = 8;             ///< 2..64 instants while the shutter is open

    bool enabled() const { return shutterDegrees > 0.0f && samples > 1; }
    bool operator==(const MotionBlurSettings&) const = default;
    QString validate() const;
};

/// Thin-lens depth of field for the perspective camera (settings.look.depthOfField). A scene
/// unit is a metre and the sensor 24 mm high (a full-frame 35 mm camera), so the focal length
/// follows from the field of view and the aperture is focal length / fStop.
struct DepthOfFieldSettings
{
    float focusDistance = 0.0f; ///< scene units from the eye, along the view; 0 = off
    float fStop = 0.0f;         ///< 0 = off

    bool enabled() const { return focusDistance > 0.0f && fStop > 0.0f; }
    bool operator==(const DepthOfFieldSettings&) const = default;
    QString validate() const;
};

/// Bloom in linear light before the display transform (settings.look.glow): what exceeds
/// `threshold` is blurred over `radius` pixels and added back `intensity` times.
struct GlowSettings
{
    float threshold = 1.0f; ///< linear value a channel must exceed to glow, >= 0
    float radius = 0.0f;    ///< pixels (3 sigma of the Gaussian), 0..512; 0 = off
    float intensity = 0.0f; ///< 0..100; 0 = off

    bool enabled() const { return radius > 0.0f && intensity > 0.0f; }
    bool operator==(const GlowSettings&) const = default;
    QString validate() const;
};

} // namespace ks::render
