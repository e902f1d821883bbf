#include "document/fields/shape_fields.h"

#include "document/fields/common_fields.h"
#include "document/fields/field_json.h"
#include "document/json_reading.h"
#include "document/scene_enums.h"

#include <QJsonArray>

#include <cmath>

namespace ks::doc::shape_fields {

namespace {

using S = Shape;

template <ShapeOrigin O>
bool from(const S& s)
{
    return s.origin == O;
}

constexpr const char* kText = "Text";
constexpr const char* kFile = "File";
constexpr const char* kImage = "Image";
constexpr const char* kPlacement = "Placement";
constexpr const char* kMesh = "Mesh";
constexpr const char* kExtrusion = "Extrusion";

bool extrudable(const S& s)
{
    return s.origin == ShapeOrigin::Drawn || s.origin == ShapeOrigin::Text || s.origin == ShapeOrigin::Svg;
}

// Version 2's drawn polygons: [{ "outer": ring, "holes": [ring, ...] }, ...], rings of [x, y]; read only by
// the migration to paths.
const QString kOuter = QStringLiteral("outer");
const QString kHoles = QStringLiteral("holes");

geometry::Ring readRing(const QJsonValue& v, const QString& path)
{
    if (!v.isArray())
        throw DocumentError(path, QStringLiteral("must be an array of [x, y] points, not %1").arg(jsonTypeName(v)));
    const QJsonArray a = v.toArray();
    if (a.size() < 3)
        throw DocumentError(path, QStringLiteral("needs at least 3 points (got %1)").arg(a.size()));
    if (a.size() > kMaxPoints)
        throw DocumentError(path, QStringLiteral("has too many points (%1 > %2)").arg(a.size()).arg(kMaxPoints));
    geometry::Ring ring;
    ring.points.reserve(static_cast<std::size_t>(a.size()));
    for (qsizetype i = 0; i < a.size(); ++i)
        ring.points.push_back(readPoint2(a[i], path, i));
    return ring;
}

geometry::Shape readPolygonsImpl(const QJsonValue& v, const QString& path)
{
    if (!v.isArray())
        throw DocumentError(path, QStringLiteral("must be an array of polygons, not %1").arg(jsonTypeName(v)));
    const QJsonArray a = v.toArray();
    if (a.isEmpty())
        throw DocumentError(path, QStringLiteral("has no polygons"));
    if (a.size() > kMaxItems)
        throw DocumentError(path, QStringLiteral("has too many polygons (%1 > %2)").arg(a.size()).arg(kMaxItems));
    geometry::Shape shape;
    for (qsizetype i = 0; i < a.size(); ++i) {
        const QString pp = pathAt(path, i);
        if (!a[i].isObject())
            throw DocumentError(pp, QStringLiteral("must be an object, not %1").arg(jsonTypeName(a[i])));
        ObjectReader r(a[i].toObject(), pp);
        geometry::PolygonWithHoles part;
        part.outer = readRing(r.array(kOuter, kMaxPoints), r.pathOf(kOuter));
        if (const auto holes = r.optionalArray(kHoles, kMaxItems)) {
            for (qsizetype h = 0; h < holes->size(); ++h)
                part.holes.push_back(readRing((*holes)[h], pathAt(r.pathOf(kHoles), h)));
        }
        r.finish();
        shape.parts.push_back(std::move(part));
    }
    return shape;
}

QJsonArray point2(const geometry::Point& p)
{
    return QJsonArray{p.x(), p.y()};
}

const QString kClosed = QStringLiteral("closed");
const QString kNodes = QStringLiteral("nodes");
const QString kP = QStringLiteral("p");
const QString kIn = QStringLiteral("in");
const QString kOut = QStringLiteral("out");

/// One node. Paths can hold a million nodes, so the node's own path is built only for a message
/// (no ObjectReader per node): a point is read against an empty path and a problem re-thrown at
/// "nodes[n].key...".
geometry::PathNode readNode(const QJsonValue& v, const QString& nodesPath, qsizetype n)
{
    if (!v.isObject())
        throw DocumentError(pathAt(nodesPath, n), QStringLiteral("must be an object {\"p\": [x, y]}, not %1")
                                                      .arg(jsonTypeName(v)));
    const QJsonObject o = v.toObject();
    geometry::PathNode node;
    bool hasP = false;
    for (auto it = o.begin(); it != o.end(); ++it) {
        const QString key = it.key();
        try {
            if (key == kP) {
                node.p = readPoint2(it.value(), QString());
                hasP = true;
            } else if (key == kIn) {
                node.in = readPoint2(it.value(), QString());
            } else if (key == kOut) {
                node.out = readPoint2(it.value(), QString());
            } else {
                throw DocumentError(QString(), QStringLiteral("unknown field"));
            }
        } catch (const DocumentError& e) {
            throw DocumentError(pathOf(pathAt(nodesPath, n), key.left(64)) + e.path(), e.message());
        }
    }
    if (!hasP)
        throw DocumentError(pathOf(pathAt(nodesPath, n), kP), QStringLiteral("is missing"));
    return node;
}

std::vector<geometry::BezierPath> readPaths(const QJsonValue& v, const QString& path)
{
    if (!v.isArray())
        throw DocumentError(path, QStringLiteral("must be an array of paths, not %1").arg(jsonTypeName(v)));
    const QJsonArray a = v.toArray();
    if (a.isEmpty())
        throw DocumentError(path, QStringLiteral("has no paths"));
    if (a.size() > kMaxItems)
        throw DocumentError(path, QStringLiteral("has too many paths (%1 > %2)").arg(a.size()).arg(kMaxItems));
    std::vector<geometry::BezierPath> out;
    qsizetype total = 0;
    for (qsizetype i = 0; i < a.size(); ++i) {
        const QString pp = pathAt(path, i);
        if (!a[i].isObject())
            throw DocumentError(pp, QStringLiteral("must be an object, not %1").arg(jsonTypeName(a[i])));
        ObjectReader r(a[i].toObject(), pp);
        geometry::BezierPath bp;
        bp.closed = r.boolean(kClosed, true);
        const QJsonArray nodes = r.array(kNodes, kMaxPoints);
        const QString np = r.pathOf(kNodes);
        if (nodes.size() < 2)
            throw DocumentError(np, QStringLiteral("needs at least 2 nodes (got %1)").arg(nodes.size()));
        total += nodes.size();
        if (total > kMaxPoints)
            throw DocumentError(np, QStringLiteral("makes too many nodes in all (more than %1)").arg(kMaxPoints));
        bp.nodes.reserve(static_cast<std::size_t>(nodes.size()));
        for (qsizetype n = 0; n < nodes.size(); ++n)
            bp.nodes.push_back(readNode(nodes[n], np, n));
        r.finish();
        out.push_back(std::move(bp));
    }
    return out;
}

QJsonArray writePaths(const std::vector<geometry::BezierPath>& paths)
{
    QJsonArray out;
    for (const geometry::BezierPath& bp : paths) {
        QJsonArray nodes;
        for (const geometry::PathNode& n : bp.nodes) {
            QJsonObject o{{kP, point2(n.p)}};
            if (n.in)
                o.insert(kIn, point2(*n.in));
            if (n.out)
                o.insert(kOut, point2(*n.out));
            nodes.append(o);
        }
        out.append(QJsonObject{{kClosed, bp.closed}, {kNodes, nodes}});
    }
    return out;
}

/// The embedded bytes of an asset, base64 in JSON.
template <ShapeOrigin O, auto... A>
constexpr Field<S> assetData(const char* key)
{
    Field<S> f{{.key = key, .label = "Embedded data",
                .help = "The file's bytes kept inside the document, so it travels without the file.",
                .type = FieldType::Custom, .section = kFile, .strict = true}};
    f.applies = from<O>;
    f.read = [](S& s, const QJsonValue& json, const QString& path) {
        // ObjectReader::base64 checks the size before decoding and refuses broken base64.
        const qsizetype dot = path.lastIndexOf(QLatin1Char('.'));
        const QString key = path.mid(dot + 1);
        ObjectReader r(QJsonObject{{key, json}}, path.left(dot));
        (s .* ... .* A).data = r.base64(key);
    };
    f.write = [](const S& s) -> QJsonValue {
        if ((s .* ... .* A).data.isEmpty())
            return QJsonValue::Undefined;
        return QString::fromLatin1((s .* ... .* A).data.toBase64());
    };
    return f;
}

} // namespace

constinit const Field<S> paths = [] {
    Field<S> f{{.key = "paths", .label = "Paths",
                .help = "The drawn outlines: curves and straight segments between nodes, edited on the canvas.",
                .type = FieldType::Custom, .required = true, .strict = true}};
    f.applies = from<ShapeOrigin::Drawn>;
    f.read = [](S& s, const QJsonValue& json, const QString& path) { s.paths.paths = readPaths(json, path); };
    f.write = [](const S& s) -> QJsonValue { return writePaths(s.paths.paths); };
    return f;
}();
constinit const Field<S> fillRule = member<S, &S::paths, &geometry::BezierShape::rule>(
    {.key = "fillRule", .label = "Fill rule",
     .help = "Where paths overlap or cross: nonzero fills every enclosed area unless a path turns the other way; "
         "even-odd leaves out every second layer (a ring inside a ring is a hole).",
     .type = FieldType::Enum, .options = enumOptions<geometry::FillRule, fillRuleNames>, .strict = true},
    from<ShapeOrigin::Drawn>);
constinit const Field<S> scale = member<S, &S::placement, &Placement::scale>(
    {.key = "placement.scale", .label = "Scale",
     .help = "Makes the shape bigger or smaller about the origin, keeping its proportions.",
     .unit = "×", .lo = 1e-9, .section = kPlacement});
constinit const Field<S> rotation = member<S, &S::placement, &Placement::rotationDegrees>(
    {.key = "placement.rotationDegrees", .label = "Rotation",
     .help = "Turns the shape about the origin, counter-clockwise in degrees.",
     .unit = "°", .lo = -360000, .hi = 360000,
     .section = kPlacement});
constinit const Field<S> offset = [] {
    Field<S> f{{.key = "placement.offset", .label = "Offset",
                .help = "Moves the placed shape by this much, after the fit, the scale and the rotation.",
                .type = FieldType::Vec2, .unit = "u",
                .section = kPlacement}};
    f.get = [](const S& s) -> FieldValue { return Components{s.placement.offsetX, s.placement.offsetY, 0.0, 0.0}; };
    f.set = [](S& s, const FieldValue& v) {
        s.placement.offsetX = std::get<Components>(v)[0];
        s.placement.offsetY = std::get<Components>(v)[1];
    };
    return f;
}();

constinit const Field<S> id = member<S, &S::id>(
    kIdInfo);

constinit const Field<S> name = member<S, &S::name>(kNameInfo);

constinit const Field<S> origin = member<S, &S::origin>(
    {.key = "origin", .label = "Made from",
     .help = "Where the shape came from: drawn, text, an SVG, an image or a mesh; set when it is made.",
     .type = FieldType::Enum, .options = enumOptions<ShapeOrigin, originNames>,
     .required = true, .fixed = true});
constinit const Field<S> text = member<S, &S::text, &TextOrigin::text>(
    {.key = "text.text", .label = "Text",
     .help = "The words the shape spells; a line break starts a new line.",
     .type = FieldType::Text, .required = true, .section = kText, .strict = true},
    from<ShapeOrigin::Text>);
constinit const Field<S> fontFamily = member<S, &S::text, &TextOrigin::fontFamily>(
    {.key = "text.fontFamily", .label = "Font",
     .help = "The installed font family the letters are drawn in.",
     .type = FieldType::Text, .section = kText, .strict = true}, from<ShapeOrigin::Text>);
constinit const Field<S> fontFile = member<S, &S::text, &TextOrigin::fontFile, &Asset::file>(
    {.key = "text.fontFile.file", .label = "Font file",
     .help = "A font file to use instead of an installed family, relative to the document.",
     .type = FieldType::Text, .section = kText, .strict = true},
    from<ShapeOrigin::Text>);
constinit const Field<S> fontData = assetData<ShapeOrigin::Text, &S::text, &TextOrigin::fontFile>("text.fontFile.data");
constinit const Field<S> pixelSize = member<S, &S::text, &TextOrigin::pixelSize>(
    {.key = "text.pixelSize", .label = "Text size",
     .help = "The font size the outlines are made at; with a fit box it changes only their detail, not the "
         "placed size.",
     .unit = "px", .lo = 1, .hi = 10000, .section = kText, .strict = true},
    from<ShapeOrigin::Text>);
constinit const Field<S> weight = member<S, &S::text, &TextOrigin::weight>(
    {.key = "text.weight", .label = "Weight",
     .help = "How bold the letters are: 400 regular, 700 bold.",
     .type = FieldType::Integer, .lo = 100, .hi = 900, .section = kText, .strict = true},
    from<ShapeOrigin::Text>);
constinit const Field<S> italic = member<S, &S::text, &TextOrigin::italic>(
    {.key = "text.italic", .label = "Italic",
     .help = "Slants the letters.",
     .type = FieldType::Bool, .section = kText, .strict = true}, from<ShapeOrigin::Text>);
constinit const Field<S> svgFile = member<S, &S::asset, &Asset::file>(
    {.key = "svg.file", .label = "SVG file",
     .help = "The SVG drawing the shape is made from, relative to the document.",
     .type = FieldType::Text, .section = kFile, .strict = true}, from<ShapeOrigin::Svg>);
constinit const Field<S> svgData = assetData<ShapeOrigin::Svg, &S::asset>("svg.data");
constinit const Field<S> outlineStrokes = member<S, &S::outlineStrokes>(
    {.key = "svg.outlineStrokes", .label = "Strokes count as area",
     .help = "On: lines drawn with a stroke are filled with particles too, not only filled areas.",
     .type = FieldType::Bool, .section = kFile, .strict = true},
    from<ShapeOrigin::Svg>);
constinit const Field<S> svgMinOpacity = member<S, &S::svgMinOpacity>(
    {.key = "svg.minOpacity", .label = "Leave out below opacity",
     .help = "Fills and strokes drawn less opaque than this (a faint shadow) are left out; 0 keeps every visible one.",
     .lo = 0, .hi = 1, .section = kFile, .strict = true},
    from<ShapeOrigin::Svg>);
constinit const Field<S> imageFile = member<S, &S::asset, &Asset::file>(
    {.key = "image.file", .label = "Image file",
     .help = "The picture the shape is made from, relative to the document.",
     .type = FieldType::Text, .section = kFile, .strict = true}, from<ShapeOrigin::Image>);
constinit const Field<S> imageData = assetData<ShapeOrigin::Image, &S::asset>("image.data");
constinit const Field<S> channel = member<S, &S::image, &ImageOrigin::channel>(
    {.key = "image.channel", .label = "Inside is",
     .help = "Which pixels count as the shape: the opaque ones, the bright ones or the dark ones.",
     .type = FieldType::Enum,
     .options = enumOptions<ImageChannel, channelNames>, .section = kImage, .strict = true},
    from<ShapeOrigin::Image>);
constinit const Field<S> threshold = member<S, &S::image, &ImageOrigin::threshold>(
    {.key = "image.threshold", .label = "Threshold",
     .help = "How opaque, bright or dark a pixel must be to count as inside.",
     .lo = 1e-6, .hi = 1, .section = kImage, .strict = true},
    from<ShapeOrigin::Image>);
constinit const Field<S> stride = member<S, &S::image, &ImageOrigin::stride>(
    {.key = "image.stride", .label = "Every n-th pixel",
     .help = "Keeps one pixel in this many along each side: 1 keeps all, 2 a quarter of them.",
     .type = FieldType::Integer, .lo = 1, .hi = 4096,
     .section = kImage, .strict = true},
    from<ShapeOrigin::Image>);
constinit const Field<S> pixelCount = member<S, &S::image, &ImageOrigin::count>(
    {.key = "image.count", .label = "Pixels (0 = by stride)",
     .help = "Keeps this many of the inside pixels, chosen at random; 0 keeps what the stride gives.",
     .type = FieldType::Integer, .lo = 0,
     .hi = kMaxPoints, .section = kImage, .strict = true},
    from<ShapeOrigin::Image>);
constinit const Field<S> imageSeed = member<S, &S::image, &ImageOrigin::seed>(
    {.key = "image.seed", .label = "Pixel seed",
     .help = "Picks another random choice of pixels when a pixel count is set.",
     .type = FieldType::Integer, .lo = 0, .hi = kMaxSeed,
     .section = kImage, .strict = true},
    from<ShapeOrigin::Image>);
constinit const Field<S> meshFile = member<S, &S::asset, &Asset::file>(
    {.key = "mesh.file", .label = "Mesh file",
     .help = "The 3D model (OBJ, PLY, STL or OFF) the shape is made from, relative to the document.",
     .type = FieldType::Text, .section = kFile, .strict = true}, from<ShapeOrigin::Mesh>);
constinit const Field<S> meshFormat = member<S, &S::mesh, &MeshOrigin::format>(
    {.key = "mesh.format", .label = "Embedded format",
     .help = "The file type of the embedded mesh data: obj, ply, stl or off.",
     .type = FieldType::Text, .section = kFile, .strict = true},
    [](const S& s) { return s.origin == ShapeOrigin::Mesh && s.asset.embedded(); });
constinit const Field<S> meshData = assetData<ShapeOrigin::Mesh, &S::asset>("mesh.data");
constinit const Field<S> meshFill = member<S, &S::mesh, &MeshOrigin::fill>(
    {.key = "mesh.fill", .label = "Fill",
     .help = "Surface puts particles on the model's skin; volume fills it (closed models only).",
     .type = FieldType::Enum, .options = enumOptions<geometry::MeshFill, meshFillNames>,
     .section = kMesh, .strict = true},
    from<ShapeOrigin::Mesh>);
constinit const Field<S> meshRotationX = member<S, &S::mesh, &MeshOrigin::rotationXDegrees>(
    {.key = "mesh.rotationXDegrees", .label = "Rotation about x",
     .help = "Tips the model forward or back before it is placed.",
     .unit = "°", .lo = -360000, .hi = 360000,
     .section = kMesh, .strict = true},
    from<ShapeOrigin::Mesh>);
constinit const Field<S> meshRotationY = member<S, &S::mesh, &MeshOrigin::rotationYDegrees>(
    {.key = "mesh.rotationYDegrees", .label = "Rotation about y",
     .help = "Turns the model left or right before it is placed.",
     .unit = "°", .lo = -360000, .hi = 360000,
     .section = kMesh, .strict = true},
    from<ShapeOrigin::Mesh>);
constinit const Field<S> meshOffsetZ = member<S, &S::mesh, &MeshOrigin::offsetZ>(
    {.key = "mesh.offsetZ", .label = "Offset z",
     .help = "Moves the placed model toward (positive) or away from the viewer.",
     .unit = "u", .section = kMesh, .strict = true}, from<ShapeOrigin::Mesh>);
constinit const Field<S> extrusionDepth = member<S, &S::extrusion, &Extrusion::depth>(
    {.key = "extrusion.depth", .label = "Depth",
     .help = "Gives the flat shape a thickness, making it a solid in 3D; 0 keeps it flat.",
     .unit = "u", .lo = 0, .section = kExtrusion,
     .strict = true},
    extrudable);
constinit const Field<S> extrusionFill = member<S, &S::extrusion, &Extrusion::fill>(
    {.key = "extrusion.fill", .label = "Fill",
     .help = "Volume fills the solid with particles; surface covers only its faces and sides.",
     .type = FieldType::Enum,
     .options = enumOptions<geometry::MeshFill, meshFillNames>, .section = kExtrusion, .strict = true},
    [](const S& s) { return extrudable(s) && s.extrusion.depth > 0.0; });
constinit const Field<S> fit = [] {
    Field<S> f{{.key = "placement.fit", .label = "Fit into",
                .help = "A box the shape is scaled into, keeping its proportions, before the scale, rotation "
                    "and offset.",
                .type = FieldType::Custom, .section = kPlacement}};
    f.read = [](S& s, const QJsonValue& json, const QString& path) {
        if (!json.isObject())
            throw DocumentError(path, QStringLiteral("must be an object"));
        ObjectReader r(json.toObject(), path);
        geometry::Bounds b;
        b.min = r.point2(QStringLiteral("min"));
        b.max = r.point2(QStringLiteral("max"));
        b.empty = false;
        r.finish();
        if (!(b.max.x() > b.min.x()) || !(b.max.y() > b.min.y()))
            throw DocumentError(r.pathOf(QStringLiteral("max")), QStringLiteral("must be above and right of min"));
        s.placement.fit = b;
    };
    f.write = [](const S& s) -> QJsonValue {
        if (!s.placement.fit)
            return QJsonValue::Undefined;
        return QJsonObject{{QStringLiteral("min"), point2(s.placement.fit->min)},
                           {QStringLiteral("max"), point2(s.placement.fit->max)}};
    };
    return f;
}();
constinit const Field<S> fitMargin = member<S, &S::placement, &Placement::fitMargin>(
    {.key = "placement.fitMargin", .label = "Fit margin",
     .help = "Room kept free inside the fit box on every side.",
     .unit = "u", .lo = 0, .section = kPlacement},
    [](const S& s) { return s.placement.fit.has_value(); });

namespace {

const Field<S>* const kFields[] = {&id,       &name,      &origin,     &paths, &fillRule,  &text,      &fontFamily,
                                   &fontFile, &fontData,  &pixelSize,  &weight,    &italic,    &svgFile,
                                   &svgData,  &outlineStrokes, &svgMinOpacity, &imageFile, &imageData, &channel, &threshold,
                                   &stride,   &pixelCount, &imageSeed, &meshFile, &meshData, &meshFormat,
                                   &meshFill, &meshRotationX, &meshRotationY, &meshOffsetZ, &extrusionDepth,
                                   &extrusionFill, &fit, &fitMargin,
                                   &scale,    &rotation,  &offset};

/// The asset an origin reads its bytes from, and the field that names its file.
const Field<S>* assetFileField(const S& s)
{
    switch (s.origin) {
    case ShapeOrigin::Text: return nullptr;
    case ShapeOrigin::Svg: return &svgFile;
    case ShapeOrigin::Image: return &imageFile;
    case ShapeOrigin::Mesh: return &meshFile;
    case ShapeOrigin::Drawn: return nullptr;
    }
    return nullptr;
}

} // namespace

void checkPaths(const geometry::BezierShape& shape, const QString& path)
{
    // What readPaths() refuses, for edits made in memory (ReplaceItem checks as reading does).
    if (shape.paths.empty())
        throw DocumentError(path, QStringLiteral("has no paths"));
    if (shape.paths.size() > static_cast<std::size_t>(kMaxItems))
        throw DocumentError(path, QStringLiteral("has too many paths (%1 > %2)").arg(shape.paths.size()).arg(kMaxItems));
    std::size_t total = 0;
    const auto ok = [](const geometry::Point& p) {
        return std::isfinite(p.x()) && std::isfinite(p.y()) && std::abs(p.x()) <= kMaxCoordinate &&
               std::abs(p.y()) <= kMaxCoordinate;
    };
    for (std::size_t i = 0; i < shape.paths.size(); ++i) {
        const QString np = pathOf(pathAt(path, static_cast<qsizetype>(i)), kNodes);
        const auto& nodes = shape.paths[i].nodes;
        if (nodes.size() < 2)
            throw DocumentError(np, QStringLiteral("needs at least 2 nodes (got %1)").arg(nodes.size()));
        total += nodes.size();
        if (total > static_cast<std::size_t>(kMaxPoints))
            throw DocumentError(np, QStringLiteral("makes too many nodes in all (more than %1)").arg(kMaxPoints));
        for (std::size_t n = 0; n < nodes.size(); ++n) {
            const geometry::PathNode& node = nodes[n];
            if (!ok(node.p) || (node.in && !ok(*node.in)) || (node.out && !ok(*node.out)))
                throw DocumentError(pathAt(np, static_cast<qsizetype>(n)),
                                    QStringLiteral("must be finite and within %1").arg(kMaxCoordinate));
        }
    }
}

geometry::Shape readLegacyPolygons(const QJsonValue& json, const QString& path)
{
    return readPolygonsImpl(json, path);
}

std::span<const Field<Shape>* const> all()
{
    return kFields;
}

Shape read(const QJsonObject& json, const QString& path)
{
    Shape s;
    readFields(all(), json, path, FieldContext{}, s);
    check(s, path);
    return s;
}

QJsonObject write(const Shape& s)
{
    return writeFields(all(), s);
}

void check(const Shape& s, const QString& path)
{
    checkFields(all(), s, path, FieldContext{});
    if (s.origin == ShapeOrigin::Drawn)
        checkPaths(s.paths, pathOf(path, paths.info));
    if (s.origin == ShapeOrigin::Text && s.text.text.trimmed().isEmpty())
        throw DocumentError(pathOf(path, text.info), QStringLiteral("is empty"));
    if (const Field<S>* file = assetFileField(s); file && s.asset.file.isEmpty() && !s.asset.embedded())
        throw DocumentError(pathOf(path, file->info), QStringLiteral("is missing (give a file or embedded data)"));
    if (s.origin == ShapeOrigin::Mesh && s.asset.embedded() && s.mesh.format.isEmpty())
        throw DocumentError(pathOf(path, meshFormat.info), QStringLiteral("is missing (obj, ply, stl or off for embedded data)"));
    if (s.placement.fit) {
        const geometry::Bounds& b = *s.placement.fit;
        const double room = std::min(b.max.x() - b.min.x(), b.max.y() - b.min.y());
        if (!(s.placement.fitMargin < room / 2.0))
            throw DocumentError(pathOf(path, fitMargin.info),
                                QStringLiteral("must be less than half the fit box (%1)").arg(room / 2.0));
    }
}

} // namespace ks::doc::shape_fields
