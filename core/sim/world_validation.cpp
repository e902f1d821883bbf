// World::validate: every SceneDef parameter is checked here, before any state exists, so a bad
// document fails with a message naming the field instead of producing NaN or a crash later.

#include "sim/def_limits.h"
#include "sim/world.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <string>

namespace ks::sim {

namespace {

// Large enough for any real effect (10M particles), small enough to fail before allocating.
constexpr std::uint64_t kMaxParticles = 100'000'000;
constexpr std::int64_t kMaxSteps = std::int64_t(1) << 40;

std::string at(const std::string& base, std::size_t i)
{
    return base + "[" + std::to_string(i) + "]";
}

std::string num(double v)
{
    std::ostringstream s;
    s << v;
    return s.str();
}

// Beyond this, float state would overflow within a few steps: no scene needs it.
constexpr double kMaxMagnitude = 1e9;

void finite(const std::string& field, double v)
{
    if (!std::isfinite(v))
        throw ValidationError(field, "must be a finite number (got " + num(v) + ")");
    if (std::abs(v) > kMaxMagnitude)
        throw ValidationError(field, "is absurdly large (" + num(v) + ")");
}

template <int N>
void finite(const std::string& field, const Eigen::Matrix<double, N, 1>& v)
{
    if (!v.allFinite())
        throw ValidationError(field, "must be finite numbers");
    if (v.cwiseAbs().maxCoeff() > kMaxMagnitude)
        throw ValidationError(field, "is absurdly large");
}

bool isFinitePoint(const Eigen::Vector3d& v)
{
    return v.allFinite() && v.cwiseAbs().maxCoeff() <= kMaxMagnitude;
}

bool isColor(const Eigen::Vector4d& c)
{
    return c.allFinite() && (c.array() >= 0.0).all() && (c.array() <= 1.0).all();
}

void positive(const std::string& field, double v)
{
    finite(field, v);
    if (!(v > 0.0))
        throw ValidationError(field, "must be > 0 (got " + num(v) + ")");
}

void nonNegative(const std::string& field, double v)
{
    finite(field, v);
    if (v < 0.0)
        throw ValidationError(field, "must be >= 0 (got " + num(v) + ")");
}

void color(const std::string& field, const Eigen::Vector4d& c)
{
    finite(field, c);
    for (int k = 0; k < 4; ++k)
        if (c[k] < 0.0 || c[k] > 1.0)
            throw ValidationError(field, "components must be in [0, 1]");
}

void region(const std::string& field, const RegionDef& r)
{
    finite(field + ".center", r.center);
    if (r.kind == RegionKind::Sphere)
        positive(field + ".radius", r.radius);
    if (r.kind == RegionKind::Box) {
        finite(field + ".halfExtents", r.halfExtents);
        if ((r.halfExtents.array() < 0.0).any())
            throw ValidationError(field + ".halfExtents", "must be >= 0");
    }
}

void stepValue(const std::string& field, std::int64_t s)
{
    if (s < 0)
        throw ValidationError(field, "must be >= 0 (got " + std::to_string(s) + ")");
    if (s > kMaxSteps)
        throw ValidationError(field, "is absurdly large (" + std::to_string(s) + " steps)");
}

void shape(const std::string& field, const geometry::Shape& s)
{
    if (s.parts.empty())
        throw ValidationError(field, "has no parts");
    for (std::size_t p = 0; p < s.parts.size(); ++p) {
        const auto& part = s.parts[p];
        if (part.outer.points.size() < 3)
            throw ValidationError(at(field + ".parts", p) + ".outer", "needs at least 3 points");
        for (const auto& q : part.outer.points)
            if (!q.allFinite() || q.cwiseAbs().maxCoeff() > kMaxMagnitude)
                throw ValidationError(at(field + ".parts", p) + ".outer", "has a non-finite or absurd point");
        for (std::size_t h = 0; h < part.holes.size(); ++h)
            for (const auto& q : part.holes[h].points)
                if (!q.allFinite() || q.cwiseAbs().maxCoeff() > kMaxMagnitude)
                    throw ValidationError(at(at(field + ".parts", p) + ".holes", h), "has a non-finite or absurd point");
    }
}

void mesh(const std::string& field, const geometry::Mesh& m, geometry::MeshFill fill)
{
    if (m.triangles.empty())
        throw ValidationError(field, "has no triangles");
    for (const auto& q : m.vertices)
        if (!q.allFinite() || q.cwiseAbs().maxCoeff() > kMaxMagnitude)
            throw ValidationError(field, "has a non-finite or absurd vertex");
    for (const auto& t : m.triangles)
        for (const std::uint32_t v : t)
            if (v >= m.vertices.size())
                throw ValidationError(field, "has a triangle naming a vertex it does not have");
    if (!m.colors.empty() && m.colors.size() != m.vertices.size())
        throw ValidationError(field, "must have no colours or one per vertex");
    if (fill == geometry::MeshFill::Volume && !m.closed)
        throw ValidationError(field, "is open, so it has no volume to fill");
}

void colorRaster(const std::string& field, const geometry::ColorRaster& r)
{
    if (r.width <= 0 || r.height <= 0 || r.pixels.size() != std::size_t(r.width) * std::size_t(r.height))
        throw ValidationError(field, "must have width x height pixels");
    for (const double m : r.toPixel)
        if (!std::isfinite(m))
            throw ValidationError(field, "has a non-finite pixel mapping");
}

void weight(const std::string& field, const WeightDef& w)
{
    if (w.function == WeightFunction::Constant) {
        finite(field + ".value", w.value);
        if (w.value < 0.0 || w.value > 1.0)
            throw ValidationError(field + ".value", "must be in [0, 1]");
    }
    if (w.function == WeightFunction::Curve) {
        if (w.curve.size() < 2)
            throw ValidationError(field + ".curve", "needs at least 2 samples");
        for (std::size_t i = 0; i < w.curve.size(); ++i) {
            finite(at(field + ".curve", i), w.curve[i]);
            if (w.curve[i] < 0.0 || w.curve[i] > 1.0)
                throw ValidationError(at(field + ".curve", i), "must be in [0, 1]");
        }
    }
}

void source(const std::string& f, const SourceDef& s, double h);

bool rateAnimated(const SourceDef& s)
{
    return std::any_of(s.animations.begin(), s.animations.end(),
                       [](const SourceAnimation& a) { return a.param == SourceParam::Rate; });
}

const char* sourceParamName(SourceParam p)
{
    switch (p) {
    case SourceParam::Rate: return "rate";
    case SourceParam::Velocity: return "velocity";
    case SourceParam::Color: return "color";
    case SourceParam::Size: return "size";
    case SourceParam::ColorJitter: return "colorJitter";
    case SourceParam::SizeJitter: return "sizeJitter";
    case SourceParam::VelocityJitter: return "velocityJitter";
    case SourceParam::PositionJitter: return "positionJitter";
    }
    return "?";
}

// An animated parameter's curve has the parameter's components and well-formed keys; a problem is
// named by its key (`f.strength.keys[2].frame`).
void curveShape(const std::string& p, const Animation& curve, int components)
{
    if (curve.components != components)
        throw ValidationError(p, "animation must have " + std::to_string(components) + " components");
    if (const auto problem = curve.validate(-1e300, 1e300)) {
        const std::string where = problem->key < 0 ? p + ".keys"
                                                   : p + ".keys[" + std::to_string(problem->key) + "]"
                                                         + (problem->field.empty() ? "" : "." + problem->field);
        throw ValidationError(where, problem->message);
    }
}

// Issue 25: each keyed parameter's curve is well formed and every key's value passes the source's
// own checks; a keyed rate never goes below 0 (its Bézier control values included), so the count
// emitted never decreases.
void sourceAnimations(const std::string& f, const SourceDef& s, double h)
{
    if (s.animations.empty())
        return;
    // What each key's value is checked in: the source without its animations and its points (checked
    // once by source(); a key changes none of them), copied once rather than once per key.
    SourceDef bare = s;
    bare.animations.clear();
    bare.points.clear();
    bare.pointColors.clear();
    if (rateAnimated(s))
        bare.rate = 1.0; // checked by its own keys
    for (const SourceAnimation& a : s.animations) {
        const std::string p = f + "." + sourceParamName(a.param);
        curveShape(p, a.curve, a.param == SourceParam::Velocity ? 3 : a.param == SourceParam::Color ? 4 : 1);
        if (a.param == SourceParam::Rate && a.curve.lowerBound() < 0.0)
            throw ValidationError(p + ".keys", "must not go below 0 (a Bézier handle takes the rate under 0)");
        for (std::size_t i = 0; i < a.curve.keys.size(); ++i) {
            SourceDef at = bare;
            const AnimationValue& v = a.curve.keys[i].value;
            switch (a.param) {
            case SourceParam::Rate:
                if (v[0] * h > 1e7)
                    throw ValidationError(p + ".keys[" + std::to_string(i) + "].value", "is absurd (" + num(v[0]) + " per second)");
                continue;
            case SourceParam::Velocity: at.velocity = Vec3(v[0], v[1], v[2]); break;
            case SourceParam::Color: at.color = Vec4(v[0], v[1], v[2], v[3]); break;
            case SourceParam::Size: at.size = v[0]; break;
            case SourceParam::ColorJitter: at.colorJitter = v[0]; break;
            case SourceParam::SizeJitter: at.sizeJitter = v[0]; break;
            case SourceParam::VelocityJitter: at.velocityJitter = v[0]; break;
            case SourceParam::PositionJitter: at.positionJitter = v[0]; break;
            }
            try {
                source(f, at, h);
            } catch (const ValidationError& e) {
                const std::string what = e.what();
                throw ValidationError(p + ".keys[" + std::to_string(i) + "].value", what.substr(e.field().size() + 2));
            }
        }
    }
}

void source(const std::string& f, const SourceDef& s, double h)
{
    sourceAnimations(f, s, h);
    finite(f + ".center", s.center);
    if (s.shape == SourceShape::Ball || s.shape == SourceShape::Disk)
        nonNegative(f + ".radius", s.radius);
    if (s.shape == SourceShape::Rectangle) {
        finite(f + ".halfExtents", s.halfExtents);
        if ((s.halfExtents.array() < 0.0).any())
            throw ValidationError(f + ".halfExtents", "must be >= 0");
    }
    if (s.shape == SourceShape::Points) {
        if (s.points.size() > kMaxParticles)
            throw ValidationError(f + ".points", "has an absurd number of points (" + std::to_string(s.points.size()) + ")");
        for (std::size_t i = 0; i < s.points.size(); ++i)
            if (!isFinitePoint(s.points[i])) // the name is only built on failure: 1M points
                finite(at(f + ".points", i), s.points[i]);
        if (!s.pointColors.empty() && s.pointColors.size() != s.points.size())
            throw ValidationError(f + ".pointColors", "must be empty or have one colour per point ("
                                  + std::to_string(s.points.size()) + ")");
        for (std::size_t i = 0; i < s.pointColors.size(); ++i)
            if (!isColor(s.pointColors[i]))
                color(at(f + ".pointColors", i), s.pointColors[i]);
    } else if (s.count > kMaxParticles) {
        throw ValidationError(f + ".count", "is absurd (" + std::to_string(s.count) + " > "
                              + std::to_string(kMaxParticles) + ")");
    }
    if (s.emission == EmissionMode::Rate && !rateAnimated(s)) {
        positive(f + ".rate", s.rate);
        if (s.rate * h > 1e7)
            throw ValidationError(f + ".rate", "is absurd (" + num(s.rate) + " per second)");
    }
    stepValue(f + ".startStep", s.startStep);
    color(f + ".color", s.color);
    nonNegative(f + ".colorJitter", s.colorJitter);
    nonNegative(f + ".size", s.size);
    nonNegative(f + ".sizeJitter", s.sizeJitter);
    if (s.sizeJitter > 1.0)
        throw ValidationError(f + ".sizeJitter", "must be <= 1 (a fraction of size)");
    finite(f + ".velocity", s.velocity);
    nonNegative(f + ".velocityJitter", s.velocityJitter);
    nonNegative(f + ".positionJitter", s.positionJitter);
}

void force(const std::string& f, const ForceDef& d, double h);

const char* forceParamName(ForceParam p)
{
    switch (p) {
    case ForceParam::Strength: return "strength";
    case ForceParam::Direction: return "direction";
    case ForceParam::Falloff: return "falloff";
    case ForceParam::Frequency: return "frequency";
    case ForceParam::Speed: return "speed";
    case ForceParam::RegionCenter: return "region.center";
    case ForceParam::RegionRadius: return "region.radius";
    case ForceParam::RegionHalfExtents: return "region.halfExtents";
    }
    return "?";
}

// Issue 25: each animated parameter's curve is well formed, and every key's value passes the
// force's own checks; between the keys the document refuses a Bézier overshoot out of the field's
// range (animation_json.cpp), and a drag's strength below 0 here.
void forceAnimations(const std::string& f, const ForceDef& d, double h)
{
    for (const ForceAnimation& a : d.animations) {
        const std::string p = f + "." + forceParamName(a.param);
        const bool vector = a.param == ForceParam::Direction || a.param == ForceParam::RegionCenter
                            || a.param == ForceParam::RegionHalfExtents;
        curveShape(p, a.curve, vector ? 3 : 1);
        for (std::size_t i = 0; i < a.curve.keys.size(); ++i) {
            ForceDef at = d;
            at.animations.clear();
            const AnimationValue& v = a.curve.keys[i].value;
            switch (a.param) {
            case ForceParam::Strength: at.strength = v[0]; break;
            case ForceParam::Direction: at.direction = Vec3(v[0], v[1], v[2]); break;
            case ForceParam::Falloff: at.falloff = v[0]; break;
            case ForceParam::Frequency: at.frequency = v[0]; break;
            case ForceParam::Speed: at.speed = v[0]; break;
            case ForceParam::RegionCenter: at.region.center = Vec3(v[0], v[1], v[2]); break;
            case ForceParam::RegionRadius: at.region.radius = v[0]; break;
            case ForceParam::RegionHalfExtents: at.region.halfExtents = Vec3(v[0], v[1], v[2]); break;
            }
            try {
                force(f, at, h);
            } catch (const ValidationError& e) {
                const std::string what = e.what();
                throw ValidationError(p + ".keys[" + std::to_string(i) + "].value", what.substr(e.field().size() + 2));
            }
        }
        // Between the keys too: a Bézier overshoot must not take a drag below 0 (refused, not clamped).
        if (a.param == ForceParam::Strength && d.kind == ForceKind::Drag)
            for (std::size_t i = 0; i + 1 < a.curve.keys.size(); ++i)
                if (a.curve.segmentRange(i, 0)[0] < 0.0)
                    throw ValidationError(p + ".keys[" + std::to_string(i) + "].out",
                                          "the curve to the next key goes below 0 (must be >= 0 for drag)");
    }
}

void force(const std::string& f, const ForceDef& d, double h)
{
    forceAnimations(f, d, h);
    finite(f + ".strength", d.strength);
    finite(f + ".direction", d.direction);
    finite(f + ".center", d.center);
    region(f + ".region", d.region);
    stepValue(f + ".windowStart", d.windowStart);
    if (d.windowEnd <= d.windowStart)
        throw ValidationError(f + ".windowEnd", "must be after windowStart (" + std::to_string(d.windowStart) + ")");
    switch (d.kind) {
    case ForceKind::Gravity:
    case ForceKind::Wind:
        break;
    case ForceKind::Drag:
        nonNegative(f + ".linear", d.linear);
        nonNegative(f + ".quadratic", d.quadratic);
        finite(f + ".velocity", d.velocity);
        // Semi-implicit Euler on v' = -c v is stable only while c h < 2; keep well inside.
        if (d.strength * d.linear * h >= 1.0)
            throw ValidationError(f + ".linear", "is too strong for the time step (strength * linear * h = "
                                  + num(d.strength * d.linear * h) + ", must be < 1)");
        if (d.strength < 0.0)
            throw ValidationError(f + ".strength", "must be >= 0 for drag");
        break;
    case ForceKind::Turbulence:
        positive(f + ".frequency", d.frequency);
        if (d.octaves < 1 || d.octaves > kMaxOctaves)
            throw ValidationError(f + ".octaves", "must be in [1, " + std::to_string(kMaxOctaves) + "] (got "
                                  + std::to_string(d.octaves) + ")");
        finite(f + ".speed", d.speed);
        break;
    case ForceKind::Vortex:
        finite(f + ".axis", d.axis);
        if (d.axis.norm() < 1e-12)
            throw ValidationError(f + ".axis", "must not be zero");
        positive(f + ".falloff", d.falloff);
        break;
    case ForceKind::Attractor:
        positive(f + ".falloff", d.falloff);
        break;
    case ForceKind::Buoyancy:
        positive(f + ".decay", d.decay);
        break;
    }
}

void plausibility(const std::string& f, const PlausibilityDef& p)
{
    if (!p.enabled)
        return;
    if (p.window < 0 || p.window > 100'000)
        throw ValidationError(f + ".window", "must be in [0, 100000] steps, 0 = to arrival (got "
                              + std::to_string(p.window) + ")");
    if (p.cadence < 1 || p.cadence > kMaxSteps)
        throw ValidationError(f + ".cadence", "must be >= 1 step (got " + std::to_string(p.cadence) + ")");
    if (p.maxAttempts < 1 || p.maxAttempts > kMaxPlausibilityAttempts)
        throw ValidationError(f + ".maxAttempts", "must be in [1, " + std::to_string(kMaxPlausibilityAttempts)
                              + "] (got " + std::to_string(p.maxAttempts) + ")");
    positive(f + ".threshold", p.threshold);
    finite(f + ".level", p.level);
    if (!(p.level > 0.0) || p.level > 1.0)
        throw ValidationError(f + ".level", "must be in (0, 1] (got " + num(p.level) + ")");
    positive(f + ".sigmaD", p.sigmaD);
    nonNegative(f + ".k", p.k);
    nonNegative(f + ".c", p.c);
    nonNegative(f + ".detour", p.detour);
}

void volume(const std::string& f, const geometry::VolumeDef& v)
{
    switch (v.kind) {
    case geometry::VolumeKind::Box:
        finite(f + ".center", v.center);
        positive(f + ".halfExtents.x", v.halfExtents.x());
        positive(f + ".halfExtents.y", v.halfExtents.y());
        positive(f + ".halfExtents.z", v.halfExtents.z());
        break;
    case geometry::VolumeKind::Sphere:
        finite(f + ".center", v.center);
        positive(f + ".radius", v.radius);
        break;
    case geometry::VolumeKind::Mesh:
        if (!v.mesh.closed)
            throw ValidationError(f + ".mesh", "is open (it has border edges), so it has no inside to fill");
        break;
    }
}

void obstacle(const std::string& f, const ObstacleDef& o)
{
    switch (o.kind) {
    case ObstacleKind::Circle:
        finite(f + ".center", o.center);
        positive(f + ".radius", o.radius);
        break;
    case ObstacleKind::Polygon:
        shape(f + ".shape", o.shape);
        break;
    case ObstacleKind::Sphere:
        finite(f + ".center", o.center);
        positive(f + ".radius", o.radius);
        break;
    case ObstacleKind::Box:
        finite(f + ".center", o.center);
        positive(f + ".halfExtents.x", o.halfExtents.x());
        positive(f + ".halfExtents.y", o.halfExtents.y());
        positive(f + ".halfExtents.z", o.halfExtents.z());
        break;
    case ObstacleKind::Mesh:
        if (!o.mesh.closed)
            throw ValidationError(f + ".mesh", "is open (it has border edges), so it has no inside to keep particles out of");
        break;
    }
    finite(f + ".restitution", o.restitution);
    if (o.restitution < 0.0 || o.restitution > 1.0)
        throw ValidationError(f + ".restitution", "must be in [0, 1] (got " + num(o.restitution) + ")");
    finite(f + ".friction", o.friction);
    if (o.friction < 0.0 || o.friction > 1.0)
        throw ValidationError(f + ".friction", "must be in [0, 1] (got " + num(o.friction) + ")");
}

const char* attributeParamName(AttributeParam p)
{
    switch (p) {
    case AttributeParam::Color: return "color";
    case AttributeParam::Opacity: return "opacity";
    case AttributeParam::Size: return "size";
    case AttributeParam::Velocity: return "velocity";
    }
    return "?";
}

// Issue 25: an attribute keyframe's easing handles stay in the unit square (the blend stays a
// function of time inside [0, 1]); each animated target is a well formed curve whose values, the
// Bézier overshoot between keys included, stay in the attribute's range.
void attributeTiming(const std::string& af, const AttributeDef& a)
{
    const auto handle = [&](const std::string& p, const Eigen::Vector2d& v) {
        for (int c = 0; c < 2; ++c)
            if (!std::isfinite(v[c]) || v[c] < 0.0 || v[c] > 1.0)
                throw ValidationError(p + "[" + std::to_string(c) + "]", "must be in [0, 1] (got " + num(v[c]) + ")");
    };
    handle(af + ".easing.out", a.easing.out);
    handle(af + ".easing.in", a.easing.in);
    for (const AttributeAnimation& anim : a.animations) {
        const std::string p = af + "." + attributeParamName(anim.param);
        const int n = anim.param == AttributeParam::Color ? 4 : anim.param == AttributeParam::Velocity ? 3 : 1;
        curveShape(p, anim.curve, n);
        const double lo = anim.param == AttributeParam::Velocity ? -kMaxMagnitude : 0.0;
        const double hi = anim.param == AttributeParam::Color || anim.param == AttributeParam::Opacity ? 1.0 : kMaxMagnitude;
        for (std::size_t i = 0; i < anim.curve.keys.size(); ++i)
            for (int c = 0; c < n; ++c) {
                const double v = anim.curve.keys[i].value[static_cast<std::size_t>(c)];
                if (v < lo || v > hi)
                    throw ValidationError(p + ".keys[" + std::to_string(i) + "].value",
                                          "must be in [" + num(lo) + ", " + num(hi) + "] (got " + num(v) + ")");
            }
        for (std::size_t i = 0; i + 1 < anim.curve.keys.size(); ++i)
            for (int c = 0; c < n; ++c) {
                const auto [low, high] = anim.curve.segmentRange(i, c);
                if (low < lo || high > hi)
                    throw ValidationError(p + ".keys[" + std::to_string(i) + "].out",
                                          "the curve to the next key leaves [" + num(lo) + ", " + num(hi) + "]");
            }
    }
}

void keyframe(const std::string& f, const KeyframeDef& k, const SceneDef& scene, std::size_t index,
              const std::set<std::uint32_t>& sourceIds)
{
    const double h = scene.grid.stepSeconds();
    stepValue(f + ".activation", k.activation);
    stepValue(f + ".arrival", k.arrival);
    if (k.arrival <= k.activation)
        throw ValidationError(f + ".arrival", "must be after activation (" + std::to_string(k.activation) + ")");
    weight(f + ".weight", k.weight);
    finite(f + ".rMin", k.rMin);
    if (k.rMin < 0.0 || k.rMin >= kRMinEnd)
        throw ValidationError(f + ".rMin", "must be in [0, 1) (got " + num(k.rMin) + ")");

    const auto& s = k.selection;
    const std::string sf = f + ".selection";
    finite(sf + ".fraction", s.fraction);
    if (s.fraction < 0.0 || s.fraction > 1.0)
        throw ValidationError(sf + ".fraction", "must be in [0, 1] (got " + num(s.fraction) + ")");
    if (s.mode == SelectionMode::Count && s.count > kMaxParticles)
        throw ValidationError(sf + ".count", "is absurd (" + std::to_string(s.count) + ")");
    if (s.mode == SelectionMode::IdRange && s.idLast < s.idFirst)
        throw ValidationError(sf + ".idLast", "must be >= idFirst (" + std::to_string(s.idFirst) + ")");
    if (s.mode == SelectionMode::Region)
        region(sf + ".region", s.region);
    if (s.mode == SelectionMode::Group && !sourceIds.count(s.group))
        throw ValidationError(sf + ".group", "names no source (" + std::to_string(s.group) + ")");

    if (k.kind == KeyframeKind::Position || k.kind == KeyframeKind::Density) {
        const auto& hd = k.hold;
        if (hd.duration < 0)
            throw ValidationError(f + ".hold.duration", "must be >= 0 (got " + std::to_string(hd.duration) + ")");
        if (hd.duration > kMaxSteps)
            throw ValidationError(f + ".hold.duration", "is absurdly large");
        positive(f + ".hold.stiffness", hd.stiffness);
        // The damped spring must be resolved by the step: h sqrt(k) < 1 keeps semi-implicit Euler stable.
        if (h * std::sqrt(hd.stiffness) >= 1.0)
            throw ValidationError(f + ".hold.stiffness", "is too stiff for the time step (h * sqrt(stiffness) = "
                                  + num(h * std::sqrt(hd.stiffness)) + ", must be < 1)");
        nonNegative(f + ".hold.jitter", hd.jitter);
        finite(f + ".release.kick", k.release.kick);
        nonNegative(f + ".release.kickJitter", k.release.kickJitter);
    }

    if (k.kind == KeyframeKind::Position) {
        const auto& t = k.target;
        const std::string tf = f + ".target";
        switch (t.kind) {
        case TargetKind::Points:
            if (t.points.empty())
                throw ValidationError(tf + ".points", "is empty");
            if (t.points.size() > kMaxParticles)
                throw ValidationError(tf + ".points", "has an absurd number of points");
            for (std::size_t i = 0; i < t.points.size(); ++i)
                if (!isFinitePoint(t.points[i]))
                    finite(at(tf + ".points", i), t.points[i]);
            if (!t.colors.empty() && t.colors.size() != t.points.size())
                throw ValidationError(tf + ".colors", "must be empty or have one colour per point ("
                                      + std::to_string(t.points.size()) + ")");
            for (std::size_t i = 0; i < t.colors.size(); ++i)
                if (!isColor(t.colors[i]))
                    color(at(tf + ".colors", i), t.colors[i]);
            break;
        case TargetKind::Snapshot:
            stepValue(tf + ".snapshotStep", t.snapshotStep);
            if (t.snapshotStep > k.activation)
                throw ValidationError(tf + ".snapshotStep", "must be at or before activation ("
                                      + std::to_string(k.activation) + ")");
            break;
        case TargetKind::Shape:
            shape(tf + ".shape", t.shape);
            finite(tf + ".z", t.z);
            break;
        case TargetKind::Mesh:
            mesh(tf + ".mesh", t.mesh, t.fill);
            break;
        }
        if (!t.shapeColors.empty()) {
            if (t.kind != TargetKind::Shape && t.kind != TargetKind::Mesh)
                throw ValidationError(tf + ".shapeColors", "needs a Shape or Mesh target");
            colorRaster(tf + ".shapeColors", t.shapeColors);
        }
        if (t.morphSource) {
            if (t.kind != TargetKind::Shape)
                throw ValidationError(tf + ".morphSource", "needs a Shape target (the morph ends on target.shape)");
            shape(tf + ".morphSource", *t.morphSource);
            if (t.morph.samples < kMinMorphSamples || t.morph.samples > kMaxMorphSamples)
                throw ValidationError(tf + ".morph.samples", "must be in [8, 4096] (got "
                                      + std::to_string(t.morph.samples) + ")");
            nonNegative(tf + ".morph.stretchWeight", t.morph.stretchWeight);
            nonNegative(tf + ".morph.bendWeight", t.morph.bendWeight);
        }
    }

    if (k.kind == KeyframeKind::Position || k.kind == KeyframeKind::Density)
        plausibility(f + ".plausibility", k.plausibility);

    if (k.kind == KeyframeKind::Attribute) {
        const auto& a = k.attributes;
        const std::string af = f + ".attributes";
        attributeTiming(af, a);
        if (a.color)
            color(af + ".color", *a.color);
        if (a.opacity) {
            finite(af + ".opacity", *a.opacity);
            if (*a.opacity < 0.0 || *a.opacity > 1.0)
                throw ValidationError(af + ".opacity", "must be in [0, 1]");
        }
        if (a.size)
            nonNegative(af + ".size", *a.size);
        if (a.velocity)
            finite(af + ".velocity", *a.velocity);
        for (std::size_t i = 0; i < a.particleColors.size(); ++i)
            if (!isColor(a.particleColors[i]))
                color(at(af + ".particleColors", i), a.particleColors[i]);
        if (!a.color && !a.opacity && !a.size && !a.velocity && a.particleColors.empty() && a.animations.empty())
            throw ValidationError(af, "sets nothing (give color, opacity, size, velocity or particleColors)");
    }

    if (k.kind == KeyframeKind::Density) {
        const auto& d = k.density;
        const std::string df = f + ".density";
        if (d.areas.empty())
            throw ValidationError(df + ".areas", "is empty");
        double fractions = 0.0;
        for (std::size_t i = 0; i < d.areas.size(); ++i) {
            const std::string a = at(df + ".areas", i);
            if (const auto& v = d.areas[i].volume)
                volume(a + ".volume", *v);
            else
                shape(a + ".shape", d.areas[i].shape);
            finite(a + ".z", d.areas[i].z);
            if (d.areas[i].count > kMaxParticles)
                throw ValidationError(a + ".count", "is absurd");
            finite(a + ".fraction", d.areas[i].fraction);
            if (d.areas[i].fraction < 0.0 || d.areas[i].fraction > 1.0)
                throw ValidationError(a + ".fraction", "must be in [0, 1]");
            if (d.areas[i].count == 0 && d.areas[i].fraction <= 0.0)
                throw ValidationError(a, "needs a count or a fraction > 0");
            if (d.areas[i].count == 0)
                fractions += d.areas[i].fraction;
        }
        if (fractions > 1.0 + 1e-9)
            throw ValidationError(df + ".areas", "fractions add up to more than 1 (" + num(fractions) + ")");
        if (d.maxDepth < 0 || d.maxDepth > 40)
            throw ValidationError(df + ".maxDepth", "must be in [0, 40]");
    }
    (void)index;
}

} // namespace

void World::validate(const SceneDef& def)
{
    if (def.grid.fps <= 0 || def.grid.fps > 1000)
        throw ValidationError("grid.fps", "must be in [1, 1000] (got " + std::to_string(def.grid.fps) + ")");
    if (def.grid.substeps <= 0 || def.grid.substeps > 1000)
        throw ValidationError("grid.substeps", "must be in [1, 1000] (got " + std::to_string(def.grid.substeps) + ")");
    const double h = def.grid.stepSeconds();

    std::set<std::uint32_t> ids;
    std::uint64_t total = 0;
    for (std::size_t i = 0; i < def.sources.size(); ++i) {
        const auto& s = def.sources[i];
        if (!ids.insert(s.id).second)
            throw ValidationError(at("sources", i) + ".id", "is used twice (" + std::to_string(s.id) + ")");
        source(at("sources", i), s, h);
        total += s.shape == SourceShape::Points ? s.points.size() : s.count;
        if (total > kMaxParticles)
            throw ValidationError(at("sources", i) + ".count", "brings the scene over "
                                  + std::to_string(kMaxParticles) + " particles");
    }
    std::set<std::uint32_t> forceIds;
    for (std::size_t i = 0; i < def.forces.size(); ++i) {
        if (!forceIds.insert(def.forces[i].id).second)
            throw ValidationError(at("forces", i) + ".id", "is used twice (" + std::to_string(def.forces[i].id) + ")");
        force(at("forces", i), def.forces[i], h);
    }
    if (def.keyframes.size() >= 65535)
        throw ValidationError("keyframes", "too many keyframes (" + std::to_string(def.keyframes.size()) + ")");
    std::set<std::uint32_t> keyIds;
    for (std::size_t i = 0; i < def.keyframes.size(); ++i) {
        if (!keyIds.insert(def.keyframes[i].id).second)
            throw ValidationError(at("keyframes", i) + ".id", "is used twice (" + std::to_string(def.keyframes[i].id) + ")");
        keyframe(at("keyframes", i), def.keyframes[i], def, i, ids);
    }
    std::set<std::uint32_t> obstacleIds;
    for (std::size_t i = 0; i < def.obstacles.size(); ++i) {
        if (!obstacleIds.insert(def.obstacles[i].id).second)
            throw ValidationError(at("obstacles", i) + ".id", "is used twice (" + std::to_string(def.obstacles[i].id) + ")");
        obstacle(at("obstacles", i), def.obstacles[i]);
    }
}

} // namespace ks::sim
