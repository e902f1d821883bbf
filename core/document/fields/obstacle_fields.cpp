#include "document/fields/obstacle_fields.h"

#include "document/fields/common_fields.h"
#include "document/fields/field_json.h"
#include "document/scene_enums.h"

namespace ks::doc::obstacle_fields {

namespace {

using O = Obstacle;
using D = sim::ObstacleDef;

bool circle(const O& o)
{
    return o.def.kind == sim::ObstacleKind::Circle;
}

bool sphere(const O& o)
{
    return o.def.kind == sim::ObstacleKind::Sphere;
}

bool box(const O& o)
{
    return o.def.kind == sim::ObstacleKind::Box;
}

bool solid(const O& o)
{
    return sphere(o) || box(o);
}

bool shaped(const O& o)
{
    return o.def.kind == sim::ObstacleKind::Polygon || o.def.kind == sim::ObstacleKind::Mesh;
}

} // namespace

constinit const Field<O> center = [] {
    Field<O> f{{.key = keys::center, .label = "Centre",
                .help = "The middle of the circle, in the drawing plane.",
                .type = FieldType::Vec2, .unit = "u", .strict = true}};
    f.get = [](const O& o) -> FieldValue { return Components{o.def.center.x(), o.def.center.y(), 0.0, 0.0}; };
    f.set = [](O& o, const FieldValue& v) {
        o.def.center = sim::Vec3(std::get<Components>(v)[0], std::get<Components>(v)[1], 0.0);
    };
    f.applies = circle;
    return f;
}();
constinit const Field<O> center3 = member<O, &O::def, &D::center>(
    {.key = keys::center, .label = "Centre",
     .help = "The middle of the sphere or box.",
     .type = FieldType::Vec3, .unit = "u", .strict = true}, solid);
constinit const Field<O> radius = member<O, &O::def, &D::radius>(
    {.key = keys::radius, .label = "Radius",
     .help = "The size of the circle or sphere particles bounce off.",
     .unit = "u", .lo = 0, .loOpen = true},
    [](const O& o) { return circle(o) || sphere(o); });
constinit const Field<O> halfExtents = member<O, &O::def, &D::halfExtents>(
    {.key = keys::halfExtents, .label = "Half size",
     .help = "Half the width, height and depth of the box particles bounce off.",
     .type = FieldType::Vec3, .unit = "u", .lo = 0, .loOpen = true},
    box);
constinit const Field<O> fromShape = member<O, &O::fromShape>(
    {.key = keys::fromShape, .label = "Shape",
     .help = "The shape whose area (or, for a closed mesh, whose volume) is the solid.",
     .type = FieldType::ShapeRef, .lo = 0, .hi = kMaxId, .optional = true},
    shaped);

namespace {

constinit const Field<O> id = member<O, &O::def, &D::id>(
    kIdInfo);
constinit const Field<O> kind = member<O, &O::def, &D::kind>(
    {.key = keys::kind, .label = "Kind",
     .help = "The obstacle's form: a circle, a polygon from a shape, a sphere, a box or a mesh; chosen when "
         "it is added.",
     .type = FieldType::Enum,
     .options = enumOptions<sim::ObstacleKind, obstacleKindNames>, .required = true, .fixed = true});

} // namespace

constinit const Field<O> name = member<O, &O::def, &D::name>(kNameInfo);
constinit const Field<O> enabled = member<O, &O::def, &D::enabled>(
    kEnabledInfo);

namespace {

constinit const Field<O> restitution = member<O, &O::def, &D::restitution>(
    {.key = "restitution", .label = "Bounce",
     .help = "How much of their speed into the surface particles keep when they bounce: 0 none, 1 all.",
     .unit = "of normal speed", .lo = 0, .hi = 1});
constinit const Field<O> friction = member<O, &O::def, &D::friction>(
    {.key = "friction", .label = "Friction",
     .help = "How much of their sliding speed particles lose on contact: 0 none, 1 all.",
     .unit = "of sliding speed", .lo = 0, .hi = 1});

const Field<O>* const kFields[] = {&id,     &kind,        &name,      &enabled,     &center,  &center3,
                                   &radius, &halfExtents, &fromShape, &restitution, &friction};

} // namespace

std::span<const Field<Obstacle>* const> all()
{
    return kFields;
}

Obstacle read(const QJsonObject& json, const QString& path)
{
    Obstacle o;
    readFields(all(), json, path, FieldContext{}, o);
    check(o, path);
    return o;
}

QJsonObject write(const Obstacle& o)
{
    return writeFields(all(), o);
}

void check(const Obstacle& o, const QString& path)
{
    checkFields(all(), o, path, FieldContext{});
    if (shaped(o) && !o.fromShape)
        throw DocumentError(pathOf(path, fromShape.info), QStringLiteral("is missing"));
}

} // namespace ks::doc::obstacle_fields
