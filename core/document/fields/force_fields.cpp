#include "document/fields/force_fields.h"

#include "document/fields/common_fields.h"
#include "document/fields/field_json.h"
#include "document/scene_enums.h"
#include "sim/def_limits.h"

namespace ks::doc::force_fields {

namespace {

using F = Force;
using D = sim::ForceDef;
using sim::ForceKind;

constexpr const char* kForce = "Force";
constexpr const char* kRegion = "Region";
constexpr const char* kTime = "Time";

template <ForceKind... Kinds>
bool is(const F& f)
{
    return ((f.def.kind == Kinds) || ...);
}
bool regional(const F& f)
{
    return f.def.region.kind != sim::RegionKind::Everywhere;
}

} // namespace

constinit const Field<F> startFrame = member<F, &F::startFrame>(
    {.key = keys::startFrame, .label = "Start",
     .help = "The frame from which the force acts.",
     .type = FieldType::Frames, .unit = "frames", .section = kTime});
constinit const Field<F> endFrame = member<F, &F::endFrame>(
    {.key = "endFrame", .label = "End",
     .help = "The frame at which the force stops; unset, it acts to the end of the shot.",
     .type = FieldType::Frames, .unit = "frames", .optional = true,
     .section = kTime});

namespace {

constinit const Field<F> id = member<F, &F::def, &D::id>(
    kIdInfo);
constinit const Field<F> kind = member<F, &F::def, &D::kind>(
    {.key = keys::kind, .label = "Kind",
     .help = "What the force does (gravity, wind, drag, turbulence, vortex, attractor or buoyancy); chosen "
         "when it is added.",
     .type = FieldType::Enum, .options = enumOptions<sim::ForceKind, forceKindNames>,
     .required = true, .fixed = true});

} // namespace

constinit const Field<F> name = member<F, &F::def, &D::name>(kNameInfo);
constinit const Field<F> enabled = member<F, &F::def, &D::enabled>(
    kEnabledInfo);

constinit const Field<F> strength = member<F, &F::def, &D::strength>(
    {.key = "strength", .label = "Strength",
     .help = "How hard the force pushes (an acceleration); negative pushes the other way.",
     .unit = "u/s²", .section = kForce, .animatable = true});
constinit const Field<F> direction = member<F, &F::def, &D::direction>(
    {.key = keys::direction, .label = "Direction",
     .help = "The direction the force pushes in.",
     .type = FieldType::Vec3, .section = kForce, .animatable = true},
    is<ForceKind::Gravity, ForceKind::Wind, ForceKind::Buoyancy>);
namespace {

constinit const Field<F> center = member<F, &F::def, &D::center>(
    {.key = keys::center, .label = "Centre",
     .help = "The point the force turns around or pulls toward.",
     .type = FieldType::Vec3, .unit = "u", .section = kForce},
    is<ForceKind::Vortex, ForceKind::Attractor>);
constinit const Field<F> axis = member<F, &F::def, &D::axis>(
    {.key = "axis", .label = "Axis",
     .help = "The line particles swirl around; its direction sets which way they turn.",
     .type = FieldType::Vec3, .section = kForce}, is<ForceKind::Vortex>);
} // namespace

constinit const Field<F> falloff = member<F, &F::def, &D::falloff>(
    {.key = "falloff", .label = "Softening",
     .help = "Close to the centre the force stays finite: larger makes the core wider and gentler.",
     .unit = "u", .lo = 1e-9, .section = kForce, .animatable = true},
    is<ForceKind::Vortex, ForceKind::Attractor>);
namespace {

constinit const Field<F> linear = member<F, &F::def, &D::linear>(
    {.key = "linear", .label = "Linear drag",
     .help = "Slows particles in proportion to their speed through the air: higher stops them sooner.",
     .unit = "1/s", .lo = 0, .section = kForce}, is<ForceKind::Drag>);
constinit const Field<F> quadratic = member<F, &F::def, &D::quadratic>(
    {.key = "quadratic", .label = "Quadratic drag",
     .help = "Slows fast particles much more than slow ones (air resistance that grows with the square of "
         "speed).",
     .unit = "1/u", .lo = 0, .section = kForce}, is<ForceKind::Drag>);
constinit const Field<F> velocity = member<F, &F::def, &D::velocity>(
    {.key = keys::velocity, .label = "Air velocity",
     .help = "The speed of the air the drag works against: particles are pulled along with it.",
     .type = FieldType::Vec3, .unit = "u/s", .section = kForce},
    is<ForceKind::Drag>);
} // namespace

constinit const Field<F> frequency = member<F, &F::def, &D::frequency>(
    {.key = "frequency", .label = "Frequency",
     .help = "How small the swirls are: higher gives smaller, busier eddies.",
     .unit = "1/u", .lo = 0, .section = kForce, .animatable = true}, is<ForceKind::Turbulence>);
namespace {

constinit const Field<F> octaves = member<F, &F::def, &D::octaves>(
    {.key = "octaves", .label = "Octaves",
     .help = "Layers of finer swirls added on top of the main ones, for more detail.",
     .type = FieldType::Integer, .lo = 1, .hi = sim::kMaxOctaves, .section = kForce},
    is<ForceKind::Turbulence>);
} // namespace

constinit const Field<F> speed = member<F, &F::def, &D::speed>(
    {.key = "speed", .label = "Evolution speed",
     .help = "How fast the swirl pattern changes over time; 0 keeps it still.",
     .unit = "1/s", .lo = 0, .section = kForce, .animatable = true}, is<ForceKind::Turbulence>);
namespace {

constinit const Field<F> seed = member<F, &F::def, &D::seed>(
    {.key = keys::seed, .label = "Noise seed",
     .help = "Picks another swirl pattern of the same look.",
     .type = FieldType::Integer, .lo = 0, .hi = kMaxSeed, .section = kForce},
    is<ForceKind::Turbulence>);
constinit const Field<F> decay = member<F, &F::def, &D::decay>(
    {.key = "decay", .label = "Cooling time",
     .help = "How long smoke takes to cool: the rise halves after this many seconds of a particle's life.",
     .unit = "s", .lo = 1e-9, .section = kForce}, is<ForceKind::Buoyancy>);
constinit const Field<F> regionKind = member<F, &F::def, &D::region, &sim::RegionDef::kind>(
    {.key = "region.kind", .label = "Acts in",
     .help = "Where the force acts: everywhere, or only inside a sphere or a box.",
     .type = FieldType::Enum,
     .options = enumOptions<sim::RegionKind, regionKindNames>, .section = kRegion});
} // namespace

constinit const Field<F> regionCenter = member<F, &F::def, &D::region, &sim::RegionDef::center>(
    {.key = "region.center", .label = "Region centre",
     .help = "The middle of the sphere or box the force acts in.",
     .type = FieldType::Vec3, .unit = "u", .section = kRegion, .animatable = true},
    regional);
constinit const Field<F> regionRadius = member<F, &F::def, &D::region, &sim::RegionDef::radius>(
    {.key = "region.radius", .label = "Region radius",
     .help = "The size of the sphere the force acts in.",
     .unit = "u", .lo = 0, .section = kRegion, .animatable = true},
    [](const F& f) { return f.def.region.kind == sim::RegionKind::Sphere; });
constinit const Field<F> regionHalfExtents = member<F, &F::def, &D::region, &sim::RegionDef::halfExtents>(
    {.key = "region.halfExtents", .label = "Region half size",
     .help = "Half the width, height and depth of the box the force acts in.",
     .type = FieldType::Vec3, .unit = "u", .lo = 0,
     .section = kRegion, .animatable = true},
    [](const F& f) { return f.def.region.kind == sim::RegionKind::Box; });
namespace {

constinit const Field<F> regionInvert = member<F, &F::def, &D::region, &sim::RegionDef::invert>(
    {.key = "region.invert", .label = "Outside the region",
     .help = "On: the force acts everywhere except inside the region.",
     .type = FieldType::Bool, .section = kRegion}, regional);

const Field<F>* const kFields[] = {&id,        &kind,      &name,         &enabled,      &strength,
                                   &direction, &center,    &axis,         &falloff,      &linear,
                                   &quadratic, &velocity,  &frequency,    &octaves,      &speed,
                                   &seed,      &decay,     &regionKind,   &regionCenter, &regionRadius,
                                   &regionHalfExtents, &regionInvert, &startFrame, &endFrame};

} // namespace

std::span<const Field<Force>* const> all()
{
    return kFields;
}

Force read(const QJsonObject& json, const QString& path, const Settings& settings)
{
    Force f;
    readFields(all(), json, path, FieldContext{settings.substeps}, f);
    check(f, path, settings);
    return f;
}

QJsonObject write(const Force& f)
{
    return writeFields(all(), f);
}

void check(const Force& f, const QString& path, const Settings& settings)
{
    checkFields(all(), f, path, FieldContext{settings.substeps});
    if (f.def.kind == ForceKind::Vortex && f.def.axis.norm() == 0.0)
        throw DocumentError(pathOf(path, axis.info), QStringLiteral("must not be zero"));
    if (f.endFrame && *f.endFrame <= f.startFrame)
        throw DocumentError(pathOf(path, endFrame.info), QStringLiteral("must be after the start"));
}

} // namespace ks::doc::force_fields
