#pragma once

#include "render/depth_sort.h"
#include "render/lights.h"
#include "render/particle_view.h"
#include "render/render_stop.h"

#include <cstdint>
#include <vector>

namespace ks::render {

/// How much of one light reaches each particle through the others: a light-space attenuation
/// (optical depth) map, as Krakatoa's splat lighting and Trapcode's shadowlets build it.
///
/// The particles are sorted along the light (distance along a directional light's travel, or from
/// a point light; ties by id, then index) and visited in that order, one after the other: each
/// reads the optical depth tau already in the map at its centre (bilinear), keeps exp(-tau) as its
/// transmittance, then deposits its own optical depth with a tent footprint of its radius.
/// A particle of opacity a and radius r blocks absorption * a * (pi r^2) of the light's cross
/// section, whatever the map's resolution, so a cloud's shadow depends on its density, not on the
/// texel size. A directional light's map is one orthographic face over the particles' extent; a
/// point light's is a cube of six perspective faces around it.
///
/// The visit is sequential (the order is the physics), the setup and the sort run on threads; the
/// result never depends on the thread count.
class LightAttenuation
{
public:
    /// A footprint never spreads wider than this many texels around its centre.
    static constexpr float kMaxFootprintTexels = 3.0f;

    /// Fills transmittance (one entry per particle, in [0, 1]; 1 for particles not drawn).
    /// `sizeMultiplier` scales radii as the renderer does; `mapSize` texels per side. False when
    /// `stop` was requested (asked between the passes and every RenderStop::kParticlesPerPoint
    /// particles of the visit): transmittance is then unfinished.
    bool compute(const ParticleView& particles, const Light& light, float sizeMultiplier, float absorption,
                 int mapSize, int threads, std::vector<float>& transmittance, const RenderStop& stop = {});

private:
    struct MapPoint
    {
        float u, v;   // texel coordinates on the face (texel centres at k + 0.5)
        float radius; // footprint radius, texels
        float tau;    // optical depth the particle deposits
        std::int32_t face; // -1: not lit, not depositing
    };
    std::vector<MapPoint> m_points;
    std::vector<MapPoint> m_sorted; // m_points in light order
    std::vector<float> m_sortedTransmittance;
    std::vector<DepthKey> m_keys;
    std::vector<float> m_map;
};

} // namespace ks::render
