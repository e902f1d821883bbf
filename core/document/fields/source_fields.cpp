#include "document/fields/source_fields.h"

#include "document/fields/common_fields.h"
#include "document/fields/field_json.h"
#include "document/fields/field_lists.h"
#include "document/scene_enums.h"

namespace ks::doc::source_fields {

namespace {

using S = Source;
using D = sim::SourceDef;
using sim::SourceShape;

bool shaped(const S& s, SourceShape shape)
{
    return s.def.shape == shape;
}
bool listed(const S& s)
{
    return shaped(s, SourceShape::Points) && !s.fromShape;
}

constexpr const char* kRegion = "Where";
constexpr const char* kEmission = "Emission";
constexpr const char* kLook = "Particles";

} // namespace

constinit const Field<S> shape = member<S, &S::def, &D::shape>(
    {.key = keys::shape, .label = "Emit from",
     .help = "The region particles are born in: a ball, a flat disk, a rectangle or box, or a list of "
         "points.",
     .type = FieldType::Enum,
     .options = enumOptions<sim::SourceShape, sourceShapeNames>, .required = true, .section = kRegion});
constinit const Field<S> fromShape = member<S, &S::fromShape>(
    {.key = keys::fromShape, .label = "Inside shape",
     .help = "Particles are born on the points of this image shape, one per point, with its colours.",
     .type = FieldType::ShapeRef, .lo = 0, .hi = kMaxId,
     .optional = true, .section = kRegion},
    [](const S& s) { return shaped(s, SourceShape::Points); });
constinit const Field<S> center = member<S, &S::def, &D::center>(
    {.key = keys::center, .label = "Centre",
     .help = "The middle of the region particles are born in.",
     .type = FieldType::Vec3, .unit = "u", .section = kRegion},
    [](const S& s) { return !shaped(s, SourceShape::Points); });
constinit const Field<S> radius = member<S, &S::def, &D::radius>(
    {.key = keys::radius, .label = "Radius",
     .help = "How far from the centre particles can be born.",
     .unit = "u", .lo = 0, .section = kRegion},
    [](const S& s) { return shaped(s, SourceShape::Ball) || shaped(s, SourceShape::Disk); });
constinit const Field<S> halfExtents = member<S, &S::def, &D::halfExtents>(
    {.key = keys::halfExtents, .label = "Half size",
     .help = "Half the width, height and depth of the box particles are born in; a depth of 0 gives a flat "
         "rectangle.",
     .type = FieldType::Vec3, .unit = "u", .lo = 0,
     .section = kRegion},
    [](const S& s) { return shaped(s, SourceShape::Rectangle); });
constinit const Field<S> count = member<S, &S::def, &D::count>(
    {.key = keys::count, .label = "Particles",
     .help = "How many particles this source makes in all.",
     .type = FieldType::Integer, .lo = 0, .hi = kMaxParticles,
     .section = kEmission},
    [](const S& s) { return !listed(s); });
constinit const Field<S> startFrame = member<S, &S::startFrame>(
    {.key = keys::startFrame, .label = "Start",
     .help = "The frame at which the first particles appear.",
     .type = FieldType::Frames, .unit = "frames", .section = kEmission});

namespace {

constinit const Field<S> id = member<S, &S::def, &D::id>(
    kIdInfo);

} // namespace

constinit const Field<S> name = member<S, &S::def, &D::name>(kNameInfo);

namespace {

constinit const Field<S> points = [] {
    Field<S> f{{.key = "points", .label = "Points",
                .help = "The positions of the particles, one particle per point.",
                .type = FieldType::Custom, .section = kRegion}};
    f.applies = listed;
    f.read = [](S& s, const QJsonValue& json, const QString& path) { s.def.points = field_lists::readPoints(json, path); };
    f.write = [](const S& s) { return field_lists::write(s.def.points); };
    return f;
}();
constinit const Field<S> pointColors = [] {
    Field<S> f{{.key = "pointColors", .label = "Point colours",
                .help = "One colour per point, in the points' order.",
                .type = FieldType::Custom, .section = kRegion}};
    f.applies = listed;
    f.read = [](S& s, const QJsonValue& json, const QString& path) {
        s.def.pointColors = field_lists::readColors(json, path);
    };
    f.write = [](const S& s) { return field_lists::write(s.def.pointColors); };
    return f;
}();
constinit const Field<S> emission = member<S, &S::def, &D::emission>(
    {.key = "emission", .label = "Emission",
     .help = "All at start: every particle appears at the start frame; rate: a steady stream until the count "
         "is reached.",
     .type = FieldType::Enum,
     .options = enumOptions<sim::EmissionMode, emissionNames>, .section = kEmission});

} // namespace

constinit const Field<S> rate = member<S, &S::def, &D::rate>(
    {.key = "rate", .label = "Rate",
     .help = "Particles born per second while the stream lasts.",
     .unit = "1/s", .lo = 0, .hi = 1e9, .section = kEmission, .animatable = true},
    [](const S& s) { return s.def.emission == sim::EmissionMode::Rate; });

constinit const Field<S> color = member<S, &S::def, &D::color>(
    {.key = keys::color, .label = "Colour",
     .help = "The colour and opacity particles are born with.",
     .type = FieldType::Color, .lo = 0, .hi = 1, .section = kLook, .animatable = true});
constinit const Field<S> colorJitter = member<S, &S::def, &D::colorJitter>(
    {.key = "colorJitter", .label = "Colour jitter",
     .help = "How much each particle's colour may differ at random from the colour, per channel (0 = all "
         "alike).",
     .lo = 0, .hi = 1, .section = kLook, .animatable = true});

constinit const Field<S> size = member<S, &S::def, &D::size>(
    {.key = "size", .label = "Particle size",
     .help = "How big each particle is drawn, in scene units.",
     .unit = "u", .lo = 0, .section = kLook, .animatable = true});
constinit const Field<S> sizeJitter = member<S, &S::def, &D::sizeJitter>(
    {.key = "sizeJitter", .label = "Size jitter",
     .help = "How much each particle's size may differ at random, as a share of the size (0 = all alike).",
     .unit = "of size", .lo = 0, .hi = 1, .section = kLook, .animatable = true});

constinit const Field<S> velocity = member<S, &S::def, &D::velocity>(
    {.key = keys::velocity, .label = "Initial velocity",
     .help = "The speed and direction particles start with.",
     .type = FieldType::Vec3, .unit = "u/s", .section = kLook, .animatable = true});
constinit const Field<S> velocityJitter = member<S, &S::def, &D::velocityJitter>(
    {.key = "velocityJitter", .label = "Velocity jitter",
     .help = "Random speed added to each particle at birth, up to this much along each axis.",
     .unit = "u/s", .lo = 0, .section = kLook, .animatable = true});
constinit const Field<S> positionJitter = member<S, &S::def, &D::positionJitter>(
    {.key = "positionJitter", .label = "Position jitter",
     .help = "Random offset of each particle's birth place, up to this much along each axis.",
     .unit = "u", .lo = 0, .section = kLook, .animatable = true});

namespace {

const Field<S>* const kFields[] = {&id,       &name,        &shape,       &fromShape, &center,     &radius,
                                   &halfExtents, &points,   &pointColors, &count,    &emission,   &rate,
                                   &startFrame, &color,     &colorJitter, &size,     &sizeJitter, &velocity,
                                   &velocityJitter, &positionJitter};

} // namespace

std::span<const Field<Source>* const> all()
{
    return kFields;
}

Source read(const QJsonObject& json, const QString& path, const Settings& settings)
{
    Source s;
    // A source that fills a shape emits from its points: its shape key may then be left out.
    QJsonObject filled = json;
    const QString shapeKey = QLatin1String(shape.info.key);
    if (json.contains(QLatin1String(fromShape.info.key)) && !json.contains(shapeKey))
        filled.insert(shapeKey, writeFieldValue(static_cast<std::int64_t>(SourceShape::Points), shape.info));
    readFields(all(), filled, path, FieldContext{settings.substeps}, s);
    check(s, path, settings);
    return s;
}

QJsonObject write(const Source& s)
{
    return writeFields(all(), s);
}

void check(const Source& s, const QString& path, const Settings& settings)
{
    checkFields(all(), s, path, FieldContext{settings.substeps});
    const D& d = s.def;
    if (s.fromShape && d.shape != SourceShape::Points)
        throw DocumentError(pathOf(path, shape.info), QStringLiteral("must be \"points\" when filling a shape"));
    if (!d.pointColors.empty() && d.pointColors.size() != d.points.size())
        throw DocumentError(pathOf(path, pointColors.info),
                            QStringLiteral("must be empty or have one colour per point (%1)").arg(d.points.size()));
    if (listed(s) && d.points.empty())
        throw DocumentError(pathOf(path, points.info),
                            QStringLiteral("is empty (a points source needs points or a shape to fill)"));
    if (d.emission == sim::EmissionMode::Rate && !(d.rate > 0.0) && !s.animations.contains(rate.info.key))
        throw DocumentError(pathOf(path, rate.info), QStringLiteral("must be > 0"));
}

} // namespace ks::doc::source_fields
