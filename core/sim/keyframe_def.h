#pragma once

#include "geometry/assignment.h"
#include "geometry/color_raster.h"
#include "geometry/mesh_sampling.h"
#include "geometry/morph.h"
#include "geometry/sampling.h"
#include "geometry/shape.h"
#include "geometry/volume.h"
#include "sim/animation.h"
#include "sim/easing.h"
#include "sim/plausibility_def.h"
#include "sim/region_def.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ks::sim {

enum class KeyframeKind {
    Position,  ///< paper §3 (and §5 with a Shape target): every selected particle lands on its point
    Attribute, ///< colour / opacity / size / velocity blended over [activation, arrival]
    Density,   ///< paper §4: counts of particles from the selection into target areas
};

enum class SelectionMode {
    All,      ///< every particle that exists at activation
    Fraction, ///< round(fraction * n) particles, seeded
    Count,    ///< min(count, n) particles, seeded
    IdRange,  ///< ids in [idFirst, idLast]
    Region,   ///< particles inside `region` at activation
    Group,    ///< particles emitted by source `group`
};

/// Which particles a keyframe drives, decided once at activation. Fraction and Count pick the
/// particles with the smallest hash of (scene seed, id, Selection, keyframe id ^ seed): a seeded
/// choice that does not depend on particle order or thread count. In every mode but Count a
/// `fraction` < 1 thins the selection the same way (e.g. half of a group).
struct SelectionDef
{
    SelectionMode mode = SelectionMode::All;
    double fraction = 1.0;
    std::uint64_t count = 0;
    std::uint32_t idFirst = 0;
    std::uint32_t idLast = 0;
    RegionDef region;
    std::uint32_t group = 0;
    std::uint64_t seed = 0;

    bool operator==(const SelectionDef&) const = default;
};

enum class WeightFunction {
    Linear,    ///< the paper's s = dt / (tn - t0)
    EaseInOut, ///< s = 1 - smoothstep(u): forces fade in the middle
    Constant,  ///< s = value for every step but the last
    Curve,     ///< s = piecewise-linear `curve` sampled evenly over u in [0, 1]
};

/// The paper's s_i, the weight of the external forces F_i while a keyframe drives a particle, as a
/// function of u = (t - t0) / (tn - t0) evaluated at the END of the step. Every function is forced
/// to 0 at u = 1 so the last step is pure a_key and the arrival is exact. Attribute keyframes
/// blend with w = 1 - s.
struct WeightDef
{
    WeightFunction function = WeightFunction::Linear;
    double value = 1.0;         ///< Constant
    std::vector<double> curve;  ///< Curve: >= 2 samples, finite

    bool operator==(const WeightDef&) const = default;
};

enum class TargetKind {
    Points,   ///< an explicit list of points (optionally with one RGBA each)
    Snapshot, ///< the positions the selected particles had at `snapshotStep` (dissolve and reform)
    Shape,    ///< one point per particle sampled inside `shape` (paper §5)
    Mesh,     ///< one point per particle sampled on or inside `mesh` (3D), with its colours
};

enum class PointPairing {
    InOrder, ///< the k-th selected particle (ascending id) takes point k
    Assign,  ///< geometry::assign(particles, points, `assignment`)
};

/// Where a position keyframe sends its particles.
struct TargetDef
{
    TargetKind kind = TargetKind::Points;
    /// Points: when the selection is larger, only its first points.size() particles (ascending
    /// id) are driven; when smaller, the first selection-size points are used.
    std::vector<Vec3> points;
    std::vector<Vec4> colors;  ///< Points: empty or one per point; blends the particle colour to it
    PointPairing pairing = PointPairing::InOrder; ///< Points
    std::int64_t snapshotStep = 0;                ///< Snapshot: <= activation
    geometry::Shape shape;                        ///< Shape: scene units, placed in the plane z = `z`
    double z = 0.0;                               ///< Shape
    geometry::SamplingMethod sampling = geometry::SamplingMethod::UniformRandom; ///< Shape
    geometry::AssignmentMethod assignment = geometry::AssignmentMethod::Random;  ///< Shape, Points+Assign
    /// Shape: when set, a boundary-to-boundary morph from this source shape (scene units, same z)
    /// to `shape` (paper §5): B(t) and each particle's temporary target feed plausibility's hs.
    std::optional<geometry::Shape> morphSource;
    geometry::MorphDef morph; ///< Shape with morphSource
    geometry::Mesh mesh;      ///< Mesh: scene units; sampled with `fill`, paired by `assignment` in 3D
    geometry::MeshFill fill = geometry::MeshFill::Surface; ///< Mesh
    /// Shape, Mesh: when not empty, each destination takes this raster's colour at its (x, y)
    /// (geometry::colorAt), blended to as Points targets blend to their colours.
    geometry::ColorRaster shapeColors;

