#include "document/fields/keyframe_fields.h"
#include "sim/weight.h"

#include "document/fields/common_fields.h"
#include "document/fields/field_json.h"
#include "document/fields/field_lists.h"
#include "document/scene_enums.h"
#include "sim/def_limits.h"

#include <algorithm>
#include <array>

namespace ks::doc::keyframe_fields {

namespace {

using K = Keyframe;
using sim::KeyframeKind;

bool driving(const K& k)
{
    return k.kind == KeyframeKind::Position || k.kind == KeyframeKind::Density;
}
bool position(const K& k)
{
    return k.kind == KeyframeKind::Position;
}
bool attribute(const K& k)
{
    return k.kind == KeyframeKind::Attribute;
}
bool bezierEasing(const K& k)
{
    return attribute(k) && k.attributes.easing.curve == sim::EasingCurve::Bezier;
}
bool density(const K& k)
{
    return k.kind == KeyframeKind::Density;
}
bool targetIs(const K& k, TargetKind t)
{
    return position(k) && k.target.kind == t;
}
bool shapeTarget(const K& k)
{
    return targetIs(k, TargetKind::Shape) || targetIs(k, TargetKind::Image);
}
bool selecting(const K& k, sim::SelectionMode m)
{
    return k.selection.mode == m;
}
bool inRegion(const K& k)
{
    return selecting(k, sim::SelectionMode::Region);
}

constexpr const char* kSelection = "Selection";
constexpr const char* kTarget = "Target";
constexpr const char* kMotion = "Forces on the way";
constexpr const char* kHold = "Hold and release";
constexpr const char* kAttributes = "Attributes";
constexpr const char* kDensity = "Density";
constexpr const char* kPlausibility = "Plausibility";

} // namespace

constinit const Field<K> kind = member<K, &K::kind>(
    {.key = keys::kind, .label = "Kind",
     .help = "Position moves particles onto a target, attribute changes their colour, size or speed, density "
         "moves counts into areas; chosen when it is added.",
     .type = FieldType::Enum,
     .options = enumOptions<sim::KeyframeKind, keyframeKindNames>, .required = true, .fixed = true});
constinit const Field<K> activation = member<K, &K::activation>(
    {.key = "activation", .label = "Activation",
     .help = "The frame at which the keyframe starts steering its particles.",
     .type = FieldType::Frames, .unit = "frames", .required = true});
constinit const Field<K> arrival = member<K, &K::arrival>(
    {.key = "arrival", .label = "Arrival",
     .help = "The frame at which the particles are exactly on their targets (or at their new values).",
     .type = FieldType::Frames, .unit = "frames", .required = true});
constinit const Field<K> holdDuration = member<K, &K::hold, &Hold::durationFrames>(
    {.key = "hold.durationFrames", .label = "Hold for",
     .help = "How many frames the particles stay formed after arrival before they are let go.",
     .type = FieldType::Frames, .unit = "frames",
     .section = kHold},
    driving);
constinit const Field<K> selectionGroup = member<K, &K::selection, &sim::SelectionDef::group>(
    {.key = "selection.group", .label = "Particles of source",
     .help = "Only particles born from this source are steered.",
     .type = FieldType::SourceRef, .lo = 0,
     .hi = kMaxId, .section = kSelection},
    [](const K& k) { return selecting(k, sim::SelectionMode::Group); });
constinit const Field<K> targetShape = member<K, &K::target, &Target::shape>(
    {.key = "target.shape", .label = "Target shape",
     .help = "The shape the particles form.",
     .type = FieldType::ShapeRef, .lo = 0, .hi = kMaxId,
     .required = true, .section = kTarget},
    shapeTarget);
constinit const Field<K> targetMorphFrom = member<K, &K::target, &Target::morphFrom>(
    {.key = "target.morphFrom", .label = "Morph from shape",
     .help = "The particles travel inside an outline that changes from this shape into the target; none: "
         "they fly straight.",
     .type = FieldType::ShapeRef, .lo = 0, .hi = kMaxId,
     .optional = true, .section = kTarget},
    [](const K& k) { return targetIs(k, TargetKind::Shape); });
constinit const Field<K> targetColorsFromShape = member<K, &K::target, &Target::colorsFromShape>(
    {.key = "target.colorsFromShape", .label = "Colours from the SVG",
     .help = "On: each particle takes the colour the SVG is drawn with where it lands.",
     .type = FieldType::Bool, .section = kTarget},
    [](const K& k) { return targetIs(k, TargetKind::Shape); });
constinit const Field<K> colorsFromImage = member<K, &K::colorsFromImage>(
    {.key = "attributes.colorsFromImage", .label = "Colours from image",
     .help = "Each particle takes the colour of its pixel in this image shape.",
     .type = FieldType::ShapeRef, .lo = 0,
     .hi = kMaxId, .optional = true, .section = kAttributes},
    attribute);

namespace {

using DA = DensityArea;

bool areaIs(const DA& a, AreaKind kind)
{
    return a.kind == kind;
}

bool shapeArea(const DA& a)
{
    return areaIs(a, AreaKind::Shape);
}

} // namespace

constinit const Field<DA> areaKind = member<DA, &DA::kind>(
    {.key = keys::kind, .label = "Area kind",
     .help = "What the area is: a shape, a box or a sphere; chosen when the area is added.",
     .type = FieldType::Enum, .options = enumOptions<AreaKind, areaKindNames>,
     .fixed = true});
constinit const Field<DA> areaShape = member<DA, &DA::shape>(
    {.key = keys::shape, .label = "Area shape",
     .help = "The shape whose area (or closed mesh volume) receives these particles.",
     .type = FieldType::ShapeRef, .lo = 0, .hi = kMaxId, .required = true,
     .strict = true},
    shapeArea);

namespace {

constinit const Field<DA> areaZ = member<DA, &DA::z>({.key = "z", .label = "Depth (z)",
                                                      .help = "How far toward the viewer the flat area lies.",
                                                      .unit = "u", .strict = true},
                                                     shapeArea);
constinit const Field<DA> areaCenter = member<DA, &DA::center>(
    {.key = keys::center, .label = "Centre",
     .help = "The middle of the box or sphere.",
     .type = FieldType::Vec3, .unit = "u", .strict = true},
    [](const DA& a) { return !shapeArea(a); });
constinit const Field<DA> areaHalfExtents = member<DA, &DA::halfExtents>(
    {.key = keys::halfExtents, .label = "Half size",
     .help = "Half the width, height and depth of the box.",
     .type = FieldType::Vec3, .unit = "u", .lo = 0, .loOpen = true,
     .strict = true},
    [](const DA& a) { return areaIs(a, AreaKind::Box); });
constinit const Field<DA> areaRadius = member<DA, &DA::radius>(
    {.key = keys::radius, .label = "Radius",
     .help = "The size of the sphere.",
     .unit = "u", .lo = 0, .loOpen = true, .strict = true},
    [](const DA& a) { return areaIs(a, AreaKind::Sphere); });
constinit const Field<DA> areaCount = member<DA, &DA::count>(
    {.key = keys::count, .label = "Particles",
     .help = "Exactly this many of the selected particles go to this area; 0 uses the share instead.",
     .type = FieldType::Integer, .lo = 0, .hi = kMaxParticles});
constinit const Field<DA> areaFraction = member<DA, &DA::fraction>(
    {.key = "fraction", .label = "Share of the selection",
     .help = "This part of the selected particles goes to this area (0.5 = half), when no count is set.",
     .lo = 0, .hi = 1});
const Field<DA>* const kAreaFields[] = {&areaKind,   &areaShape,       &areaZ,      &areaCenter,
                                        &areaHalfExtents, &areaRadius, &areaCount, &areaFraction};

} // namespace

constinit const Field<K> densityAreas = [] {
    Field<K> f{{.key = "density.areas", .label = "Target areas",
                .help = "Where the particles go, and how many into each area.",
                .type = FieldType::Custom, .required = true,
                .section = kDensity}};
    f.applies = density;
    f.read = [](K& k, const QJsonValue& json, const QString& path) {
        if (!json.isArray())
            throw DocumentError(path, QStringLiteral("must be an array"));
        const QJsonArray a = json.toArray();
        if (a.size() > kMaxItems)
            throw DocumentError(path, QStringLiteral("has too many areas (%1 > %2)").arg(a.size()).arg(kMaxItems));
        k.density.areas.clear();
        for (qsizetype i = 0; i < a.size(); ++i) {
            const QString ap = pathAt(path, i);
            if (!a[i].isObject())
                throw DocumentError(ap, QStringLiteral("must be an object"));
            DensityArea area;
            readFields(areaFields(), a[i].toObject(), ap, FieldContext{}, area);
            k.density.areas.push_back(area);
        }
    };
    f.write = [](const K& k) -> QJsonValue {
        if (k.density.areas.empty())
            return QJsonValue::Undefined;
        QJsonArray a;
        for (const DensityArea& area : k.density.areas)
            a.append(writeFields(areaFields(), area));
        return a;
    };
    return f;
}();

namespace {

using sim::SelectionDef;
using sim::PlausibilityDef;

// --- general ---
constinit const Field<K> id = member<K, &K::id>(
    kIdInfo);

} // namespace

constinit const Field<K> name = member<K, &K::name>(kNameInfo);
constinit const Field<K> enabled = member<K, &K::enabled>(
    kEnabledInfo);

namespace {

constinit const Field<K> rMin = member<K, &K::rMin>(
    {.key = "rMin", .label = "Least force share (r min)",
     .help = "Each particle feels a random share of the forces on the way, never less than this: higher "
         "keeps paths closer to free flight.",
     .lo = 0, .hi = sim::kRMinEnd, .hiOpen = true, .section = kMotion, .advanced = true},
    driving);
constinit const Field<K> arriveAtRest = member<K, &K::arriveAtRest>(
    {.key = "arriveAtRest", .label = "Arrive at rest",
     .help = "On: particles also come to a stop exactly at arrival instead of arriving at speed.",
     .type = FieldType::Bool, .section = kMotion}, driving);
constinit const Field<K> weightFunction = [] {
    Field<K> f = member<K, &K::weight, &sim::WeightDef::function>(
        {.key = "weight.function", .label = "Force weight",
         .help = "How the forces fade while the keyframe takes over: linear, ease in and out, a constant, or "
             "your own curve.",
         .type = FieldType::Enum,
         .options = enumOptions<sim::WeightFunction, weightNames>, .section = kMotion});
    // Choosing Curve without samples starts from the weight the keyframe had (9 samples of it), so
    // the curve is there to be shaped instead of refused for having none.
    f.set = [](K& k, const FieldValue& v) {
        const auto function = static_cast<sim::WeightFunction>(std::get<std::int64_t>(v));
        if (function == sim::WeightFunction::Curve && k.weight.curve.size() < 2) {
            std::vector<double> samples;
            for (int i = 0; i <= 8; ++i)
                samples.push_back(i == 8 ? 0.0 : std::clamp(sim::weightAt(k.weight, i / 8.0), 0.0, 1.0));
            k.weight.curve = samples;
        }
        k.weight.function = function;
    };
    return f;
}();
constinit const Field<K> weightValue = member<K, &K::weight, &sim::WeightDef::value>(
    {.key = "weight.value", .label = "Constant weight",
     .help = "How much of the forces the particles keep feeling until arrival: 1 all, 0 none.",
     .lo = 0, .hi = 1, .section = kMotion},
    [](const K& k) { return k.weight.function == sim::WeightFunction::Constant; });
constinit const Field<K> weightCurve = member<K, &K::weight, &sim::WeightDef::curve>(
    {.key = "weight.curve", .label = "Weight curve",
     .help = "How much of the forces the particles feel, from activation to arrival, as evenly spaced values "
         "from 0 to 1.",
     .type = FieldType::Curve, .lo = 0, .hi = 1,
     .section = kMotion},
    [](const K& k) { return k.weight.function == sim::WeightFunction::Curve; });

// --- selection ---
constinit const Field<K> selectionMode = member<K, &K::selection, &SelectionDef::mode>(
    {.key = "selection.mode", .label = "Select",
     .help = "Which particles this keyframe steers: all, a share, a count, an id range, those in a region, "
         "or those of one source.",
     .type = FieldType::Enum,
     .options = enumOptions<sim::SelectionMode, selectionModeNames>, .section = kSelection});
constinit const Field<K> selectionFraction = member<K, &K::selection, &SelectionDef::fraction>(
    {.key = "selection.fraction", .label = "Share of particles",
     .help = "Steers only this part of the chosen particles, picked at random (1 = all of them).",
     .lo = 0, .hi = 1, .section = kSelection},
    [](const K& k) { return !selecting(k, sim::SelectionMode::Count); });
constinit const Field<K> selectionCount = member<K, &K::selection, &SelectionDef::count>(
    {.key = "selection.count", .label = "Particle count",
     .help = "Steers exactly this many particles, picked at random.",
     .type = FieldType::Integer, .lo = 0,
     .hi = kMaxParticles, .section = kSelection},
    [](const K& k) { return selecting(k, sim::SelectionMode::Count); });
constinit const Field<K> selectionIdFirst = member<K, &K::selection, &SelectionDef::idFirst>(
    {.key = "selection.idFirst", .label = "First particle id",
     .help = "The lowest particle number steered (particles are numbered in the order they are born).",
     .type = FieldType::Integer, .lo = 0, .hi = kMaxId,
     .section = kSelection},
    [](const K& k) { return selecting(k, sim::SelectionMode::IdRange); });
constinit const Field<K> selectionIdLast = member<K, &K::selection, &SelectionDef::idLast>(
    {.key = "selection.idLast", .label = "Last particle id",
     .help = "The highest particle number steered.",
     .type = FieldType::Integer, .lo = 0, .hi = kMaxId,
     .section = kSelection},
    [](const K& k) { return selecting(k, sim::SelectionMode::IdRange); });
constinit const Field<K> regionKind = member<K, &K::selection, &SelectionDef::region, &sim::RegionDef::kind>(
    {.key = "selection.region.kind", .label = "Region",
     .help = "The kind of region: particles inside it at activation are steered.",
     .type = FieldType::Enum,
     .options = enumOptions<sim::RegionKind, regionKindNames>, .section = kSelection},
    inRegion);
constinit const Field<K> regionCenter = member<K, &K::selection, &SelectionDef::region, &sim::RegionDef::center>(
    {.key = "selection.region.center", .label = "Region centre",
     .help = "The middle of the selection region.",
     .type = FieldType::Vec3, .unit = "u",
     .section = kSelection},
    [](const K& k) { return inRegion(k) && k.selection.region.kind != sim::RegionKind::Everywhere; });
constinit const Field<K> regionRadius = member<K, &K::selection, &SelectionDef::region, &sim::RegionDef::radius>(
    {.key = "selection.region.radius", .label = "Region radius",
     .help = "The size of the selecting sphere.",
     .unit = "u", .lo = 0, .section = kSelection},
    [](const K& k) { return inRegion(k) && k.selection.region.kind == sim::RegionKind::Sphere; });
constinit const Field<K> regionHalfExtents =
    member<K, &K::selection, &SelectionDef::region, &sim::RegionDef::halfExtents>(
        {.key = "selection.region.halfExtents", .label = "Region half size",
         .help = "Half the width, height and depth of the selecting box.",
         .type = FieldType::Vec3, .unit = "u",
         .lo = 0, .section = kSelection},
        [](const K& k) { return inRegion(k) && k.selection.region.kind == sim::RegionKind::Box; });
constinit const Field<K> regionInvert = member<K, &K::selection, &SelectionDef::region, &sim::RegionDef::invert>(
    {.key = "selection.region.invert", .label = "Outside the region",
     .help = "On: steers the particles outside the region instead.",
     .type = FieldType::Bool,
     .section = kSelection},
    inRegion);
constinit const Field<K> selectionSeed = member<K, &K::selection, &SelectionDef::seed>(
    {.key = "selection.seed", .label = "Selection seed",
     .help = "Picks another random set of particles of the same size.",
     .type = FieldType::Integer, .lo = 0, .hi = kMaxSeed,
     .section = kSelection});

// --- target (position keyframes) ---
constinit const Field<K> targetKind = member<K, &K::target, &Target::kind>(
    {.key = "target.kind", .label = "Target",
     .help = "What the particles form: a shape, an image, a list of points, or where they were at an earlier "
         "frame.",
     .type = FieldType::Enum,
     .options = enumOptions<TargetKind, targetKindNames>, .required = true, .section = kTarget},
    position);
constinit const Field<K> targetPoints = [] {
    Field<K> f{{.key = "target.points", .label = "Target points",
                .help = "The destinations, one per particle.",
                .type = FieldType::Custom, .section = kTarget}};
    f.applies = [](const K& k) { return targetIs(k, TargetKind::Points); };
    f.read = [](K& k, const QJsonValue& json, const QString& path) { k.target.points = field_lists::readPoints(json, path); };
    f.write = [](const K& k) { return field_lists::write(k.target.points); };
    return f;
}();
constinit const Field<K> targetColors = [] {
    Field<K> f{{.key = "target.colors", .label = "Target colours",
                .help = "One colour per destination point, reached at arrival.",
                .type = FieldType::Custom, .section = kTarget}};
    f.applies = [](const K& k) { return targetIs(k, TargetKind::Points); };
    f.read = [](K& k, const QJsonValue& json, const QString& path) { k.target.colors = field_lists::readColors(json, path); };
    f.write = [](const K& k) { return field_lists::write(k.target.colors); };
    return f;
}();
constinit const Field<K> targetPairing = member<K, &K::target, &Target::pairing>(
    {.key = "target.pairing", .label = "Pairing",
     .help = "In order sends particle k to point k; assign lets each particle take a nearby point.",
     .type = FieldType::Enum,
     .options = enumOptions<sim::PointPairing, pairingNames>, .section = kTarget},
    [](const K& k) { return targetIs(k, TargetKind::Points); });
} // namespace

constinit const Field<K> targetSnapshotFrame = member<K, &K::target, &Target::snapshotFrame>(
    {.key = "target.snapshotFrame", .label = "Snapshot at",
     .help = "The particles go back to where they were at this frame.",
     .type = FieldType::Frames, .unit = "frames",
     .section = kTarget},
    [](const K& k) { return targetIs(k, TargetKind::Snapshot); });

namespace {

constinit const Field<K> targetZ = member<K, &K::target, &Target::z>(
    {.key = "target.z", .label = "Target depth (z)",
     .help = "How far toward the viewer the flat target lies.",
     .unit = "u", .section = kTarget}, shapeTarget);
constinit const Field<K> targetSampling = member<K, &K::target, &Target::sampling>(
    {.key = "target.sampling", .label = "Fill",
     .help = "How destinations are spread over the shape: uniform random, or blue noise for an even, "
         "grain-free fill.",
     .type = FieldType::Enum,
     .options = enumOptions<geometry::SamplingMethod, samplingNames>, .section = kTarget},
    [](const K& k) { return targetIs(k, TargetKind::Shape); });
constinit const Field<K> targetAssignment = member<K, &K::target, &Target::assignment>(
    {.key = "target.assignment", .label = "Who goes where",
     .help = "Random pairs particles with destinations at random; least travel sends each to a nearby one, "
         "for calmer paths.",
     .type = FieldType::Enum,
     .options = enumOptions<geometry::AssignmentMethod, assignmentNames>, .section = kTarget},
    [](const K& k) {
        return shapeTarget(k) || (targetIs(k, TargetKind::Points) && k.target.pairing == sim::PointPairing::Assign);
    });
bool morphing(const K& k)
{
    return targetIs(k, TargetKind::Shape) && k.target.morphFrom.has_value();
}
constinit const Field<K> morphSamples = member<K, &K::target, &Target::morph, &geometry::MorphDef::samples>(
    {.key = "target.morph.samples", .label = "Morph samples",
     .help = "Points per outline used to match the two shapes in the morph: more follow fine detail, slower.",
     .type = FieldType::Integer, .unit = "per ring",
     .lo = sim::kMinMorphSamples, .hi = sim::kMaxMorphSamples, .section = kTarget, .advanced = true},
    morphing);
constinit const Field<K> morphStretch = member<K, &K::target, &Target::morph, &geometry::MorphDef::stretchWeight>(
    {.key = "target.morph.stretchWeight", .label = "Morph stretch weight",
     .help = "How much the morph avoids stretching the outline when matching the two shapes.",
     .lo = 0, .section = kTarget, .advanced = true}, morphing);
constinit const Field<K> morphBend = member<K, &K::target, &Target::morph, &geometry::MorphDef::bendWeight>(
    {.key = "target.morph.bendWeight", .label = "Morph bend weight",
     .help = "How much the morph avoids bending corners when matching the two shapes.",
     .lo = 0, .section = kTarget, .advanced = true}, morphing);

// --- hold and release ---
constinit const Field<K> holdStiffness = member<K, &K::hold, &Hold::stiffness>(
    {.key = "hold.stiffness", .label = "Hold stiffness",
     .help = "How firmly particles are held on their destinations during the hold: higher wobbles less.",
     .unit = "1/s²", .lo = 1e-6, .hi = 1e6, .section = kHold},
    driving);
constinit const Field<K> holdJitter = member<K, &K::hold, &Hold::jitter>(
    {.key = "hold.jitter", .label = "Hold jitter",
     .help = "A little random motion during the hold, so the formed shape looks alive.",
     .unit = "u/s²", .lo = 0, .section = kHold}, driving);
constinit const Field<K> releaseKick = member<K, &K::release, &sim::ReleaseDef::kick>(
    {.key = "release.kick", .label = "Release kick",
     .help = "A speed added to every particle when it is let go.",
     .type = FieldType::Vec3, .unit = "u/s", .section = kHold},
    driving);
constinit const Field<K> releaseKickJitter = member<K, &K::release, &sim::ReleaseDef::kickJitter>(
    {.key = "release.kickJitter", .label = "Kick jitter",
     .help = "Random speed added to each particle when it is let go, up to this much.",
     .unit = "u/s", .lo = 0, .section = kHold}, driving);

} // namespace

// --- attributes ---
constinit const Field<K> attrColor = member<K, &K::attributes, &sim::AttributeDef::color>(
    {.key = "attributes.color", .label = "Colour",
     .help = "The colour the particles have at arrival, blended in from activation.",
     .type = FieldType::Color, .lo = 0, .hi = 1, .optional = true,
     .section = kAttributes, .animatable = true},
    attribute);
constinit const Field<K> attrOpacity = member<K, &K::attributes, &sim::AttributeDef::opacity>(
    {.key = "attributes.opacity", .label = "Opacity",
     .help = "How opaque the particles are at arrival (0 invisible, 1 fully), blended in from activation.",
     .lo = 0, .hi = 1, .optional = true, .section = kAttributes, .animatable = true},
    attribute);
constinit const Field<K> attrSize = member<K, &K::attributes, &sim::AttributeDef::size>(
    {.key = "attributes.size", .label = "Particle size",
     .help = "How big the particles are drawn at arrival, blended in from activation.",
     .unit = "u", .lo = 0, .optional = true,
     .section = kAttributes, .animatable = true},
    attribute);
constinit const Field<K> attrVelocity = member<K, &K::attributes, &sim::AttributeDef::velocity>(
    {.key = "attributes.velocity", .label = "Velocity",
     .help = "The speed and direction the particles have at arrival, blended in from activation.",
     .type = FieldType::Vec3, .unit = "u/s", .optional = true,
     .section = kAttributes, .animatable = true},
    attribute);

namespace {

constinit const Field<K> attrEasing = member<K, &K::attributes, &sim::AttributeDef::easing, &sim::EasingDef::curve>(
    {.key = "attributes.easing.curve", .label = "Easing",
     .help = "How the attributes travel from activation to arrival: evenly, starting slowly, arriving slowly, "
         "both, held until arrival, or along your own curve.",
     .type = FieldType::Enum, .options = enumOptions<sim::EasingCurve, easingCurveNames>, .section = kAttributes},
    attribute);
constinit const Field<K> attrEasingOut = member<K, &K::attributes, &sim::AttributeDef::easing, &sim::EasingDef::out>(
    {.key = "attributes.easing.out", .label = "Easing start handle",
     .help = "The curve's first handle (time, progress), each 0 to 1: a low progress starts the change slowly.",
     .type = FieldType::Vec2, .lo = 0, .hi = 1, .section = kAttributes},
    bezierEasing);
constinit const Field<K> attrEasingIn = member<K, &K::attributes, &sim::AttributeDef::easing, &sim::EasingDef::in>(
    {.key = "attributes.easing.in", .label = "Easing end handle",
     .help = "The curve's second handle (time, progress), each 0 to 1: a progress near 1 arrives slowly.",
     .type = FieldType::Vec2, .lo = 0, .hi = 1, .section = kAttributes},
    bezierEasing);
constinit const Field<K> attrParticleColors = [] {
    Field<K> f{{.key = "attributes.particleColors", .label = "Per-particle colours",
                .help = "A colour for each selected particle, in order, reached at arrival.",
                .type = FieldType::Custom,
                .section = kAttributes}};
    f.applies = attribute;
    f.read = [](K& k, const QJsonValue& json, const QString& path) {
        k.attributes.particleColors = field_lists::readColors(json, path);
    };
    f.write = [](const K& k) { return field_lists::write(k.attributes.particleColors); };
    return f;
}();

// --- density ---
constinit const Field<K> densityMethod = member<K, &K::density, &Density::method>(
    {.key = "density.method", .label = "Planning",
     .help = "Centre of mass moves groups of particles together and refines them on the way; random "
         "destination sends each particle to its own point.",
     .type = FieldType::Enum,
     .options = enumOptions<sim::DensityMethod, densityMethodNames>, .section = kDensity},
    density);
constinit const Field<K> densityMaxDepth = member<K, &K::density, &Density::maxDepth>(
    {.key = "density.maxDepth", .label = "Refinement depth",
     .help = "How many times groups are split on the way: more gives a finer spread at arrival.",
     .type = FieldType::Integer, .lo = 0, .hi = 40,
     .section = kDensity, .advanced = true},
    density);

// --- plausibility (paper §6); window and cadence count simulation steps ---
template <auto M>
constexpr Field<K> plausibility(FieldInfo info)
{
    info.section = kPlausibility;
    return member<K, &K::plausibility, M>(info, driving);
}
constinit const Field<K> plEnabled = plausibility<&PlausibilityDef::enabled>(
    {.key = "plausibility.enabled", .label = "Test plausibility",
     .help = "On: tries several paths per particle and keeps the most natural-looking one (slower to "
         "simulate).",
     .type = FieldType::Bool});
constinit const Field<K> plWindow = plausibility<&PlausibilityDef::window>(
    {.key = "plausibility.window", .label = "Look ahead",
     .help = "How far ahead each tried path is simulated; 0 looks all the way to arrival.",
     .type = FieldType::Integer,
     .unit = "steps (0 = to arrival)", .lo = 0, .hi = kMaxPlausibilityWindow, .advanced = true});
constinit const Field<K> plCadence = plausibility<&PlausibilityDef::cadence>(
    {.key = "plausibility.cadence", .label = "Re-evaluate every",
     .help = "How often paths are tried again: larger is cheaper and coarser.",
     .type = FieldType::Integer, .unit = "steps",
     .lo = 1, .hi = kMaxSteps, .advanced = true});
constinit const Field<K> plAttempts = plausibility<&PlausibilityDef::maxAttempts>(
    {.key = "plausibility.maxAttempts", .label = "Candidates",
     .help = "How many paths are tried each time.",
     .type = FieldType::Integer,
     .unit = "per evaluation", .lo = 1, .hi = sim::kMaxPlausibilityAttempts, .advanced = true});
constinit const Field<K> plThreshold = plausibility<&PlausibilityDef::threshold>(
    {.key = "plausibility.threshold", .label = "Replace when g ratio above",
     .help = "A new path replaces the current one when it scores this many times better.",
     .lo = 0, .loOpen = true, .advanced = true});
constinit const Field<K> plLevel = plausibility<&PlausibilityDef::level>(
    {.key = "plausibility.level", .label = "Good enough at g",
     .help = "Stops trying paths once the current one scores this well (1 = perfect).",
     .lo = 0, .hi = 1, .loOpen = true, .advanced = true});
constinit const Field<K> plSigmaD = plausibility<&PlausibilityDef::sigmaD>(
    {.key = "plausibility.sigmaD", .label = "Distance tolerance σd",
     .help = "How far from its destination a tried path may end and still score well, as a share of the "
         "target's size.",
     .unit = "of target size", .lo = 0,
     .loOpen = true, .advanced = true});
constinit const Field<K> plK = plausibility<&PlausibilityDef::k>(
    {.key = "plausibility.k", .label = "Stay near the morph (k)",
     .help = "How strongly paths that leave the morphing outline are penalised.",
     .lo = 0, .advanced = true});
constinit const Field<K> plC = plausibility<&PlausibilityDef::c>(
    {.key = "plausibility.c", .label = "Smoothness weight (c)",
     .help = "How strongly paths with sudden changes of speed are penalised.",
     .lo = 0, .advanced = true});
constinit const Field<K> plViability = plausibility<&PlausibilityDef::viability>(
    {.key = "plausibility.viability", .label = "Avoid obstacles (hc)",
     .help = "On: a tried path that goes through an obstacle is rejected.",
     .type = FieldType::Bool});
constinit const Field<K> plDetour = plausibility<&PlausibilityDef::detour>(
    {.key = "plausibility.detour", .label = "Detour",
     .help = "Extra random push given to each tried path, for more varied paths to choose from.",
     .unit = "u/s²", .lo = 0, .advanced = true});

const Field<K>* const kFields[] = {
    &id, &kind, &name, &enabled, &activation, &arrival,
    &selectionMode, &selectionFraction, &selectionCount, &selectionIdFirst, &selectionIdLast, &selectionGroup,
    &regionKind, &regionCenter, &regionRadius, &regionHalfExtents, &regionInvert, &selectionSeed,
    &targetKind, &targetShape, &targetPoints, &targetColors, &targetPairing, &targetSnapshotFrame, &targetZ,
    &targetSampling, &targetAssignment, &targetMorphFrom, &targetColorsFromShape, &morphSamples, &morphStretch, &morphBend,
    &attrColor, &attrOpacity, &attrSize, &attrVelocity, &attrParticleColors, &colorsFromImage,
    &attrEasing, &attrEasingOut, &attrEasingIn,
    &densityAreas, &densityMethod, &densityMaxDepth,
    &weightFunction, &weightValue, &weightCurve, &rMin, &arriveAtRest,
    &holdDuration, &holdStiffness, &holdJitter, &releaseKick, &releaseKickJitter,
    &plEnabled, &plWindow, &plCadence, &plAttempts, &plThreshold, &plLevel, &plSigmaD, &plK, &plC, &plViability,
    &plDetour,
};

/// The group path of a field ("keyframes[2].attributes" for attributes.color).
QString groupPath(const QString& path, const Field<K>& f)
{
    const QString key = QString::fromLatin1(f.info.key);
    return doc::pathOf(path, key.left(key.lastIndexOf(QLatin1Char('.'))));
}

} // namespace

std::span<const Field<Keyframe>* const> all()
{
    return kFields;
}

std::span<const Field<DensityArea>* const> areaFields()
{
    return kAreaFields;
}

Keyframe read(const QJsonObject& json, const QString& path, const Settings& settings)
{
    Keyframe k;
    readFields(all(), json, path, FieldContext{settings.substeps}, k);
    // Choosing Curve in the editor starts it from the keyframe's weight (weightFunction's setter);
    // a file saying "curve" gives its own samples, it is not read with made-up ones.
    if (k.weight.function == sim::WeightFunction::Curve
        && json.value(QLatin1String("weight")).toObject().value(QLatin1String("curve")).isUndefined())
        throw DocumentError(pathOf(path, weightCurve.info), QStringLiteral("is missing (a curve weight needs at least 2 samples)"));
    check(k, path, settings);
    return k;
}

QJsonObject write(const Keyframe& k)
{
    return writeFields(all(), k);
}

void check(const Keyframe& k, const QString& path, const Settings& settings)
{
    checkFields(all(), k, path, FieldContext{settings.substeps});
    if (k.arrival <= k.activation)
        throw DocumentError(pathOf(path, arrival.info), QStringLiteral("must be after activation"));
    if (k.weight.function == sim::WeightFunction::Curve && k.weight.curve.size() < 2)
        throw DocumentError(pathOf(path, weightCurve.info), QStringLiteral("needs at least 2 samples"));
    if (k.selection.idLast < k.selection.idFirst)
        throw DocumentError(pathOf(path, selectionIdLast.info), QStringLiteral("must not be below the first id"));
    if (position(k)) {
        const Target& t = k.target;
        if (t.kind == TargetKind::Points && t.points.empty())
            throw DocumentError(pathOf(path, targetPoints.info), QStringLiteral("is empty"));
        if (!t.colors.empty() && t.colors.size() != t.points.size())
            throw DocumentError(pathOf(path, targetColors.info),
                                QStringLiteral("must be empty or have one colour per point (%1)").arg(t.points.size()));
        if (t.kind == TargetKind::Snapshot && t.snapshotFrame > k.activation)
            throw DocumentError(pathOf(path, targetSnapshotFrame.info), QStringLiteral("must be at or before activation"));
        if (t.morphFrom && t.kind != TargetKind::Shape)
            throw DocumentError(pathOf(path, targetMorphFrom.info), QStringLiteral("needs a target of kind \"shape\""));
    }
    if (attribute(k)) {
        const sim::AttributeDef& a = k.attributes;
        if (!a.color && !a.opacity && !a.size && !a.velocity && a.particleColors.empty() && !k.colorsFromImage)
            throw DocumentError(groupPath(path, attrColor),
                                QStringLiteral("sets nothing (give a colour, an opacity, a size, a velocity or "
                                               "colours from an image)"));
    }
    if (density(k)) {
        const QString areasPath = pathOf(path, densityAreas.info);
        if (k.density.areas.empty())
            throw DocumentError(areasPath, QStringLiteral("is empty"));
        double fractions = 0.0;
        for (std::size_t i = 0; i < k.density.areas.size(); ++i) {
            const DensityArea& a = k.density.areas[i];
            const QString ap = pathAt(areasPath, static_cast<qsizetype>(i));
            checkFields(areaFields(), a, ap, FieldContext{});
            if (a.count == 0 && !(a.fraction > 0.0))
                throw DocumentError(ap, QStringLiteral("needs a count or a fraction > 0"));
            fractions += a.count == 0 ? a.fraction : 0.0;
        }
        if (fractions > 1.0 + 1e-9)
            throw DocumentError(areasPath, QStringLiteral("fractions add up to more than 1 (%1)").arg(fractions));
    }
}

} // namespace ks::doc::keyframe_fields
