#pragma once

#include "render/camera.h"
#include "render/look_effects.h"
#include "render/particle_view.h"
#include "render/render_settings.h"

#include <vector>

namespace ks::render {

/// Thin-lens depth of field as particles: a particle's sprite grows by the radius of its circle of
/// confusion and its opacity falls by the ratio of the areas, so it spreads its light over the
/// disc a lens would blur it into (smoothly, with no sampling noise). Only the perspective 3D
/// camera has a lens; other cameras are left sharp. Works on any view (after MotionBlur too), so
/// every renderer and shading mode draws it.
class DepthOfField
{
public:
    /// The sensor height in scene units (a scene unit is a metre: 24 mm, full frame).
    static constexpr double kSensorHeight = 0.024;

    /// Thin-lens circle of confusion, diameter in pixels, of a point `depth` units in front of the
    /// perspective camera `camera` on a `height`-pixel image: c = A f |d - s| / (d (s - f)) on the
    /// sensor, with f = (sensor height / 2) / tan(fov / 2) and A = f / fStop.
    static double circleOfConfusionPx(const DepthOfFieldSettings& settings, const Camera3D& camera,
                                      int height, double depth);

    /// `particles` as drawn through the lens by `camera` with `look`'s sizes; returns `particles`
    /// itself when off, else a view sharing its arrays but for size and opacity (this object's,
    /// valid until the next call).
    ParticleView apply(const ParticleView& particles, const DepthOfFieldSettings& settings,
                       const Camera& camera, const RenderSettings& look);

private:
    std::vector<float> m_size, m_a;
};

} // namespace ks::render