    bool operator==(const TargetDef&) const = default;
};

/// After arrival: stay formed for `duration` steps. A damped spring toward the target
/// (a = -stiffness (x - p) - 2 sqrt(stiffness) v) plus a small random acceleration `jitter`
/// (scene units / s^2) keeps the form alive without drifting.
struct HoldDef
{
    std::int64_t duration = 0; ///< steps, >= 0
    double stiffness = 200.0;  ///< 1/s^2, > 0
    double jitter = 0.0;       ///< >= 0

    bool operator==(const HoldDef&) const = default;
};

/// After the hold: back to free physics, with an optional velocity kick.
struct ReleaseDef
{
    Vec3 kick{0.0, 0.0, 0.0};  ///< added to every released particle's velocity
    double kickJitter = 0.0;   ///< +- per axis, uniform

    bool operator==(const ReleaseDef&) const = default;
};

/// An attribute target that can follow an animation (issue 25).
enum class AttributeParam {
    Color,    ///< components 0..3 (RGBA)
    Opacity,  ///< component 0
    Size,     ///< component 0
    Velocity, ///< components 0..2
};

/// An animated attribute target: `curve`'s times are steps. The blend goes toward the curve's value
/// at the end of each step, so at arrival the particles hold its value at arrival exactly.
struct AttributeAnimation
{
    AttributeParam param = AttributeParam::Color;
    Animation curve;

    bool operator==(const AttributeAnimation&) const = default;
};

/// What an Attribute keyframe blends, each optional. Reached at `arrival` exactly.
struct AttributeDef
{
    std::optional<Vec4> color;     ///< RGBA (alpha is the opacity)
    std::optional<double> opacity; ///< overrides color's alpha when both are set
    std::optional<double> size;
    std::optional<Vec3> velocity;
    /// Per-particle target colours (an image): the k-th selected particle (ascending id) gets
    /// particleColors[k % size()]. Overrides `color`.
    std::vector<Vec4> particleColors;
    /// How the blend runs from activation to arrival (sim/easing.h): e(1 - s_i(u)).
    EasingDef easing;
    /// Targets that change while the keyframe runs; each replaces the plain value it animates
    /// (particleColors still win over colour).
    std::vector<AttributeAnimation> animations;

    bool operator==(const AttributeDef&) const = default;

    bool animates(AttributeParam param) const
    {
        for (const AttributeAnimation& a : animations)
            if (a.param == param)
                return true;
        return false;
    }
};

enum class DensityMethod {
    CenterOfMass,      ///< paper §4: COM planning with adaptive kd-tree refinement
    RandomDestination, ///< paper §4's alternative: a random point of the area per particle
};

/// One target area of a density keyframe: `count` particles, or `fraction` of the selection when
/// count is 0. The area is `shape` in the plane z = `z`, or, when `volume` is set, that solid
/// (a box, a sphere or a closed mesh: its points are drawn in 3D and shape and z are unused).
struct DensityAreaDef
{
    geometry::Shape shape;
    double z = 0.0;
    std::optional<geometry::VolumeDef> volume;
    std::uint64_t count = 0;
    double fraction = 0.0;

    bool operator==(const DensityAreaDef&) const = default;
};

struct DensityDef
{
    std::vector<DensityAreaDef> areas;
    DensityMethod method = DensityMethod::CenterOfMass;
    int maxDepth = 24; ///< kd-tree depth at arrival (each level halves the divisions)

    bool operator==(const DensityDef&) const = default;
};

/// A keyframe: active on steps [activation, arrival], then held for hold.duration steps, then
/// released. Times are in STEPS (the document converts frames with TimeGrid).
struct KeyframeDef
{
    std::uint32_t id = 0;
    std::string name;
    KeyframeKind kind = KeyframeKind::Position;
    bool enabled = true;

    std::int64_t activation = 0; ///< t0
    std::int64_t arrival = 1;    ///< tn, > activation
    WeightDef weight;
    double rMin = 0.0; ///< the paper's r_i is uniform in (rMin, 1]; rMin in [0, 1)
    /// Position, Density: also meet zero velocity at arrival (beyond the paper, DESIGN §3.1): the
    /// keyframe acceleration ramps linearly so both x and v are met; the position stays exact.
    bool arriveAtRest = false;
    SelectionDef selection;

    TargetDef target;       ///< Position
    HoldDef hold;           ///< Position, Density
    ReleaseDef release;     ///< Position, Density
    AttributeDef attributes; ///< Attribute
    DensityDef density;     ///< Density
    PlausibilityDef plausibility; ///< Position, Density

    bool operator==(const KeyframeDef&) const = default;
};

} // namespace ks::sim
