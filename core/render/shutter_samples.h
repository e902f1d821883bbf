#pragma once

#include "render/particle_view.h"

#include <Eigen/Geometry>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace ks::render {

/// The instants of one frame's open shutter (motion blur), as MotionBlur::expand leaves them on a
/// ParticleView for the renderer: particle i is drawn at every instant k, at positionAt(i, k), and,
/// when it moves fast on screen, at more instants in between (instantsFor), each with an equal
/// share of its opacity. Nothing is copied per instant, so the blur costs no memory per sample.
///
/// The document's instants alone would leave a fast particle as a row of separate dots (ghosts):
/// the renderer cuts each segment between two of them into the same number of pieces, so that
/// drawn instants are at most half the sprite's footprint radius apart on screen, and draws the
/// particle at every cut, at the point that far along the segment (exact for the straight motion
/// p + v t; along the chord of a turning camera's arc). Up to kMaxInstants a particle, and about
/// kInstantBudget a frame shared out over the particles that ask for them (both depend only on the
/// frame's particles, so every thread count and `render --from-cache` draw the same bits).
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

    /// Instants a fast particle is drawn at, at most (the document's count when that is more).
    static constexpr int kMaxInstants = 256;
    /// Instants a frame draws at most when its particles ask for more (each is a sprite record
    /// in the renderer's bins, 44 bytes): the pieces beyond the document's instants are then
    /// shared out in proportion to what each particle asks (budgetScale), never fewer than the
    /// document's instants a particle.
    static constexpr std::uint64_t kInstantBudget = std::uint64_t{16} << 20;

    /// The document's instants.
    int count() const { return static_cast<int>(m_seconds.size()); }
    /// The share of a particle's opacity each instant draws when it is drawn at the document's
    /// instants: 1 / count().
    float weight() const { return 1.0f / static_cast<float>(count()); }
    /// How many instants a particle is drawn at whose longest step between two document instants
    /// is `stepPx` pixels on screen, with a sprite `radiusPx` in radius: (count() - 1) * pieces + 1,
    /// every segment cut into `pieces` (piecesFor). count() for a still, slow or non-finite step.
    int instantsFor(double stepPx, double radiusPx) const
    {
        return (count() - 1) * piecesFor(stepPx, radiusPx) + 1;
    }
    /// The pieces every segment between two document instants is cut into (see instantsFor), 1 or
    /// more: as many as keep the drawn instants half the footprint's radius apart, up to
    /// kMaxInstants a particle.
    int piecesFor(double stepPx, double radiusPx) const;
    /// When `particles` particles ask for `extraPieces` pieces beyond one a segment in all
    /// (the sum of piecesFor - 1): 1 when that fits kInstantBudget, else the share of its extra
    /// pieces each particle draws (scaledPieces).
    double budgetScale(std::size_t particles, std::uint64_t extraPieces) const;
    /// `pieces` (from piecesFor) under budgetScale's `scale`: 1 + floor((pieces - 1) * scale).
    static int scaledPieces(int pieces, double scale);
    /// Instant k sees the scene through another camera: `map` takes a scene point seen by it to
    /// where the frame's camera sees it at the same pixel and depth.
    void setCameraMap(int k, const Eigen::Affine3d& map) { m_cameraMap[static_cast<std::size_t>(k)] = map; }

    /// Particle i of `p` (finite position) at instant k. A non-finite velocity blurs nothing: the
    /// particle stays where the frame has it.
    Eigen::Vector3d positionAt(const ParticleView& p, std::size_t i, int k) const;

private:
    std::vector<double> m_seconds;
    int m_maxPieces = 1; // per segment, from kMaxInstants
    std::vector<std::optional<Eigen::Affine3d>> m_cameraMap;
};

} // namespace ks::render
