#pragma once

#include "geometry/shape.h"

#include <cstdint>
#include <memory>

namespace ks::geometry {

/// How a Morph resamples and weighs the Sederberg & Greenwood (1992) work.
struct MorphDef
{
    int samples = 96;          ///< vertices per resampled ring (before correspondence), >= 8
    double stretchWeight = 1.0; ///< weight of the stretching work, >= 0
    double bendWeight = 1.0;    ///< weight of the bending work, >= 0

    bool operator==(const MorphDef&) const = default;
};

/// A point of the target shape expressed so it can be carried through the morph: a triangle of the
/// target's triangulation (over the corresponded vertices) and barycentric weights in it.
struct MorphAnchor
{
    std::uint32_t triangle = 0;
    float b0 = 1.0f, b1 = 0.0f, b2 = 0.0f;
};

/// Boundary-to-boundary morph (paper §5, DESIGN §3.3): a vertex correspondence between two closed
/// shapes that minimises stretching + bending work (dynamic programming over resampled vertices),
/// and the in-between boundary B(t) by vertex interpolation. Parts and holes are matched part to
/// part (rule documented in core/README.md). Construction does the expensive part; every query is
/// const and thread-safe.
class Morph
{
public:
    /// Throws ShapeError when either shape is invalid.
    Morph(const Shape& source, const Shape& target, MorphDef def = {});
    ~Morph();
    Morph(Morph&&) noexcept;
    Morph& operator=(Morph&&) noexcept;

    /// B(t) for t in [0, 1]: B(0) is the source, B(1) the target (both as corresponded rings).
    Shape at(double t) const;
    /// Locates a target point (inside the target) in the target's triangulation.
    MorphAnchor anchor(const Point& targetPoint) const;
    /// The anchor's point in B(t): its destination carried back through the morph; at t = 1 it is
    /// the anchored point, at t = 0 the corresponding point of the source.
    Point carry(const MorphAnchor& anchor, double t) const;
    /// Total work of the chosen correspondence (for tests and diagnostics).
    double work() const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace ks::geometry
