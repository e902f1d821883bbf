#include "render/export_manifest.h"

#include "render/atomic_file.h"
#include "render/camera_motion_json.h"
#include "render/camera_path.h"

#include <QCryptographicHash>
#include <QJsonArray>
#include <QJsonDocument>
#include <cmath>
#include <tuple>
#include <utility>

namespace ks::render {

namespace {

// Frame numbers and counts travel as JSON doubles: exact up to 2^53, far above any real export.
QJsonValue integer(std::int64_t v)
{
    return QJsonValue(static_cast<double>(v));
}

constexpr double kMaxExactInteger = 9007199254740992.0; // 2^53

/// A manifest only names files beside it: a path ("../x", "/etc/passwd", "a/b") would let a cache
/// folder make `render --from-cache` read anything on the machine.
bool isPlainFileName(const QString& name)
{
    if (name == QLatin1String(".") || name == QLatin1String(".."))
        return false;
    for (const QChar c : name)
        if (c == QLatin1Char('/') || c == QLatin1Char('\\') || c.unicode() < 0x20)
            return false;
    return true;
}

bool readInteger(const QJsonObject& json, const char* key, const QString& where, std::int64_t& out,
                 QString* error)
{
    const QJsonValue v = json.value(QLatin1String(key));
    const double d = v.toDouble(-1.5);
    // Within +-2^53 before the cast: a cast of 1e300 to an integer is undefined.
    if (!v.isDouble() || !(std::fabs(d) <= kMaxExactInteger) ||
        d != static_cast<double>(static_cast<std::int64_t>(d))) {
        if (error)
            *error = QStringLiteral("%1%2: must be an integer").arg(where, QLatin1String(key));
        return false;
    }
    out = static_cast<std::int64_t>(d);
    return true;
}

bool readNumber(const QJsonObject& json, const char* key, const QString& where, double& out, QString* error)
{
    const QJsonValue v = json.value(QLatin1String(key));
    if (!v.isDouble()) {
        if (error)
            *error = QStringLiteral("%1%2: must be a number").arg(where, QLatin1String(key));
        return false;
    }
    out = v.toDouble();
    return true;
}

QJsonObject view3dToJson(const Camera3D& v)
{
    const auto vec = [](const Eigen::Vector3d& p) { return QJsonArray{p.x(), p.y(), p.z()}; };
    return QJsonObject{{"position", vec(v.position)},
                       {"target", vec(v.target)},
                       {"up", vec(v.up)},
                       {"projection", v.projection == Projection::Perspective ? "perspective" : "orthographic"},
                       {"fov", v.fovDegrees},
                       {"orthoHeight", v.orthoHeight}};
}

QJsonObject cameraToJson(const Camera& c)
{
    QJsonObject o;
    o["centerX"] = c.centerX;
    o["centerY"] = c.centerY;
    o["visibleHeight"] = c.visibleHeight;
    o["width"] = c.width;
    o["height"] = c.height;
    if (c.view3d)
        o["view3d"] = view3dToJson(*c.view3d);
    return o;
}

/// A 3D camera at `where` ("camera.view3d."; absent in manifests of 2D renders and older ones).
bool view3dFromJson(const QJsonObject& o, const QString& where, Camera3D& v, QString* error)
{
    for (const auto& [key, out] : {std::pair{"position", &v.position}, {"target", &v.target}, {"up", &v.up}}) {
        const QJsonArray a = o.value(QLatin1String(key)).toArray();
        if (a.size() != 3 || !a[0].isDouble() || !a[1].isDouble() || !a[2].isDouble()) {
            if (error)
                *error = QStringLiteral("%1%2: must be three numbers").arg(where, QLatin1String(key));
            return false;
        }
        *out = {a[0].toDouble(), a[1].toDouble(), a[2].toDouble()};
    }
    const QString projection = o.value(QLatin1String("projection")).toString();
    if (projection != QLatin1String("perspective") && projection != QLatin1String("orthographic")) {
        if (error)
            *error = where + QStringLiteral("projection: must be perspective or orthographic");
        return false;
    }
    v.projection = projection == QLatin1String("perspective") ? Projection::Perspective : Projection::Orthographic;
    return readNumber(o, "fov", where, v.fovDegrees, error) && readNumber(o, "orthoHeight", where, v.orthoHeight, error);
}

std::optional<Camera> cameraFromJson(const QJsonObject& o, QString* error)
{
    const QString where = QStringLiteral("camera.");
    Camera c;
    std::int64_t w = 0, h = 0;
    if (!readNumber(o, "centerX", where, c.centerX, error) || !readNumber(o, "centerY", where, c.centerY, error) ||
        !readNumber(o, "visibleHeight", where, c.visibleHeight, error) ||
        !readInteger(o, "width", where, w, error) || !readInteger(o, "height", where, h, error))
        return std::nullopt;
    if (w < 1 || h < 1 || w > Camera::kMaxSide || h > Camera::kMaxSide) {
        if (error)
            *error = QStringLiteral("camera: %1x%2 is not a frame size").arg(w).arg(h);
        return std::nullopt;
    }
    c.width = static_cast<int>(w);
    c.height = static_cast<int>(h);
    if (o.contains(QLatin1String("view3d"))) {
        Camera3D v;
        if (!view3dFromJson(o.value(QLatin1String("view3d")).toObject(), where + QStringLiteral("view3d."), v, error))
            return std::nullopt;
        c.view3d = v;
    }
    if (const QString problem = c.validate(); !problem.isEmpty()) {
        if (error)
            *error = problem;
        return std::nullopt;
    }
    return c;
}

QJsonArray vectorJson(const Eigen::Vector3d& v)
{
    return QJsonArray{v.x(), v.y(), v.z()};
}

bool readVector(const QJsonObject& o, const char* key, const QString& where, Eigen::Vector3d& out, QString* error)
{
    const QJsonArray a = o.value(QLatin1String(key)).toArray();
    if (a.size() != 3 || !a[0].isDouble() || !a[1].isDouble() || !a[2].isDouble()) {
        if (error)
            *error = QStringLiteral("%1%2: must be 3 numbers").arg(where, QLatin1String(key));
        return false;
    }
    out = {a[0].toDouble(), a[1].toDouble(), a[2].toDouble()};
    return true;
}

/// The volumetric look's settings; lights keep the document's doubles.
QJsonObject volumetricToJson(const RenderSettings& r)
{
    QJsonObject o;
    QJsonArray lights;
    for (const Light& l : r.lights) {
        QJsonObject light;
        light["kind"] = l.kind == LightKind::Point ? QStringLiteral("point") : QStringLiteral("directional");
        light["direction"] = vectorJson(l.direction);
        light["position"] = vectorJson(l.position);
        light["color"] = vectorJson(l.color);
        light["intensity"] = l.intensity;
        lights.append(light);
    }
    o["lights"] = lights;
    o["ambient"] = QJsonArray{static_cast<double>(r.ambient[0]), static_cast<double>(r.ambient[1]),
                              static_cast<double>(r.ambient[2])};
    o["absorption"] = static_cast<double>(r.absorption);
    o["phaseG"] = static_cast<double>(r.phaseG);
    o["emission"] = static_cast<double>(r.emission);
    o["attenuationMapSize"] = r.attenuationMapSize;
    return o;
}

bool volumetricFromJson(const QJsonObject& o, RenderSettings& r, QString* error)
{
    const QString where = QStringLiteral("render.volumetric.");
    r.shading = Shading::Volumetric;
    const QJsonArray lights = o.value("lights").toArray();
    if (lights.size() > kMaxLights) {
        if (error)
            *error = QStringLiteral("render.volumetric.lights: more than %1 lights").arg(kMaxLights);
        return false;
    }
    r.lights.clear();
    for (qsizetype i = 0; i < lights.size(); ++i) {
        const QJsonObject lo = lights[i].toObject();
        const QString at = where + QStringLiteral("lights[%1].").arg(i);
        Light l;
        const QString kind = lo.value("kind").toString();
        if (kind != QLatin1String("point") && kind != QLatin1String("directional")) {
            if (error)
                *error = at + QStringLiteral("kind: expected \"directional\" or \"point\"");
            return false;
        }
        l.kind = kind == QLatin1String("point") ? LightKind::Point : LightKind::Directional;
        if (!readVector(lo, "direction", at, l.direction, error) || !readVector(lo, "position", at, l.position, error) ||
            !readVector(lo, "color", at, l.color, error) || !readNumber(lo, "intensity", at, l.intensity, error))
            return false;
        r.lights.push_back(l);
    }
    Eigen::Vector3d ambient;
    double absorption = 0, phaseG = 0, emission = 0, mapSize = 0;
    if (!readVector(o, "ambient", where, ambient, error) || !readNumber(o, "absorption", where, absorption, error) ||
        !readNumber(o, "phaseG", where, phaseG, error) || !readNumber(o, "emission", where, emission, error) ||
        !readNumber(o, "attenuationMapSize", where, mapSize, error))
        return false;
    for (int c = 0; c < 3; ++c)
        r.ambient[static_cast<std::size_t>(c)] = static_cast<float>(ambient[c]);
    r.absorption = static_cast<float>(absorption);
    r.phaseG = static_cast<float>(phaseG);
    r.emission = static_cast<float>(emission);
    r.attenuationMapSize = mapSize >= 0 && mapSize <= 1 << 20 ? static_cast<int>(mapSize) : -1;
    return true;
}

// Floats travel as doubles; Qt writes the shortest text that reads back to the same double, so
// the float comes back bit for bit.
QJsonObject lookToJson(const RenderSettings& r)
{
    QJsonObject o;
    QJsonArray background;
    for (float channel : r.background)
        background.append(static_cast<double>(channel));
    o["background"] = background;
    o["blend"] = r.blend == BlendMode::Alpha ? QStringLiteral("alpha") : QStringLiteral("additive");
    o["softness"] = static_cast<double>(r.softness);
    o["exposure"] = static_cast<double>(r.exposure);
    o["sizeMultiplier"] = static_cast<double>(r.sizeMultiplier);
    o["minRadiusPx"] = static_cast<double>(r.minRadiusPx);
    if (r.shading == Shading::Volumetric) // the additive look's manifest stays as it was
        o["volumetric"] = volumetricToJson(r);
    // The look effects only when on, so manifests of plain renders stay as they were.
    if (r.motionBlur.enabled())
        o["motionBlur"] = QJsonObject{{"shutterDegrees", static_cast<double>(r.motionBlur.shutterDegrees)},
                                      {"samples", r.motionBlur.samples}};
    if (r.depthOfField.enabled())
        o["depthOfField"] = QJsonObject{{"focusDistance", static_cast<double>(r.depthOfField.focusDistance)},
                                        {"fStop", static_cast<double>(r.depthOfField.fStop)}};
    if (r.glow.enabled())
        o["glow"] = QJsonObject{{"threshold", static_cast<double>(r.glow.threshold)},
                                {"radius", static_cast<double>(r.glow.radius)},
                                {"intensity", static_cast<double>(r.glow.intensity)}};
    // The sprite only when not the disc; an image sprite carries its picture's bytes, so the cache
    // draws without the document. The seed is text: it may exceed a double's exact integers.
    if (r.sprite.kind != SpriteKind::Disc) {
        QJsonObject sprite{{"kind", r.sprite.kind == SpriteKind::Image ? QStringLiteral("image") : QStringLiteral("gaussian")},
                           {"rotationJitter", static_cast<double>(r.sprite.rotationJitter)},
                           {"spin", static_cast<double>(r.sprite.spin)},
                           {"seed", QString::number(r.sprite.seed)}};
        if (r.sprite.image)
            sprite["image"] = QString::fromLatin1(r.sprite.image->bytes().toBase64());
        o["sprite"] = sprite;
    }
    return o;
}

/// The manifest's "render.sprite" (absent: the disc).
bool spriteFromJson(const QJsonObject& o, RenderSettings& r, QString* error)
{
    auto fail = [error](const QString& message) {
        if (error)
            *error = message;
        return false;
    };
    if (!o.contains(QLatin1String("sprite")))
        return true;
    const QJsonObject g = o.value(QLatin1String("sprite")).toObject();
    const QString where = QStringLiteral("render.sprite.");
    const QString kind = g.value(QLatin1String("kind")).toString();
    if (kind == QLatin1String("gaussian"))
        r.sprite.kind = SpriteKind::Gaussian;
    else if (kind == QLatin1String("image"))
        r.sprite.kind = SpriteKind::Image;
    else
        return fail(QStringLiteral("render.sprite.kind: expected \"gaussian\" or \"image\""));
    double jitter = 0, spin = 0;
    if (!readNumber(g, "rotationJitter", where, jitter, error) || !readNumber(g, "spin", where, spin, error))
        return false;
    r.sprite.rotationJitter = static_cast<float>(jitter);
    r.sprite.spin = static_cast<float>(spin);
    bool ok = false;
    r.sprite.seed = g.value(QLatin1String("seed")).toString().toULongLong(&ok);
    if (!ok)
        return fail(QStringLiteral("render.sprite.seed: must be a whole number as text"));
    if (r.sprite.kind == SpriteKind::Image) {
        const QByteArray text = g.value(QLatin1String("image")).toString().toLatin1();
        const auto decoded = QByteArray::fromBase64Encoding(text, QByteArray::AbortOnBase64DecodingErrors);
        if (!decoded || decoded.decoded.isEmpty())
            return fail(QStringLiteral("render.sprite.image: must be the picture's bytes in base64"));
        QString reason;
        r.sprite.image = SpriteImage::decode(*decoded, &reason);
        if (!r.sprite.image)
            return fail(QStringLiteral("render.sprite.image: ") + reason);
    }
    return true;
}

/// The optional look effects of a manifest's "render" object (absent: off).
bool lookEffectsFromJson(const QJsonObject& o, RenderSettings& r, QString* error)
{
    const auto group = [&](const char* key, std::initializer_list<std::pair<const char*, double*>> numbers) {
        if (!o.contains(QLatin1String(key)))
            return true;
        const QJsonObject g = o.value(QLatin1String(key)).toObject();
        const QString where = QStringLiteral("render.%1.").arg(QLatin1String(key));
        for (const auto& [name, out] : numbers)
            if (!readNumber(g, name, where, *out, error))
                return false;
        return true;
    };
    double shutter = 0, samples = 0, focus = 0, fStop = 0, threshold = 0, radius = 0, intensity = 0;
    if (!group("motionBlur", {{"shutterDegrees", &shutter}, {"samples", &samples}}) ||
        !group("depthOfField", {{"focusDistance", &focus}, {"fStop", &fStop}}) ||
        !group("glow", {{"threshold", &threshold}, {"radius", &radius}, {"intensity", &intensity}}))
        return false;
    if (o.contains(QLatin1String("motionBlur"))) {
        if (!(samples >= 2 && samples <= 64) || samples != std::floor(samples)) {
            if (error)
                *error = QStringLiteral("render.motionBlur.samples: must be an integer in 2..64");
            return false;
        }
        r.motionBlur.shutterDegrees = static_cast<float>(shutter);
        r.motionBlur.samples = static_cast<int>(samples);
    }
    if (o.contains(QLatin1String("depthOfField")))
        r.depthOfField = {static_cast<float>(focus), static_cast<float>(fStop)};
    if (o.contains(QLatin1String("glow")))
        r.glow = {static_cast<float>(threshold), static_cast<float>(radius), static_cast<float>(intensity)};
    return true;
}

std::optional<RenderSettings> lookFromJson(const QJsonObject& o, QString* error)
{
    auto fail = [error](const QString& message) -> std::optional<RenderSettings> {
        if (error)
            *error = message;
        return std::nullopt;
    };
    const QString where = QStringLiteral("render.");
    RenderSettings r;
    const QJsonArray background = o.value("background").toArray();
    if (background.size() != 4)
        return fail(QStringLiteral("render.background: must be 4 numbers (linear RGBA)"));
    for (qsizetype i = 0; i < 4; ++i) {
        if (!background[i].isDouble())
            return fail(QStringLiteral("render.background[%1]: must be a number").arg(i));
        r.background[static_cast<std::size_t>(i)] = static_cast<float>(background[i].toDouble());
    }
    const QString blend = o.value("blend").toString();
    if (blend == QLatin1String("alpha"))
        r.blend = BlendMode::Alpha;
    else if (blend == QLatin1String("additive"))
        r.blend = BlendMode::Additive;
    else
        return fail(QStringLiteral("render.blend: expected \"additive\" or \"alpha\""));
    double softness = 0, exposure = 0, sizeMultiplier = 0, minRadius = 0;
    if (!readNumber(o, "softness", where, softness, error) || !readNumber(o, "exposure", where, exposure, error) ||
        !readNumber(o, "sizeMultiplier", where, sizeMultiplier, error) ||
        !readNumber(o, "minRadiusPx", where, minRadius, error))
        return std::nullopt;
    r.softness = static_cast<float>(softness);
    r.exposure = static_cast<float>(exposure);
    r.sizeMultiplier = static_cast<float>(sizeMultiplier);
    r.minRadiusPx = static_cast<float>(minRadius);
    if (o.contains(QLatin1String("volumetric")) &&
        !volumetricFromJson(o.value(QLatin1String("volumetric")).toObject(), r, error))
        return std::nullopt;
    if (!lookEffectsFromJson(o, r, error))
        return std::nullopt;
    if (!spriteFromJson(o, r, error))
        return std::nullopt;
    if (const QString problem = r.validate(); !problem.isEmpty())
        return fail(problem);
    return r;
}

} // namespace

QJsonObject ExportManifest::toJson() const
{
    QJsonObject json;
    json["format"] = "keyswarm-export";
    json["version"] = kVersion;
    json["generator"] = generator;
    json["scene"] = scene;
    json["sceneHash"] = sceneHash;
    json["fps"] = fps;
    json["width"] = width;
    json["height"] = height;
    json["firstFrame"] = integer(firstFrame);
    json["lastFrame"] = integer(lastFrame);
    json["particleCount"] = integer(static_cast<std::int64_t>(particleCount));
    QJsonArray frameArray;
    for (const ManifestFrame& f : frames) {
        QJsonObject o;
        o["frame"] = integer(f.frame);
        if (!f.png.isEmpty())
            o["png"] = f.png;
        if (!f.ply.isEmpty())
            o["ply"] = f.ply;
        if (!f.csv.isEmpty())
            o["csv"] = f.csv;
        if (!f.exr.isEmpty())
            o["exr"] = f.exr;
        if (!f.vdb.isEmpty())
            o["vdb"] = f.vdb;
        if (f.view3d)
            o["view3d"] = view3dToJson(*f.view3d);
        o["particleCount"] = integer(static_cast<std::int64_t>(f.particleCount));
        frameArray.append(o);
    }
    json["frames"] = frameArray;
    QJsonArray keyArray;
    for (const ManifestKeyframe& k : keyframes) {
        QJsonObject o;
        o["id"] = k.id;
        o["name"] = k.name;
        o["kind"] = k.kind;
        o["activationFrame"] = integer(k.activationFrame);
        o["arrivalFrame"] = integer(k.arrivalFrame);
        keyArray.append(o);
    }
    json["keyframes"] = keyArray;
    if (!video.isEmpty())
        json["video"] = video;
    if (!audioFile.isEmpty()) {
        QJsonObject audio;
        audio["file"] = audioFile;
        audio["offsetFrames"] = integer(audioOffsetFrames);
        audio["gain"] = audioGain;
        json["audio"] = audio;
    }
    if (camera)
        json["camera"] = cameraToJson(*camera);
    if (look)
        json["render"] = lookToJson(*look);
    if (!cameraMotion.empty())
        json["cameraMotion"] = cameraMotionToJson(cameraMotion);
    if (voxelSize)
        json["voxelSize"] = *voxelSize;
    json["complete"] = complete;
    if (stoppedAtFrame) {
        json["stoppedAtFrame"] = integer(*stoppedAtFrame);
        json["stopReason"] = stopReason;
    }
    return json;
}

std::optional<ExportManifest> ExportManifest::fromJson(const QJsonObject& json, QString* error)
{
    auto fail = [error](const QString& message) -> std::optional<ExportManifest> {
        if (error)
            *error = message;
        return std::nullopt;
    };
    if (json.value("format").toString() != QLatin1String("keyswarm-export"))
        return fail(QStringLiteral("format: expected \"keyswarm-export\""));
    if (json.value("version").toInt(-1) != kVersion)
        return fail(QStringLiteral("version: expected %1").arg(kVersion));
    ExportManifest m;
    for (const auto& [key, target] : {std::pair{"generator", &m.generator}, std::pair{"scene", &m.scene},
                                      std::pair{"sceneHash", &m.sceneHash}, std::pair{"video", &m.video},
                                      std::pair{"stopReason", &m.stopReason}}) {
        const QJsonValue value = json.value(QLatin1String(key));
        if (!value.isUndefined() && !value.isString())
            return fail(QStringLiteral("%1: must be a string").arg(QLatin1String(key)));
        *target = value.toString();
    }
    if (const QJsonValue audio = json.value("audio"); !audio.isUndefined()) {
        const QJsonObject a = audio.toObject();
        if (!audio.isObject() || !a.value("file").isString() || a.value("file").toString().isEmpty())
            return fail(QStringLiteral("audio.file: must be a file name (a non-empty string)"));
        m.audioFile = a.value("file").toString();
        if (!readInteger(a, "offsetFrames", QStringLiteral("audio."), m.audioOffsetFrames, error))
            return std::nullopt;
        const QJsonValue gain = a.value("gain");
        if (!gain.isDouble() || !(gain.toDouble() >= 0.0))
            return fail(QStringLiteral("audio.gain: must be a number >= 0"));
        m.audioGain = gain.toDouble();
    }
    std::int64_t v = 0;
    const QString top;
    // The ranges an export can write (ExportDef::validate, Camera::kMaxSide).
    for (auto [key, target, most] : {std::tuple<const char*, int*, int>{"fps", &m.fps, kMaxFps},
                                     {"width", &m.width, Camera::kMaxSide},
                                     {"height", &m.height, Camera::kMaxSide}}) {
        if (!readInteger(json, key, top, v, error))
            return std::nullopt;
        if (v < 1 || v > most)
            return fail(QStringLiteral("%1: %2 is outside 1..%3").arg(QLatin1String(key)).arg(v).arg(most));
        *target = static_cast<int>(v);
    }
    if (!readInteger(json, "firstFrame", top, m.firstFrame, error) ||
        !readInteger(json, "lastFrame", top, m.lastFrame, error) ||
        !readInteger(json, "particleCount", top, v, error))
        return std::nullopt;
    if (v < 0)
        return fail(QStringLiteral("particleCount: must not be negative"));
    m.particleCount = static_cast<std::uint64_t>(v);
    const QJsonValue framesValue = json.value("frames");
    if (!framesValue.isArray())
        return fail(QStringLiteral("frames: must be a list"));
    const QJsonArray frameArray = framesValue.toArray();
    for (qsizetype i = 0; i < frameArray.size(); ++i) {
        const QString where = QStringLiteral("frames[%1].").arg(i);
        if (!frameArray[i].isObject())
            return fail(QStringLiteral("frames[%1]: must be an object").arg(i));
        const QJsonObject o = frameArray[i].toObject();
        ManifestFrame f;
        if (!readInteger(o, "frame", where, f.frame, error) ||
            !readInteger(o, "particleCount", where, v, error))
            return std::nullopt;
        if (f.frame < 0 || f.frame > kMaxFrameNumber)
            return fail(QStringLiteral("%1frame: %2 is outside 0..%3").arg(where).arg(f.frame).arg(kMaxFrameNumber));
        if (v < 0)
            return fail(where + QStringLiteral("particleCount: must not be negative"));
        f.particleCount = static_cast<std::uint64_t>(v);
        // A file key is absent or names a file: "" or a number is a damaged entry, not "no file".
        for (const auto& [key, name] : {std::pair{"png", &f.png}, std::pair{"ply", &f.ply}, std::pair{"csv", &f.csv},
                                        std::pair{"exr", &f.exr}, std::pair{"vdb", &f.vdb}}) {
            const QJsonValue value = o.value(QLatin1String(key));
            if (value.isUndefined())
                continue;
            if (!value.isString() || value.toString().isEmpty())
                return fail(QStringLiteral("%1%2: must be a file name (a non-empty string)")
                                .arg(where, QLatin1String(key)));
            *name = value.toString();
        }
        if (o.contains("view3d")) {
            Camera3D v;
            if (!view3dFromJson(o.value("view3d").toObject(), where + QStringLiteral("view3d."), v, error))
                return std::nullopt;
            if (const QString problem = v.validate(); !problem.isEmpty())
                return fail(where + QStringLiteral("view3d.") + problem);
            f.view3d = v;
        }
        for (const auto& [key, name] : {std::pair{"png", f.png}, std::pair{"ply", f.ply}, std::pair{"csv", f.csv},
                                        std::pair{"exr", f.exr}, std::pair{"vdb", f.vdb}})
            if (!name.isEmpty() && !isPlainFileName(name)) {
                *error = QStringLiteral("%1%2: must be a plain file name inside the export folder")
                             .arg(where, QLatin1String(key));
                return std::nullopt;
            }
        m.frames.push_back(f);
    }
    const QJsonArray keyArray = json.value("keyframes").toArray();
    for (qsizetype i = 0; i < keyArray.size(); ++i) {
        const QJsonObject o = keyArray[i].toObject();
        const QString where = QStringLiteral("keyframes[%1].").arg(i);
        ManifestKeyframe k;
        k.id = o.value("id").toString();
        k.name = o.value("name").toString();
        k.kind = o.value("kind").toString();
        if (!readInteger(o, "activationFrame", where, k.activationFrame, error) ||
            !readInteger(o, "arrivalFrame", where, k.arrivalFrame, error))
            return std::nullopt;
        m.keyframes.push_back(k);
    }
    if (json.contains("camera")) {
        m.camera = cameraFromJson(json.value("camera").toObject(), error);
        if (!m.camera)
            return std::nullopt;
    }
    if (json.contains("render")) {
        m.look = lookFromJson(json.value("render").toObject(), error);
        if (!m.look)
            return std::nullopt;
    }
    if (json.contains("cameraKeys")) {
        const QJsonArray keys = json.value("cameraKeys").toArray();
        std::vector<CameraKey> legacyKeys;
        for (qsizetype i = 0; i < keys.size(); ++i) {
            const QString where = QStringLiteral("cameraKeys[%1].").arg(i);
            QJsonObject o = keys[i].toObject();
            o["projection"] = QStringLiteral("perspective");
            Camera3D v;
            std::int64_t keyFrame = 0;
            if (!view3dFromJson(o, where, v, error) || !readInteger(o, "frame", where, keyFrame, error))
                return std::nullopt;
            if (!legacyKeys.empty() && keyFrame <= legacyKeys.back().frame)
                return fail(where + QStringLiteral("frame: must be after the key before it"));
            legacyKeys.push_back(CameraKey::of(v, keyFrame));
        }
        m.cameraMotion = cameraMotionOf(legacyKeys);
    }
    if (json.contains("cameraMotion")
        && !cameraMotionFromJson(json.value("cameraMotion").toObject(), QStringLiteral("cameraMotion."), m.cameraMotion,
                                 error))
        return std::nullopt;
    if (json.contains("voxelSize")) {
        double voxelSize = 0.0;
        if (!readNumber(json, "voxelSize", top, voxelSize, error))
            return std::nullopt;
        if (!(voxelSize > 0.0))
            return fail(QStringLiteral("voxelSize: must be positive"));
        m.voxelSize = voxelSize;
    }
    m.complete = json.value("complete").toBool();
    if (json.contains("stoppedAtFrame")) {
        std::int64_t stopped = 0;
        if (!readInteger(json, "stoppedAtFrame", top, stopped, error))
            return std::nullopt;
        m.stoppedAtFrame = stopped;
    }
    return m;
}

bool ExportManifest::write(const QString& path, QString* error) const
{
    return writeFileAtomically(path, QJsonDocument(toJson()).toJson(QJsonDocument::Indented), error);
}

QString ExportManifest::hashScene(const QByteArray& sceneBytes)
{
    return QStringLiteral("sha256:") +
           QString::fromLatin1(QCryptographicHash::hash(sceneBytes, QCryptographicHash::Sha256).toHex());
}

} // namespace ks::render
