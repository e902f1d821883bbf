#pragma once

#include "render/particle_view.h"

#include <Eigen/Geometry>

#include <cstddef>
#include <optional>
#include <vector>

namespace ks::render {

/// The instants of one frame's open shutter (motion blur), as MotionBlur::expand leaves them on a
/// ParticleView for the renderer: particle i is drawn once per instant k, at positionAt(i, k), with
/// weight() of its opacity. Nothing is copied per instant, so the blur costs no memory per sample.
///
/// An instant's position is the particle's at that time, p + v t (v the stored velocity in units per
/// second, t the instant's offset from the frame in seconds): only what a frame's PLY cache also
/// holds, so `render --from-cache` draws the same bits. When a keyed 3D camera moves, the instant's
/// position is also moved to where the frame's camera sees what the instant's camera sees (same
/// pixel, same depth), so the frame's camera draws the camera's blur too.
class ShutterSamples
{
public:
    /// Seen by a camera that holds still: one entry per instant, seconds from the frame.
    explicit ShutterSamples(std::vector<double> seconds = {});

    int count() const { return static_cast<int>(m_seconds.size()); }
    /// The share of a particle's opacity each instant draws: 1 / count().
    float weight() const { return 1.0f / static_cast<float>(count()); }
    /// Instant k sees the scene through another camera: `map` takes a scene point seen by it to
    /// where the frame's camera sees it at the same pixel and depth.
    void setCameraMap(int k, const Eigen::Affine3d& map) { m_cameraMap[static_cast<std::size_t>(k)] = map; }

    /// Particle i of `p` (finite position) at instant k. A non-finite velocity blurs nothing: the
    /// particle stays where the frame has it.
    Eigen::Vector3d positionAt(const ParticleView& p, std::size_t i, int k) const;

private:
    std::vector<double> m_seconds;
    std::vector<std::optional<Eigen::Affine3d>> m_cameraMap;
};

} // namespace ks::render
