#include "document/scene_reader.h"

#include "document/document_error.h"
#include "document/json_reading.h"
#include "document/json_scan.h"
#include "document/limits.h"
#include "document/migrations.h"
#include "document/scene_enums.h"
#include "document/scene_format.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonParseError>
#include <QSet>

#include <cmath>
#include <limits>

namespace ks::doc {

namespace {

const QString kId = QStringLiteral("id");
constexpr std::int64_t kMaxId = std::numeric_limits<std::uint32_t>::max();
// Seeds are JSON numbers, exact up to 2^53.
constexpr std::int64_t kMaxSeed = (std::int64_t{1} << 53);

QString L(const char* s)
{
    return QString::fromLatin1(s);
}

std::vector<sim::Vec3> readPoints3(ObjectReader& r, const QString& key)
{
    std::vector<sim::Vec3> out;
    if (const auto a = r.optionalArray(key, kMaxPoints)) {
        out.reserve(static_cast<std::size_t>(a->size()));
        for (qsizetype i = 0; i < a->size(); ++i)
            out.push_back(readVec3((*a)[i], pathAt(r.pathOf(key), i)));
    }
    return out;
}

std::vector<sim::Vec4> readColors(ObjectReader& r, const QString& key)
{
    std::vector<sim::Vec4> out;
    if (const auto a = r.optionalArray(key, kMaxPoints)) {
        out.reserve(static_cast<std::size_t>(a->size()));
        for (qsizetype i = 0; i < a->size(); ++i)
            out.push_back(readColor((*a)[i], pathAt(r.pathOf(key), i)));
    }
    return out;
}

Asset readAsset(ObjectReader& r)
{
    Asset asset;
    asset.file = r.string(L("file"), QString());
    if (r.has(L("data")))
        asset.data = r.base64(L("data"));
    if (asset.file.isEmpty() && asset.data.isEmpty())
        throw DocumentError(r.pathOf(L("file")), L("is missing (give a file or embedded data)"));
    return asset;
}

sim::WeightDef readWeight(ObjectReader r)
{
    sim::WeightDef w;
    w.function = r.enumeration(L("function"), weightNames(), sim::WeightFunction::Linear);
    w.value = r.real(L("value"), 0.0, 1.0, 1.0);
    if (const auto curve = r.optionalArray(L("curve"), 4096)) {
        for (qsizetype i = 0; i < curve->size(); ++i)
            w.curve.push_back(readReal((*curve)[i], pathAt(r.pathOf(L("curve")), i), 0.0, 1.0));
    }
    if (w.function == sim::WeightFunction::Curve && w.curve.size() < 2)
        throw DocumentError(r.pathOf(L("curve")), L("needs at least 2 samples"));
    r.finish();
    return w;
}

sim::SelectionDef readSelection(ObjectReader r)
{
    sim::SelectionDef s;
    s.mode = r.enumeration(L("mode"), selectionModeNames(), sim::SelectionMode::All);
    s.fraction = r.real(L("fraction"), 0.0, 1.0, 1.0);
    s.count = static_cast<std::uint64_t>(r.integer(L("count"), 0, kMaxParticles, 0));
    s.idFirst = static_cast<std::uint32_t>(r.integer(L("idFirst"), 0, kMaxId, 0));
    s.idLast = static_cast<std::uint32_t>(r.integer(L("idLast"), 0, kMaxId, 0));
    if (s.idLast < s.idFirst)
        throw DocumentError(r.pathOf(L("idLast")), L("must be >= idFirst"));
    if (auto region = r.optionalObject(L("region")))
        s.region = readRegion(*region);
    else if (s.mode == sim::SelectionMode::Region)
        throw DocumentError(r.pathOf(L("region")), L("is missing (mode \"region\" needs it)"));
    s.group = static_cast<std::uint32_t>(r.integer(L("group"), 0, kMaxId, 0));
    s.seed = static_cast<std::uint64_t>(r.integer(L("seed"), 0, kMaxSeed, 0));
    r.finish();
    return s;
}

/// A real in (0, hi]: the reader's ranges are closed, so zero is refused here by name.
double positive(ObjectReader& r, const QString& key, double hi, double fallback)
{
    const double v = r.real(key, 0.0, hi, fallback);
    if (!(v > 0.0))
        throw DocumentError(r.pathOf(key), L("must be > 0"));
    return v;
}

geometry::MorphDef readMorph(ObjectReader r)
{
    geometry::MorphDef m;
    m.samples = static_cast<int>(r.integer(L("samples"), 8, 4096, m.samples));
    m.stretchWeight = r.real(L("stretchWeight"), 0.0, kMaxCoordinate, m.stretchWeight);
    m.bendWeight = r.real(L("bendWeight"), 0.0, kMaxCoordinate, m.bendWeight);
    r.finish();
    return m;
}

sim::PlausibilityDef readPlausibility(ObjectReader r)
{
    sim::PlausibilityDef p;
    p.enabled = r.boolean(L("enabled"), p.enabled);
    p.window = r.integer(L("window"), 0, kMaxPlausibilityWindow, p.window);
    p.cadence = r.integer(L("cadence"), 1, kMaxSteps, p.cadence);
    p.maxAttempts = static_cast<int>(r.integer(L("maxAttempts"), 1, 64, p.maxAttempts));
    p.threshold = positive(r, L("threshold"), kMaxCoordinate, p.threshold);
    p.level = positive(r, L("level"), 1.0, p.level);
    p.sigmaD = positive(r, L("sigmaD"), kMaxCoordinate, p.sigmaD);
    p.k = r.real(L("k"), 0.0, kMaxCoordinate, p.k);
    p.c = r.real(L("c"), 0.0, kMaxCoordinate, p.c);
    p.viability = r.boolean(L("viability"), p.viability);
    p.detour = r.real(L("detour"), 0.0, kMaxCoordinate, p.detour);
    r.finish();
    return p;
}

Target readTarget(ObjectReader r, int substeps)
{
    Target t;
    t.kind = r.enumeration(L("kind"), targetKindNames());
    t.points = readPoints3(r, L("points"));
    t.colors = readColors(r, L("colors"));
    if (t.kind == TargetKind::Points && t.points.empty())
        throw DocumentError(r.pathOf(L("points")), L("is empty"));
    if (!t.colors.empty() && t.colors.size() != t.points.size())
        throw DocumentError(r.pathOf(L("colors")), QStringLiteral("must be empty or have one colour per point (%1)")
                                                      .arg(t.points.size()));
    t.pairing = r.enumeration(L("pairing"), pairingNames(), sim::PointPairing::InOrder);
    t.snapshotFrame = r.frame(L("snapshotFrame"), substeps, 0.0);
    const bool needsShape = t.kind == TargetKind::Shape || t.kind == TargetKind::Image;
    t.shape = static_cast<std::uint32_t>(needsShape ? r.integer(L("shape"), 0, kMaxId)
                                                    : r.integer(L("shape"), 0, kMaxId, 0));
    t.z = r.real(L("z"), -kMaxCoordinate, kMaxCoordinate, 0.0);
    t.sampling = r.enumeration(L("sampling"), samplingNames(), geometry::SamplingMethod::UniformRandom);
    t.assignment = r.enumeration(L("assignment"), assignmentNames(), geometry::AssignmentMethod::Random);
    if (r.has(L("morphFrom"))) {
        t.morphFrom = static_cast<std::uint32_t>(r.integer(L("morphFrom"), 0, kMaxId));
        if (t.kind != TargetKind::Shape)
            throw DocumentError(r.pathOf(L("morphFrom")), L("needs a target of kind \"shape\""));
    }
    if (auto m = r.optionalObject(L("morph")))
        t.morph = readMorph(*m);
    r.finish();
    return t;
}

Hold readHold(ObjectReader r, int substeps)
{
    Hold h;
    h.durationFrames = r.frame(L("durationFrames"), substeps, 0.0);
    h.stiffness = r.real(L("stiffness"), 1e-6, 1e6, 200.0);
    h.jitter = r.real(L("jitter"), 0.0, kMaxCoordinate, 0.0);
    r.finish();
    return h;
}

sim::ReleaseDef readRelease(ObjectReader r)
{
    sim::ReleaseDef rel;
    rel.kick = r.vec3(L("kick"), rel.kick);
    rel.kickJitter = r.real(L("kickJitter"), 0.0, kMaxCoordinate, 0.0);
    r.finish();
    return rel;
}

void readAttributes(ObjectReader r, Keyframe& k)
{
    sim::AttributeDef& a = k.attributes;
    if (r.has(L("color")))
        a.color = r.color(L("color"));
    if (r.has(L("opacity")))
        a.opacity = r.real(L("opacity"), 0.0, 1.0);
    if (r.has(L("size")))
        a.size = r.real(L("size"), 0.0, kMaxCoordinate);
    if (r.has(L("velocity")))
        a.velocity = r.vec3(L("velocity"));
    a.particleColors = readColors(r, L("particleColors"));
    if (r.has(L("colorsFromImage")))
        k.colorsFromImage = static_cast<std::uint32_t>(r.integer(L("colorsFromImage"), 0, kMaxId));
    if (!a.color && !a.opacity && !a.size && !a.velocity && a.particleColors.empty() && !k.colorsFromImage)
        throw DocumentError(r.path(), L("sets nothing (give color, opacity, size, velocity, particleColors or "
                                        "colorsFromImage)"));
    r.finish();
}

Density readDensity(ObjectReader r)
{
    Density d;
    const QJsonArray areas = r.array(L("areas"), kMaxItems);
    if (areas.isEmpty())
        throw DocumentError(r.pathOf(L("areas")), L("is empty"));
    double fractions = 0.0;
    for (qsizetype i = 0; i < areas.size(); ++i) {
        const QString ap = pathAt(r.pathOf(L("areas")), i);
        if (!areas[i].isObject())
            throw DocumentError(ap, L("must be an object"));
        ObjectReader ar(areas[i].toObject(), ap);
        DensityArea a;
        a.shape = static_cast<std::uint32_t>(ar.integer(L("shape"), 0, kMaxId));
        a.z = ar.real(L("z"), -kMaxCoordinate, kMaxCoordinate, 0.0);
        a.count = static_cast<std::uint64_t>(ar.integer(L("count"), 0, kMaxParticles, 0));
        a.fraction = ar.real(L("fraction"), 0.0, 1.0, 0.0);
        if (a.count == 0 && a.fraction <= 0.0)
            throw DocumentError(ap, L("needs a count or a fraction > 0"));
        fractions += a.count == 0 ? a.fraction : 0.0;
        ar.finish();
        d.areas.push_back(a);
    }
    if (fractions > 1.0 + 1e-9)
        throw DocumentError(r.pathOf(L("areas")), QStringLiteral("fractions add up to more than 1 (%1)").arg(fractions));
    d.method = r.enumeration(L("method"), densityMethodNames(), sim::DensityMethod::CenterOfMass);
    d.maxDepth = static_cast<int>(r.integer(L("maxDepth"), 0, 40, 24));
    r.finish();
    return d;
}

void checkUniqueIds(const Scene& scene)
{
    QSet<std::uint32_t> seen;
    auto check = [&](std::uint32_t id, const QString& path) {
        if (seen.contains(id))
            throw DocumentError(path, QStringLiteral("%1 is used twice (ids are unique across sources, forces, "
                                                     "shapes, keyframes and obstacles)").arg(id));
        seen.insert(id);
    };
    for (std::size_t i = 0; i < scene.sources.size(); ++i)
        check(scene.sources[i].def.id, pathAt(L("sources"), static_cast<qsizetype>(i)) + L(".id"));
    for (std::size_t i = 0; i < scene.forces.size(); ++i)
        check(scene.forces[i].def.id, pathAt(L("forces"), static_cast<qsizetype>(i)) + L(".id"));
    for (std::size_t i = 0; i < scene.shapes.size(); ++i)
        check(scene.shapes[i].id, pathAt(L("shapes"), static_cast<qsizetype>(i)) + L(".id"));
    for (std::size_t i = 0; i < scene.keyframes.size(); ++i)
        check(scene.keyframes[i].id, pathAt(L("keyframes"), static_cast<qsizetype>(i)) + L(".id"));
    for (std::size_t i = 0; i < scene.obstacles.size(); ++i)
        check(scene.obstacles[i].def.id, pathAt(L("obstacles"), static_cast<qsizetype>(i)) + L(".id"));
}

void checkShapeRef(const Scene& scene, std::uint32_t id, const QString& path, bool mustBeImage)
{
    const Shape* shape = scene.findShape(id);
    if (!shape)
        throw DocumentError(path, QStringLiteral("names no shape (%1)").arg(id));
    if (mustBeImage && shape->origin != ShapeOrigin::Image)
        throw DocumentError(path, QStringLiteral("shape %1 is not an image").arg(id));
}

Scene readRoot(const QJsonObject& raw)
{
    ObjectReader root(migrateToCurrent(raw), QString());
    root.string(L("format"));
    root.integer(L("version"), 0, kCurrentVersion);

    Scene scene;
    scene.settings = SceneReader::readSettings(root.object(L("settings")).json(), L("settings"));

    auto readList = [&](const char* key, auto readOne) {
        const QString k = L(key);
        if (const auto a = root.optionalArray(k, kMaxItems)) {
            for (qsizetype i = 0; i < a->size(); ++i) {
                const QString p = pathAt(k, i);
                if (!(*a)[i].isObject())
                    throw DocumentError(p, L("must be an object"));
                readOne((*a)[i].toObject(), p);
            }
        }
    };
    readList("sources", [&](const QJsonObject& o, const QString& p) {
        scene.sources.push_back(SceneReader::readSource(o, p, scene.settings));
    });
    readList("forces", [&](const QJsonObject& o, const QString& p) {
        scene.forces.push_back(SceneReader::readForce(o, p, scene.settings));
    });
    readList("shapes", [&](const QJsonObject& o, const QString& p) {
        scene.shapes.push_back(SceneReader::readShape(o, p));
    });
    readList("keyframes", [&](const QJsonObject& o, const QString& p) {
        scene.keyframes.push_back(SceneReader::readKeyframe(o, p, scene.settings));
    });
    readList("obstacles", [&](const QJsonObject& o, const QString& p) {
        scene.obstacles.push_back(SceneReader::readObstacle(o, p));
    });
    if (const auto e = root.optionalObject(L("export")))
        scene.exportSettings = SceneReader::readExportSettings(e->json(), L("export"));
    root.finish();
    SceneReader::validateScene(scene);
    return scene;
}

} // namespace

Settings SceneReader::readSettings(const QJsonObject& json, const QString& path)
{
    ObjectReader r(json, path);
    Settings s;
    s.fps = static_cast<int>(r.integer(L("fps"), 1, kMaxFps));
    s.substeps = static_cast<int>(r.integer(L("substeps"), 1, kMaxSubsteps));
    s.durationFrames = r.integer(L("durationFrames"), 1, kMaxFrames);
    s.seed = static_cast<std::uint64_t>(r.integer(L("seed"), 0, kMaxSeed, 1));
    s.width = static_cast<int>(r.integer(L("width"), 1, kMaxFrameSide, 1280));
    s.height = static_cast<int>(r.integer(L("height"), 1, kMaxFrameSide, 720));
    const sim::Vec4 bg = r.color(L("background"), sim::Vec4(0.0, 0.0, 0.0, 1.0));
    s.background = {bg[0], bg[1], bg[2], bg[3]};
    if (auto view = r.optionalObject(L("view"))) {
        const geometry::Point c = view->point2(L("center"), geometry::Point(0.0, 0.0));
        s.viewCenterX = c.x();
        s.viewCenterY = c.y();
        s.viewHeight = view->real(L("height"), 1e-6, kMaxCoordinate, 2.0);
        view->finish();
    }
    if (auto look = r.optionalObject(L("look"))) {
        s.blend = look->enumeration(L("blend"), blendNames(), render::BlendMode::Additive);
        s.softness = look->real(L("softness"), 0.0, 1.0, 0.6);
        s.exposure = look->real(L("exposure"), 0.0, 1000.0, 1.0);
        s.sizeMultiplier = look->real(L("sizeMultiplier"), 0.0, 1000.0, 1.0);
        s.minRadiusPx = look->real(L("minRadiusPx"), 0.0, 1000.0, 0.75);
        look->finish();
    }
    r.finish();
    return s;
}

ExportSettings SceneReader::readExportSettings(const QJsonObject& json, const QString& path)
{
    ObjectReader r(json, path);
    ExportSettings e;
    e.png = r.boolean(L("png"), true);
    e.ply = r.boolean(L("ply"), false);
    e.csv = r.boolean(L("csv"), false);
    e.video = r.string(L("video"), QString());
    if (!e.video.isEmpty() && !e.video.endsWith(L(".mp4")) && !e.video.endsWith(L(".gif")))
        throw DocumentError(r.pathOf(L("video")), L("must end in .mp4 or .gif"));
    if (r.has(L("firstFrame")))
        e.firstFrame = r.integer(L("firstFrame"), 0, kMaxFrames);
    if (r.has(L("lastFrame")))
        e.lastFrame = r.integer(L("lastFrame"), 0, kMaxFrames);
    if (e.firstFrame && e.lastFrame && *e.lastFrame < *e.firstFrame)
        throw DocumentError(r.pathOf(L("lastFrame")), L("must be >= firstFrame"));
    r.finish();
    return e;
}

Source SceneReader::readSource(const QJsonObject& json, const QString& path, const Settings& settings)
{
    ObjectReader r(json, path);
    Source src;
    sim::SourceDef& d = src.def;
    d.id = static_cast<std::uint32_t>(r.integer(kId, 0, kMaxId));
    d.name = r.name(L("name"));
    if (r.has(L("fromShape")))
        src.fromShape = static_cast<std::uint32_t>(r.integer(L("fromShape"), 0, kMaxId));
    d.shape = r.enumeration(L("shape"), sourceShapeNames(),
                            src.fromShape ? std::optional(sim::SourceShape::Points) : std::nullopt);
    if (src.fromShape && d.shape != sim::SourceShape::Points)
        throw DocumentError(r.pathOf(L("shape")), L("must be \"points\" with fromShape"));
    d.center = r.vec3(L("center"), d.center);
    d.radius = r.real(L("radius"), 0.0, kMaxCoordinate, 1.0);
    d.halfExtents = r.vec3(L("halfExtents"), d.halfExtents);
    for (int i = 0; i < 3; ++i)
        if (d.halfExtents[i] < 0.0)
            throw DocumentError(pathAt(r.pathOf(L("halfExtents")), i), L("must be >= 0"));
    d.points = readPoints3(r, L("points"));
    d.pointColors = readColors(r, L("pointColors"));
    if (!d.pointColors.empty() && d.pointColors.size() != d.points.size())
        throw DocumentError(r.pathOf(L("pointColors")),
                            QStringLiteral("must be empty or have one colour per point (%1)").arg(d.points.size()));
    if (d.shape == sim::SourceShape::Points && !src.fromShape && d.points.empty())
        throw DocumentError(r.pathOf(L("points")), L("is empty (a points source needs points or fromShape)"));
    d.count = static_cast<std::uint64_t>(r.integer(L("count"), 0, kMaxParticles, 1000));
    d.emission = r.enumeration(L("emission"), emissionNames(), sim::EmissionMode::AllAtStart);
    d.rate = r.real(L("rate"), 0.0, 1e9, 1000.0);
    if (d.emission == sim::EmissionMode::Rate && d.rate <= 0.0)
        throw DocumentError(r.pathOf(L("rate")), L("must be > 0"));
    src.startFrame = r.frame(L("startFrame"), settings.substeps, 0.0);
    d.color = r.color(L("color"), d.color);
    d.colorJitter = r.real(L("colorJitter"), 0.0, 1.0, 0.0);
    d.size = r.real(L("size"), 0.0, kMaxCoordinate, 1.0);
    d.sizeJitter = r.real(L("sizeJitter"), 0.0, 1.0, 0.0);
    d.velocity = r.vec3(L("velocity"), d.velocity);
    d.velocityJitter = r.real(L("velocityJitter"), 0.0, kMaxCoordinate, 0.0);
    d.positionJitter = r.real(L("positionJitter"), 0.0, kMaxCoordinate, 0.0);
    r.finish();
    return src;
}

Force SceneReader::readForce(const QJsonObject& json, const QString& path, const Settings& settings)
{
    ObjectReader r(json, path);
    Force f;
    sim::ForceDef& d = f.def;
    d.id = static_cast<std::uint32_t>(r.integer(kId, 0, kMaxId));
    d.name = r.name(L("name"));
    d.kind = r.enumeration(L("kind"), forceKindNames());
    d.enabled = r.boolean(L("enabled"), true);
    d.strength = r.real(L("strength"), -kMaxCoordinate, kMaxCoordinate, 1.0);
    d.direction = r.vec3(L("direction"), d.direction);
    d.center = r.vec3(L("center"), d.center);
    d.axis = r.vec3(L("axis"), d.axis);
    if (d.kind == sim::ForceKind::Vortex && d.axis.norm() == 0.0)
        throw DocumentError(r.pathOf(L("axis")), L("must not be zero"));
    d.falloff = r.real(L("falloff"), 1e-9, kMaxCoordinate, 0.1);
    d.linear = r.real(L("linear"), 0.0, kMaxCoordinate, 0.5);
    d.quadratic = r.real(L("quadratic"), 0.0, kMaxCoordinate, 0.0);
    d.velocity = r.vec3(L("velocity"), d.velocity);
    d.frequency = r.real(L("frequency"), 0.0, kMaxCoordinate, 1.0);
    d.octaves = static_cast<int>(r.integer(L("octaves"), 1, 8, 1));
    d.speed = r.real(L("speed"), 0.0, kMaxCoordinate, 1.0);
    d.seed = static_cast<std::uint64_t>(r.integer(L("seed"), 0, kMaxSeed, 0));
    d.decay = r.real(L("decay"), 1e-9, kMaxCoordinate, 1.0);
    if (auto region = r.optionalObject(L("region")))
        d.region = readRegion(*region);
    f.startFrame = r.frame(L("startFrame"), settings.substeps, 0.0);
    if (r.has(L("endFrame"))) {
        f.endFrame = r.frame(L("endFrame"), settings.substeps);
        if (*f.endFrame <= f.startFrame)
            throw DocumentError(r.pathOf(L("endFrame")), L("must be after startFrame"));
    }
    r.finish();
    return f;
}

Shape SceneReader::readShape(const QJsonObject& json, const QString& path)
{
    ObjectReader r(json, path);
    Shape s;
    s.id = static_cast<std::uint32_t>(r.integer(kId, 0, kMaxId));
    s.name = r.name(L("name"));
    s.origin = r.enumeration(L("origin"), originNames());
    switch (s.origin) {
    case ShapeOrigin::Drawn:
        s.polygons = readPolygons(r.array(L("polygons"), kMaxItems), r.pathOf(L("polygons")));
        break;
    case ShapeOrigin::Text: {
        ObjectReader t = r.object(L("text"));
        s.text.text = t.string(L("text"));
        if (s.text.text.trimmed().isEmpty())
            throw DocumentError(t.pathOf(L("text")), L("is empty"));
        s.text.fontFamily = t.string(L("fontFamily"), s.text.fontFamily);
        if (auto file = t.optionalObject(L("fontFile"))) {
            s.text.fontFile = readAsset(*file);
            file->finish();
        }
        s.text.pixelSize = t.real(L("pixelSize"), 1.0, 10000.0, 100.0);
        s.text.weight = static_cast<int>(t.integer(L("weight"), 100, 900, 400));
        s.text.italic = t.boolean(L("italic"), false);
        t.finish();
        break;
    }
    case ShapeOrigin::Svg: {
        ObjectReader v = r.object(L("svg"));
        s.asset = readAsset(v);
        s.outlineStrokes = v.boolean(L("outlineStrokes"), true);
        v.finish();
        break;
    }
    case ShapeOrigin::Image: {
        ObjectReader v = r.object(L("image"));
        s.asset = readAsset(v);
        s.image.channel = v.enumeration(L("channel"), channelNames(), ImageChannel::Alpha);
        s.image.threshold = v.real(L("threshold"), 1e-6, 1.0, 0.5);
        s.image.stride = static_cast<int>(v.integer(L("stride"), 1, 4096, 1));
        s.image.count = static_cast<std::uint64_t>(v.integer(L("count"), 0, kMaxPoints, 0));
        s.image.seed = static_cast<std::uint64_t>(v.integer(L("seed"), 0, kMaxSeed, 0));
        v.finish();
        break;
    }
    }
    if (auto p = r.optionalObject(L("placement"))) {
        if (auto fit = p->optionalObject(L("fit"))) {
            geometry::Bounds b;
            b.min = fit->point2(L("min"));
            b.max = fit->point2(L("max"));
            b.empty = false;
            if (!(b.max.x() > b.min.x()) || !(b.max.y() > b.min.y()))
                throw DocumentError(fit->pathOf(L("max")), L("must be above and right of min"));
            const double room = std::min(b.max.x() - b.min.x(), b.max.y() - b.min.y());
            s.placement.fitMargin = p->real(L("fitMargin"), 0.0, room / 2.0 * (1.0 - 1e-9), 0.0);
            s.placement.fit = b;
        }
        s.placement.fitMargin = p->real(L("fitMargin"), 0.0, kMaxCoordinate, s.placement.fitMargin);
        s.placement.scale = p->real(L("scale"), 1e-9, kMaxCoordinate, 1.0);
        s.placement.rotationDegrees = p->real(L("rotationDegrees"), -360000.0, 360000.0, 0.0);
        const geometry::Point offset = p->point2(L("offset"), geometry::Point(0.0, 0.0));
        s.placement.offsetX = offset.x();
        s.placement.offsetY = offset.y();
        p->finish();
    }
    r.finish();
    return s;
}

Keyframe SceneReader::readKeyframe(const QJsonObject& json, const QString& path, const Settings& settings)
{
    ObjectReader r(json, path);
    const int sub = settings.substeps;
    Keyframe k;
    k.id = static_cast<std::uint32_t>(r.integer(kId, 0, kMaxId));
    k.name = r.name(L("name"));
    k.kind = r.enumeration(L("kind"), keyframeKindNames());
    k.enabled = r.boolean(L("enabled"), true);
    k.activation = r.frame(L("activation"), sub);
    k.arrival = r.frame(L("arrival"), sub);
    if (k.arrival <= k.activation)
        throw DocumentError(r.pathOf(L("arrival")), L("must be after activation"));
    if (auto w = r.optionalObject(L("weight")))
        k.weight = readWeight(*w);
    k.rMin = r.real(L("rMin"), 0.0, 1.0 - 1e-12, 0.0);
    if (auto s = r.optionalObject(L("selection")))
        k.selection = readSelection(*s);
    if (auto t = r.optionalObject(L("target")))
        k.target = readTarget(*t, sub);
    else if (k.kind == sim::KeyframeKind::Position)
        throw DocumentError(r.pathOf(L("target")), L("is missing (a position keyframe needs a target)"));
    if (k.kind == sim::KeyframeKind::Position && k.target.kind == TargetKind::Snapshot
        && k.target.snapshotFrame > k.activation)
        throw DocumentError(r.pathOf(L("target")) + L(".snapshotFrame"), L("must be at or before activation"));
    if (auto h = r.optionalObject(L("hold")))
        k.hold = readHold(*h, sub);
    if (auto rel = r.optionalObject(L("release")))
        k.release = readRelease(*rel);
    if (auto a = r.optionalObject(L("attributes")))
        readAttributes(*a, k);
    else if (k.kind == sim::KeyframeKind::Attribute)
        throw DocumentError(r.pathOf(L("attributes")), L("is missing (an attribute keyframe needs it)"));
    if (auto d = r.optionalObject(L("density")))
        k.density = readDensity(*d);
    else if (k.kind == sim::KeyframeKind::Density)
        throw DocumentError(r.pathOf(L("density")), L("is missing (a density keyframe needs it)"));
    if (auto p = r.optionalObject(L("plausibility")))
        k.plausibility = readPlausibility(*p);
    r.finish();
    return k;
}

Obstacle SceneReader::readObstacle(const QJsonObject& json, const QString& path)
{
    ObjectReader r(json, path);
    Obstacle o;
    sim::ObstacleDef& d = o.def;
    d.id = static_cast<std::uint32_t>(r.integer(kId, 0, kMaxId));
    d.name = r.name(L("name"));
    d.kind = r.enumeration(L("kind"), obstacleKindNames());
    d.enabled = r.boolean(L("enabled"), d.enabled);
    const geometry::Point c = r.point2(L("center"), geometry::Point(0.0, 0.0));
    d.center = sim::Vec3(c.x(), c.y(), 0.0);
    d.radius = positive(r, L("radius"), kMaxCoordinate, d.radius);
    if (d.kind == sim::ObstacleKind::Polygon || r.has(L("fromShape")))
        o.fromShape = static_cast<std::uint32_t>(r.integer(L("fromShape"), 0, kMaxId));
    d.restitution = r.real(L("restitution"), 0.0, 1.0, d.restitution);
    d.friction = r.real(L("friction"), 0.0, 1.0, d.friction);
    r.finish();
    return o;
}

void SceneReader::validateScene(const Scene& scene)
{
    for (const auto& [list, size] : {std::pair{"sources", scene.sources.size()}, {"forces", scene.forces.size()},
                                     {"shapes", scene.shapes.size()}, {"keyframes", scene.keyframes.size()},
                                     {"obstacles", scene.obstacles.size()}})
        if (size > static_cast<std::size_t>(kMaxItems))
            throw DocumentError(L(list), QStringLiteral("has too many items (%1 > %2)").arg(size).arg(kMaxItems));
    checkUniqueIds(scene);

    std::int64_t particles = 0;
    for (std::size_t i = 0; i < scene.sources.size(); ++i) {
        const Source& s = scene.sources[i];
        const QString p = pathAt(L("sources"), static_cast<qsizetype>(i));
        if (s.fromShape)
            checkShapeRef(scene, *s.fromShape, p + L(".fromShape"), false);
        const std::int64_t n = s.def.shape == sim::SourceShape::Points && !s.fromShape
            ? static_cast<std::int64_t>(s.def.points.size())
            : static_cast<std::int64_t>(s.def.count);
        particles += n;
        if (particles > kMaxParticles)
            throw DocumentError(p + L(".count"), QStringLiteral("brings the scene over %1 particles").arg(kMaxParticles));
        if (s.startFrame >= static_cast<double>(scene.settings.durationFrames))
            throw DocumentError(p + L(".startFrame"), L("is after the end of the scene (settings.durationFrames)"));
    }
    for (std::size_t i = 0; i < scene.keyframes.size(); ++i) {
        const Keyframe& k = scene.keyframes[i];
        const QString p = pathAt(L("keyframes"), static_cast<qsizetype>(i));
        if (k.kind == sim::KeyframeKind::Position
            && (k.target.kind == TargetKind::Shape || k.target.kind == TargetKind::Image))
            checkShapeRef(scene, k.target.shape, p + L(".target.shape"), k.target.kind == TargetKind::Image);
        if (k.kind == sim::KeyframeKind::Position && k.target.kind == TargetKind::Shape && k.target.morphFrom)
            checkShapeRef(scene, *k.target.morphFrom, p + L(".target.morphFrom"), false);
        if (k.kind == sim::KeyframeKind::Attribute && k.colorsFromImage)
            checkShapeRef(scene, *k.colorsFromImage, p + L(".attributes.colorsFromImage"), true);
        if (k.kind == sim::KeyframeKind::Density)
            for (std::size_t a = 0; a < k.density.areas.size(); ++a)
                checkShapeRef(scene, k.density.areas[a].shape,
                              pathAt(p + L(".density.areas"), static_cast<qsizetype>(a)) + L(".shape"), false);
        if (k.selection.mode == sim::SelectionMode::Group && !scene.findSource(k.selection.group))
            throw DocumentError(p + L(".selection.group"), QStringLiteral("names no source (%1)").arg(k.selection.group));
    }
    for (std::size_t i = 0; i < scene.obstacles.size(); ++i)
        if (const auto& shape = scene.obstacles[i].fromShape)
            checkShapeRef(scene, *shape, pathAt(L("obstacles"), static_cast<qsizetype>(i)) + L(".fromShape"), false);
    const auto& e = scene.exportSettings;
    if (e.lastFrame && *e.lastFrame >= scene.settings.durationFrames)
        throw DocumentError(L("export.lastFrame"), L("is beyond the end of the scene (settings.durationFrames)"));
    if (e.firstFrame && *e.firstFrame >= scene.settings.durationFrames)
        throw DocumentError(L("export.firstFrame"), L("is beyond the end of the scene (settings.durationFrames)"));
}

Scene SceneReader::read(const QByteArray& json)
{
    if (json.size() > kMaxFileBytes)
        throw DocumentError(QString(), QStringLiteral("document is too large (%1 bytes > %2)").arg(json.size()).arg(kMaxFileBytes));
    scanJson(json);
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &error);
    if (error.error != QJsonParseError::NoError)
        throw DocumentError(QString(), QStringLiteral("not valid JSON at offset %1: %2").arg(error.offset).arg(error.errorString()));
    if (!doc.isObject())
        throw DocumentError(QString(), L("not a keyswarm document (the top level must be a JSON object)"));
    const QJsonObject root = doc.object();
    if (root.value(L("format")) != QJsonValue(L(kFormatName)))
        throw DocumentError(L("format"), QStringLiteral("must be \"%1\"").arg(L(kFormatName)));
    return readRoot(root);
}

Scene SceneReader::readFile(const QString& path)
{
    QFile file(path);
    const QString name = QFileInfo(path).fileName();
    if (!file.open(QIODevice::ReadOnly))
        throw DocumentError(QString(), QStringLiteral("%1: cannot open (%2)").arg(path, file.errorString()));
    if (file.size() > kMaxFileBytes)
        throw DocumentError(QString(), QStringLiteral("%1: too large (%2 bytes > %3)").arg(path).arg(file.size()).arg(kMaxFileBytes));
    return read(file.readAll());
}

} // namespace ks::doc
