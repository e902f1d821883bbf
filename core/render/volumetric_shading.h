#pragma once

#include "render/camera.h"
#include "render/light_attenuation.h"
#include "render/particle_view.h"
#include "render/render_settings.h"
#include "render/render_stop.h"

#include <vector>

namespace ks::render {

/// The light each particle sends toward the camera in the volumetric look (Shading::Volumetric),
/// before exposure: linear RGB, three floats per particle, unclamped.
///
///   radiance = colour * (emission + ambient + sum over lights of
///                        light colour * intensity * falloff * transmittance * phase)
///
/// The particle's colour is its scatter colour (albedo); transmittance is the light left after the
/// particles between it and the light (LightAttenuation); falloff is 1 for a directional light and
/// 1 / distance^2 for a point light; phase is Henyey-Greenstein with asymmetry g, scaled so that the
/// isotropic phase (g = 0) is 1, of the angle between the light's travel and the way to the camera.
/// Every particle is shaded on its own, so the result is the same on any number of threads.
class VolumetricShader
{
public:
    /// False when `stop` was requested (asked between the lights and inside each one's attenuation
    /// map): the radiance is then unfinished.
    bool shade(const ParticleView& particles, const Camera& camera, const RenderSettings& settings,
               int threads, const RenderStop& stop = {});
    const std::vector<float>& radiance() const { return m_radiance; }

private:
    LightAttenuation m_attenuation;
    std::vector<std::vector<float>> m_transmittance; // per light
    std::vector<float> m_radiance;
};

} // namespace ks::render
