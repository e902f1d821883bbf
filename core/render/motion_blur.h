#pragma once

#include "render/camera.h"
#include "render/look_effects.h"
#include "render/particle_view.h"

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace ks::render {

/// Motion blur as particles: each particle becomes MotionBlurSettings::samples copies at instants
/// spread evenly over the open shutter (its ends included), each with 1/samples of its opacity.
/// Any renderer or shading mode then draws the blurred frame from the expanded view, so the blur
/// composes with every look.
///
/// A copy's position is the particle's at that instant, p + v t (v the stored velocity in units per
/// second, t the instant's offset from the frame in seconds): only what a frame's PLY cache also
/// holds, so `render --from-cache` draws the same bits. A moving 3D camera is evaluated at the same
/// instants; each copy is moved to where the frame's camera sees what the camera of its instant
/// sees (same pixel, same depth), so the frame's camera draws the camera's blur too.
class MotionBlur
{
public:
    /// The 3D camera at a (fractional) frame; empty for a 2D camera.
    using CameraAt = std::function<std::optional<Camera3D>(double frame)>;

    /// Offset from the frame, in frames, of sample k of n for a shutter of `shutterDegrees`.
    static double sampleOffset(int k, int n, double shutterDegrees);

    /// `particles` spread over the shutter of `frame` (fps frames a second) seen by `camera`, the
    /// frame's camera; `cameraAt` gives the camera at sub-frame times (may be empty: it holds
    /// still). Returns `particles` itself when the blur is off; otherwise a view of this object's
    /// arrays, valid until the next call. `threads` share the copying; the result is the same
    /// for any number.
    ParticleView expand(const ParticleView& particles, const MotionBlurSettings& settings, double fps,
                        double frame, const Camera& camera, const CameraAt& cameraAt, int threads = 1);

private:
    std::vector<float> m_x, m_y, m_z, m_r, m_g, m_b, m_a, m_size, m_vx, m_vy, m_vz;
    std::vector<std::uint32_t> m_id;
};

} // namespace ks::render
