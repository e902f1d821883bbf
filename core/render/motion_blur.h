#pragma once

#include "render/camera.h"
#include "render/look_effects.h"
#include "render/particle_view.h"
#include "render/shutter_samples.h"

#include <functional>
#include <optional>

namespace ks::render {

/// Motion blur: each particle is drawn at MotionBlurSettings::samples instants spread evenly over
/// the open shutter (its ends included), each with 1/samples of its opacity (ShutterSamples). The
/// instants travel on the particle view to the renderer, which streams them particle by particle:
/// nothing is copied per sample, a particle is shaded and depth-sorted once (at the frame) and its
/// instants are drawn one after the other in its place of the draw order. Every shading mode and
/// sprite draws the blur that way.
class MotionBlur
{
public:
    /// The 3D camera at a (fractional) frame; empty for a 2D camera.
    using CameraAt = std::function<std::optional<Camera3D>(double frame)>;

    /// Offset from the frame, in frames, of sample k of n for a shutter of `shutterDegrees`.
    static double sampleOffset(int k, int n, double shutterDegrees);

    /// `particles` with the shutter of `frame` (fps frames a second) seen by `camera`, the frame's
    /// camera; `cameraAt` gives the camera at sub-frame times (may be empty: it holds still).
    /// Returns `particles` itself when the blur is off; otherwise the same arrays with `shutter`
    /// set to this object's instants, valid until the next call.
    ParticleView expand(const ParticleView& particles, const MotionBlurSettings& settings, double fps,
                        double frame, const Camera& camera, const CameraAt& cameraAt);

private:
    ShutterSamples m_shutter;
};

} // namespace ks::render
