#include "document/fields/settings_fields.h"

#include "document/fields/common_fields.h"
#include "document/fields/field_json.h"
#include "document/scene_enums.h"

#include <QJsonArray>

#include <algorithm>

namespace ks::doc::settings_fields {

using S = Settings;

constinit const Field<S> durationFrames = member<S, &S::durationFrames>(
    {.key = "durationFrames", .label = "Duration",
     .help = "How many frames the shot lasts; frames are numbered from 0 to one less than this.",
     .type = FieldType::Integer, .unit = "frames", .lo = 1,
     .hi = kMaxFrames, .required = true, .section = "Time"});

namespace {

constexpr const char* kTime = "Time";
constexpr const char* kFrame = "Frame";
constexpr const char* kLook = "Look";
constexpr const char* kCamera = "Camera";

bool hasCamera(const S& s)
{
    return s.camera.has_value();
}

render::Camera3D cameraOrDefault(const S& s)
{
    return s.camera.value_or(render::Camera3D{});
}

/// The camera's other fields change a camera the position has made; without one they set nothing
/// (and mean nothing: a file that has them without a position is refused).
void setCamera(S& s, void (*change)(render::Camera3D&, const FieldValue&), const FieldValue& v)
{
    if (s.camera)
        change(*s.camera, v);
}

FieldValue components(const Eigen::Vector3d& v)
{
    return Components{v.x(), v.y(), v.z(), 0.0};
}

Eigen::Vector3d vectorOf(const FieldValue& v)
{
    const Components& c = std::get<Components>(v);
    return {c[0], c[1], c[2]};
}

} // namespace

constinit const Field<S> fps = member<S, &S::fps>(
    {.key = "fps", .label = "Frame rate",
     .help = "Frames per second of playback and export; all times in the document are frames at this rate.",
     .type = FieldType::Integer, .unit = "fps", .lo = 1, .hi = kMaxFps,
     .required = true, .section = kTime});
constinit const Field<S> substeps = member<S, &S::substeps>(
    {.key = "substeps", .label = "Steps per frame",
     .help = "Simulation steps per frame: more steps follow fast motion and stiff holds more exactly, at "
         "more cost.",
     .type = FieldType::Integer, .lo = 1, .hi = kMaxSubsteps,
     .required = true, .section = kTime});
namespace {

constinit const Field<S> seed = member<S, &S::seed>(
    {.key = keys::seed, .label = "Seed",
     .help = "Every random choice of the scene derives from this number: the same seed gives the same result "
         "on every machine.",
     .type = FieldType::Integer, .lo = 0, .hi = kMaxSeed, .section = kTime});
constinit const Field<S> width = member<S, &S::width>(
    {.key = "width", .label = "Frame width",
     .help = "Width of the exported frames in pixels.",
     .type = FieldType::Integer, .unit = "px", .lo = 1, .hi = kMaxFrameSide,
     .section = kFrame});
constinit const Field<S> height = member<S, &S::height>(
    {.key = "height", .label = "Frame height",
     .help = "Height of the exported frames in pixels.",
     .type = FieldType::Integer, .unit = "px", .lo = 1,
     .hi = kMaxFrameSide, .section = kFrame});
constinit const Field<S> background = member<S, &S::background>(
    {.key = "background", .label = "Background",
     .help = "The colour behind the particles; an alpha below 100 % exports frames with a transparent "
         "background.",
     .type = FieldType::Color, .lo = 0, .hi = 1, .section = kFrame});
} // namespace

constinit const Field<S> viewCenter = [] {
    Field<S> f{{.key = "view.center", .label = "View centre",
                .help = "The scene point in the middle of the exported frame (without a render camera).",
                .type = FieldType::Vec2, .unit = "u",
                .section = kFrame}};
    f.get = [](const S& s) -> FieldValue { return Components{s.viewCenterX, s.viewCenterY, 0.0, 0.0}; };
    f.set = [](S& s, const FieldValue& v) {
        s.viewCenterX = std::get<Components>(v)[0];
        s.viewCenterY = std::get<Components>(v)[1];
    };
    return f;
}();
constinit const Field<S> viewHeight = member<S, &S::viewHeight>(
    {.key = "view.height", .label = "View height",
     .help = "How many scene units the exported frame shows from bottom to top; smaller zooms in.",
     .unit = "u", .lo = 1e-6, .section = kFrame});

constinit const Field<S> cameraPosition = [] {
    Field<S> f{{.key = "camera.position", .label = "Camera position",
                .help = "Where the 3D render camera's eye is; unset, frames show the flat view from the "
                    "front.",
                .type = FieldType::Vec3, .unit = "u",
                .optional = true, .section = kCamera, .animatable = true}};
    f.get = [](const S& s) -> FieldValue { return s.camera ? components(s.camera->position) : FieldValue{}; };
    f.set = [](S& s, const FieldValue& v) {
        if (std::holds_alternative<std::monostate>(v)) {
            s.camera.reset();
            std::erase_if(s.animations, [](const auto& a) { return a.first.starts_with("camera."); });
        } else
            s.camera.emplace(cameraOrDefault(s)).position = vectorOf(v);
    };
    return f;
}();
constinit const Field<S> cameraTarget = [] {
    Field<S> f{{.key = "camera.target", .label = "Camera target",
                .help = "The point the render camera looks at.",
                .type = FieldType::Vec3, .unit = "u",
                .section = kCamera, .strict = true, .animatable = true}};
    f.get = [](const S& s) { return components(cameraOrDefault(s).target); };
    f.set = [](S& s, const FieldValue& v) {
        setCamera(s, [](render::Camera3D& c, const FieldValue& x) { c.target = vectorOf(x); }, v);
    };
    f.applies = hasCamera;
    return f;
}();
constinit const Field<S> cameraUp = [] {
    Field<S> f{{.key = "camera.up", .label = "Camera up",
                .help = "Which direction is up in the camera's picture; it must not point along the view.",
                .type = FieldType::Vec3, .section = kCamera,
                .strict = true, .animatable = true}};
    f.get = [](const S& s) { return components(cameraOrDefault(s).up); };
    f.set = [](S& s, const FieldValue& v) {
        setCamera(s, [](render::Camera3D& c, const FieldValue& x) { c.up = vectorOf(x); }, v);
    };
    f.applies = hasCamera;
    return f;
}();
constinit const Field<S> cameraProjection = [] {
    Field<S> f{{.key = "camera.projection", .label = "Camera projection",
                .help = "Perspective makes far particles smaller; orthographic keeps every size as it is.",
                .type = FieldType::Enum,
                .options = enumOptions<render::Projection, projectionNames>, .section = kCamera, .strict = true}};
    f.get = [](const S& s) -> FieldValue { return static_cast<std::int64_t>(cameraOrDefault(s).projection); };
    f.set = [](S& s, const FieldValue& v) {
        setCamera(
            s,
            [](render::Camera3D& c, const FieldValue& x) {
                c.projection = static_cast<render::Projection>(std::get<std::int64_t>(x));
            },
            v);
    };
    f.applies = hasCamera;
    return f;
}();
constinit const Field<S> cameraFov = [] {
    Field<S> f{{.key = "camera.fov", .label = "Camera field of view",
                .help = "How wide the perspective camera sees, as the vertical angle; larger shows more and "
                    "looks more distorted.",
                .unit = "°", .lo = 0, .hi = 180,
                .loOpen = true, .hiOpen = true, .section = kCamera, .strict = true, .animatable = true}};
    f.get = [](const S& s) -> FieldValue { return cameraOrDefault(s).fovDegrees; };
    f.set = [](S& s, const FieldValue& v) {
        setCamera(s, [](render::Camera3D& c, const FieldValue& x) { c.fovDegrees = std::get<double>(x); }, v);
    };
    f.applies = hasCamera; // kept for a switch back to perspective
    return f;
}();
constinit const Field<S> cameraOrthoHeight = [] {
    Field<S> f{{.key = "camera.orthoHeight", .label = "Camera orthographic height",
                .help = "How many scene units the orthographic camera shows from bottom to top.",
                .unit = "u", .lo = 0,
                .loOpen = true, .section = kCamera, .strict = true, .animatable = true}};
    f.get = [](const S& s) -> FieldValue { return cameraOrDefault(s).orthoHeight; };
    f.set = [](S& s, const FieldValue& v) {
        setCamera(s, [](render::Camera3D& c, const FieldValue& x) { c.orthoHeight = std::get<double>(x); }, v);
    };
    f.applies = hasCamera; // kept for a switch back to orthographic
    return f;
}();

namespace {

constinit const Field<S> blend = member<S, &S::blend>(
    {.key = "look.blend", .label = "Blending",
     .help = "Additive adds light for glowing smoke; alpha draws solid particles over each other.",
     .type = FieldType::Enum,
     .options = enumOptions<render::BlendMode, blendNames>, .section = kLook});
constinit const Field<S> softness = member<S, &S::softness>(
    {.key = "look.softness", .label = "Softness",
     .help = "How soft each particle's edge is drawn: 0 hard discs, 1 soft glows.",
     .unit = "of radius", .lo = 0, .hi = 1, .section = kLook});
} // namespace

constinit const Field<S> exposure = member<S, &S::exposure>(
    {.key = "look.exposure", .label = "Exposure",
     .help = "Multiplies the brightness of the rendered particles.",
     .unit = "×", .lo = 0, .hi = 1000, .section = kLook, .animatable = true});
constinit const Field<S> sizeMultiplier = member<S, &S::sizeMultiplier>(
    {.key = "look.sizeMultiplier", .label = "Size multiplier",
     .help = "Scales every particle's drawn size without changing the simulation.",
     .unit = "×", .lo = 0, .hi = 1000,
     .section = kLook, .animatable = true});

namespace {

constinit const Field<S> minRadiusPx = member<S, &S::minRadiusPx>(
    {.key = "look.minRadiusPx", .label = "Smallest radius",
     .help = "Particles are never drawn smaller than this many pixels, so tiny ones do not flicker away.",
     .unit = "px", .lo = 0, .hi = 1000, .section = kLook, .advanced = true});
constinit const Field<S> motionBlurShutter = member<S, &S::motionBlurShutter>(
    {.key = "look.motionBlur.shutterDegrees", .label = "Motion blur shutter",
     .help = "How long the shutter stays open around each frame, in degrees of a frame: 180 blurs over half a "
         "frame like film, 0 turns motion blur off.",
     .unit = "°", .lo = 0, .hi = 720, .section = kLook});
constinit const Field<S> motionBlurSamples = member<S, &S::motionBlurSamples>(
    {.key = "look.motionBlur.samples", .label = "Motion blur samples",
     .help = "How many instants of the open shutter each particle is drawn at, at least: one that moves fast "
         "on screen is also drawn in between, so its streak stays continuous. More follows curved paths "
         "better and costs more.",
     .type = FieldType::Integer, .lo = 2, .hi = 64, .section = kLook, .advanced = true});
constinit const Field<S> dofFocusDistance = member<S, &S::dofFocusDistance>(
    {.key = "look.depthOfField.focusDistance", .label = "Focus distance",
     .help = "How far in front of the perspective camera particles are sharp; nearer and farther ones blur "
         "(0 turns depth of field off).",
     .unit = "u", .lo = 0, .hi = 1e6, .section = kLook});
constinit const Field<S> dofFStop = member<S, &S::dofFStop>(
    {.key = "look.depthOfField.fStop", .label = "F-stop",
     .help = "The lens opening as on a camera, a scene unit taken as a metre: smaller numbers blur what is out "
         "of focus more (0 turns depth of field off).",
     .lo = 0, .hi = 1000, .section = kLook});
constinit const Field<S> glowThreshold = member<S, &S::glowThreshold>(
    {.key = "look.glow.threshold", .label = "Glow threshold",
     .help = "Only light brighter than this (linear, 1 = white) glows.",
     .lo = 0, .hi = 1000, .section = kLook});
constinit const Field<S> glowRadius = member<S, &S::glowRadius>(
    {.key = "look.glow.radius", .label = "Glow radius",
     .help = "How far the glow spreads around bright pixels (0 turns glow off).",
     .unit = "px", .lo = 0, .hi = 512, .section = kLook});
constinit const Field<S> glowIntensity = member<S, &S::glowIntensity>(
    {.key = "look.glow.intensity", .label = "Glow intensity",
     .help = "How strongly the glow is added back to the picture (0 turns glow off).",
     .unit = "×", .lo = 0, .hi = 100, .section = kLook});

bool isImageSprite(const S& s)
{
    return s.spriteKind == render::SpriteKind::Image;
}

} // namespace

constinit const Field<S> spriteKind = member<S, &S::spriteKind>(
    {.key = "look.sprite.kind", .label = "Sprite",
     .help = "What each particle is drawn as: a soft disc, a Gaussian puff with the disc's brightness "
         "spread wider, or a picture of your own.",
     .type = FieldType::Enum,
     .options = enumOptions<render::SpriteKind, spriteKindNames>, .section = kLook});
constinit const Field<S> spriteFile = member<S, &S::spriteImage, &Asset::file>(
    {.key = "look.sprite.file", .label = "Sprite image",
     .help = "The PNG each particle is drawn as, relative to the document: its alpha is how much of the "
         "particle's colour each point gets (the brightness when it has no alpha).",
     .type = FieldType::Text, .section = kLook,
     .fileFilter = "Images (*.png *.PNG *.jpg *.jpeg *.webp *.bmp)"},
    isImageSprite);
constinit const Field<S> spriteData = [] {
    Field<S> f{{.key = "look.sprite.data", .label = "Embedded sprite image",
                .help = "The sprite image's bytes kept inside the document, so it travels without the file.",
                .type = FieldType::Custom, .section = kLook}};
    f.applies = isImageSprite; // kept (and written) for a disc too: switching back finds the picture
    f.read = [](S& s, const QJsonValue& json, const QString& path) {
        // ObjectReader::base64 checks the size before decoding and refuses broken base64.
        const qsizetype dot = path.lastIndexOf(QLatin1Char('.'));
        const QString key = path.mid(dot + 1);
        ObjectReader r(QJsonObject{{key, json}}, path.left(dot));
        s.spriteImage.data = r.base64(key);
    };
    f.write = [](const S& s) -> QJsonValue {
        if (s.spriteImage.data.isEmpty())
            return QJsonValue::Undefined;
        return QString::fromLatin1(s.spriteImage.data.toBase64());
    };
    return f;
}();

namespace {

constinit const Field<S> spriteRotationJitter = member<S, &S::spriteRotationJitter>(
    {.key = "look.sprite.rotationJitter", .label = "Sprite random turn",
     .help = "Each particle's picture is turned by a random angle up to this much either way, the same "
         "angle on every frame (180 turns them every way).",
     .unit = "°", .lo = 0, .hi = 180, .section = kLook},
    isImageSprite);
constinit const Field<S> spriteSpin = member<S, &S::spriteSpin>(
    {.key = "look.sprite.spin", .label = "Sprite spin",
     .help = "How fast every particle's picture turns, counter-clockwise when positive.",
     .unit = "°/s", .lo = -1e5, .hi = 1e5, .section = kLook},
    isImageSprite);

constinit const Field<S> shading = member<S, &S::shading>(
    {.key = "look.shading", .label = "Shading",
     .help = "Additive adds each particle's light (glowing smoke); volumetric lights the cloud with the lights "
         "below, shadows it by itself and draws it front over back.",
     .type = FieldType::Enum,
     .options = enumOptions<render::Shading, shadingNames>, .section = kLook});
constinit const Field<S> ambient = member<S, &S::ambient>(
    {.key = "look.ambient", .label = "Ambient light",
     .help = "Light from everywhere that reaches every particle unshadowed (volumetric), as linear red, green "
         "and blue.",
     .type = FieldType::Vec3, .lo = 0, .hi = 1000, .section = kLook});
constinit const Field<S> absorption = member<S, &S::absorption>(
    {.key = "look.absorption", .label = "Absorption",
     .help = "How strongly particles dim the light passing through them (volumetric): 0 casts no shadows, "
         "higher values give darker, harder shadows.",
     .unit = "×", .lo = 0, .hi = 1000, .section = kLook});
constinit const Field<S> phaseG = member<S, &S::phaseG>(
    {.key = "look.phase.g", .label = "Scattering direction",
     .help = "Henyey-Greenstein asymmetry (volumetric): 0 scatters light evenly, toward 1 the cloud glows when "
         "the camera looks into the light, toward -1 it shines back at the light.",
     .lo = -1, .hi = 1, .loOpen = true, .hiOpen = true, .section = kLook, .advanced = true});
constinit const Field<S> emission = member<S, &S::emission>(
    {.key = "look.emission", .label = "Emission",
     .help = "Light every particle gives off by itself (volumetric), as a multiple of its colour; it is not "
         "shadowed.",
     .unit = "×", .lo = 0, .hi = 1000, .section = kLook});

using L = render::Light;
bool isDirectional(const L& l)
{
    return l.kind == render::LightKind::Directional;
}
bool isPoint(const L& l)
{
    return l.kind == render::LightKind::Point;
}
constinit const Field<L> lightKind = member<L, &L::kind>(
    {.key = keys::kind, .label = "Light kind",
     .help = "Directional: parallel light from far away, like the sun; point: light spreading from one place.",
     .type = FieldType::Enum,
     .options = enumOptions<render::LightKind, lightKindNames>, .required = true});
constinit const Field<L> lightDirection = [] {
    Field<L> f = member<L, &L::direction>({.key = keys::direction, .label = "Light direction",
                                            .help = "The way the light travels: [0, -1, 0] shines straight "
                                                "down.",
                                            .type = FieldType::Vec3, .strict = true});
    f.applies = isDirectional;
    return f;
}();
constinit const Field<L> lightPosition = [] {
    Field<L> f = member<L, &L::position>({.key = keys::position, .label = "Light position",
                                           .help = "Where the point light is; its light falls off with the "
                                               "square of the distance.",
                                           .type = FieldType::Vec3, .unit = "u", .strict = true});
    f.applies = isPoint;
    return f;
}();
constinit const Field<L> lightColor = member<L, &L::color>(
    {.key = keys::color, .label = "Light colour",
     .help = "The light's linear red, green and blue.",
     .type = FieldType::Vec3, .lo = 0, .hi = 1000});
constinit const Field<L> lightIntensity = member<L, &L::intensity>(
    {.key = "intensity", .label = "Light intensity",
     .help = "How bright the light is; a point light's brightness at one scene unit from it.",
     .lo = 0, .hi = 1e6});
const Field<L>* const kLightFields[] = {&lightKind, &lightDirection, &lightPosition, &lightColor, &lightIntensity};

using CK = render::CameraKey;
constinit const Field<CK> keyFrame = member<CK, &CK::frame>(
    {.key = "frame", .label = "Key frame",
     .help = "The frame at which the camera is exactly at this key.",
     .type = FieldType::Integer, .unit = "frames", .lo = 0, .hi = kMaxFrames,
     .required = true});
constinit const Field<CK> keyPosition = member<CK, &CK::position>(
    {.key = keys::position, .label = "Camera position",
     .help = "Where the camera's eye is at this key.",
     .type = FieldType::Vec3, .unit = "u", .required = true});
constinit const Field<CK> keyTarget = member<CK, &CK::target>(
    {.key = "target", .label = "Camera target",
     .help = "The point the camera looks at, at this key.",
     .type = FieldType::Vec3, .unit = "u", .required = true});
constinit const Field<CK> keyUp = member<CK, &CK::up>({.key = "up", .label = "Camera up",
                                                       .help = "Which direction is up in the camera's "
                                                           "picture at this key.",
                                                       .type = FieldType::Vec3});
constinit const Field<CK> keyFov = member<CK, &CK::fovDegrees>(
    {.key = "fov", .label = "Camera field of view",
     .help = "The perspective camera's vertical viewing angle at this key.",
     .unit = "°", .lo = 0, .hi = 180, .loOpen = true, .hiOpen = true});
constinit const Field<CK> keyOrthoHeight = member<CK, &CK::orthoHeight>(
    {.key = "orthoHeight", .label = "Camera orthographic height",
     .help = "Scene units the orthographic camera shows from bottom to top at this key.",
     .unit = "u", .lo = 0, .loOpen = true});
const Field<CK>* const kKeyFields[] = {&keyFrame, &keyPosition, &keyTarget, &keyUp, &keyFov, &keyOrthoHeight};

} // namespace

std::span<const Field<render::CameraKey>* const> cameraKeyFields()
{
    return kKeyFields;
}

std::span<const Field<render::Light>* const> lightFields()
{
    return kLightFields;
}

constinit const Field<S> lights = [] {
    Field<S> f{{.key = "look.lights", .label = "Lights",
                .help = "The lights of the volumetric look, each directional or point, with a colour and an "
                    "intensity.",
                .type = FieldType::Custom, .section = kLook}};
    f.read = [](S& s, const QJsonValue& json, const QString& path) {
        if (!json.isArray())
            throw DocumentError(path, QStringLiteral("must be an array"));
        const QJsonArray a = json.toArray();
        if (a.size() > render::kMaxLights)
            throw DocumentError(path,
                                QStringLiteral("has too many lights (%1 > %2)").arg(a.size()).arg(render::kMaxLights));
        s.lights.clear();
        for (qsizetype i = 0; i < a.size(); ++i) {
            const QString lp = pathAt(path, i);
            if (!a[i].isObject())
                throw DocumentError(lp, QStringLiteral("must be an object"));
            render::Light light;
            readFields(lightFields(), a[i].toObject(), lp, FieldContext{}, light);
            s.lights.push_back(light);
        }
    };
    f.write = [](const S& s) -> QJsonValue {
        if (s.lights.empty())
            return QJsonValue::Undefined;
        QJsonArray a;
        for (const render::Light& light : s.lights)
            a.append(writeFields(lightFields(), light));
        return a;
    };
    return f;
}();

/// A camera move of documents written before issue 25, migrated on read: the fields that change
/// between its keys become Bézier animations giving the same camera at every time
/// (render::cameraMotionOf), the others plain values.
constinit const Field<S> cameraKeys = [] {
    Field<S> f{{.key = "camera.keys", .label = "Camera keys",
                .help = "Documents before animated fields: a camera move through these keys, one per frame, in "
                    "frame order. Read into the camera fields' animations; never written.",
                .type = FieldType::Custom, .section = kCamera}};
    f.applies = hasCamera;
    f.read = [](S& s, const QJsonValue& json, const QString& path) {
        if (!json.isArray())
            throw DocumentError(path, QStringLiteral("must be an array"));
        const QJsonArray a = json.toArray();
        if (a.size() > kMaxItems)
            throw DocumentError(path, QStringLiteral("has too many keys (%1 > %2)").arg(a.size()).arg(kMaxItems));
        std::vector<render::CameraKey> keys;
        for (qsizetype i = 0; i < a.size(); ++i) {
            const QString kp = pathAt(path, i);
            if (!a[i].isObject())
                throw DocumentError(kp, QStringLiteral("must be an object"));
            render::CameraKey key;
            readFields(cameraKeyFields(), a[i].toObject(), kp, FieldContext{}, key);
            if (!keys.empty() && key.frame <= keys.back().frame)
                throw DocumentError(pathOf(kp, keyFrame.info),
                                    QStringLiteral("must be after the key before it (%1)").arg(keys.back().frame));
            keys.push_back(key);
        }
        if (keys.empty())
            return;
        if (!s.camera)
            throw DocumentError(path, QStringLiteral("need a camera (%1)").arg(QLatin1String(cameraPosition.info.key)));
        const render::CameraMotion motion = render::cameraMotionOf(keys);
        for (const CameraMotionField& m : cameraMotionFields()) {
            if (s.animations.contains(m.field->info.key))
                throw DocumentError(path, QStringLiteral("cannot be used with an animated %1")
                                              .arg(QLatin1String(m.field->info.key)));
            const sim::Animation& animation = *(motion.*m.member);
            m.field->set(s, fieldValueOf(animation.keys.front().value, m.field->info));
            const bool still = std::all_of(animation.keys.begin(), animation.keys.end(), [&](const sim::AnimationKey& k) {
                return k.value == animation.keys.front().value;
            });
            if (!still)
                s.animations[m.field->info.key] = animation;
        }
    };
    f.write = [](const S&) -> QJsonValue { return QJsonValue::Undefined; };
    return f;
}();

const CameraMotionField kCameraMotionFields[] = {{&cameraPosition, &render::CameraMotion::position},
                                                 {&cameraTarget, &render::CameraMotion::target},
                                                 {&cameraUp, &render::CameraMotion::up},
                                                 {&cameraFov, &render::CameraMotion::fov},
                                                 {&cameraOrthoHeight, &render::CameraMotion::orthoHeight}};

std::span<const CameraMotionField> cameraMotionFields()
{
    return kCameraMotionFields;
}

void keepCameraPlainValues(Settings& settings)
{
    for (const CameraMotionField& m : cameraMotionFields())
        if (const auto it = settings.animations.find(m.field->info.key); it != settings.animations.end())
            m.field->set(settings, fieldValueOf(it->second.keys.front().value, m.field->info));
}

render::CameraMotion cameraMotionOf(const Settings& settings)
{
    render::CameraMotion motion;
    if (!settings.camera)
        return motion;
    for (const CameraMotionField& m : cameraMotionFields())
        if (const auto it = settings.animations.find(m.field->info.key); it != settings.animations.end())
            motion.*m.member = it->second;
    return motion;
}

namespace {

constexpr const char* kTimeline = "Timeline";

using M = Marker;
constinit const Field<M> markerFrame = member<M, &M::frame>(
    {.key = "frame", .label = "Marker frame",
     .help = "The frame the marker stands on.",
     .type = FieldType::Integer, .unit = "frames", .lo = 0, .hi = kMaxFrames, .required = true});
constinit const Field<M> markerName = member<M, &M::name>(
    {.key = keys::name, .label = "Marker name",
     .help = "What the marker's flag on the ruler says (a beat, a cue).",
     .type = FieldType::Text});
const Field<M>* const kMarkerFields[] = {&markerFrame, &markerName};

} // namespace

std::span<const Field<Marker>* const> markerFields()
{
    return kMarkerFields;
}

constinit const Field<S> markers = [] {
    Field<S> f{{.key = "markers", .label = "Markers",
                .help = "Named frames on the timeline's ruler, in frame order; keys and keyframe edges "
                    "dragged near one snap to it.",
                .type = FieldType::Custom, .section = kTimeline, .cosmetic = true}};
    f.read = [](S& s, const QJsonValue& json, const QString& path) {
        if (!json.isArray())
            throw DocumentError(path, QStringLiteral("must be an array"));
        const QJsonArray a = json.toArray();
        if (a.size() > kMaxItems)
            throw DocumentError(path, QStringLiteral("has too many markers (%1 > %2)").arg(a.size()).arg(kMaxItems));
        s.markers.clear();
        for (qsizetype i = 0; i < a.size(); ++i) {
            const QString mp = pathAt(path, i);
            if (!a[i].isObject())
                throw DocumentError(mp, QStringLiteral("must be an object"));
            Marker m;
            readFields(markerFields(), a[i].toObject(), mp, FieldContext{}, m);
            s.markers.push_back(m);
        }
    };
    f.write = [](const S& s) -> QJsonValue {
        if (s.markers.empty())
            return QJsonValue::Undefined;
        QJsonArray a;
        for (const Marker& m : s.markers)
            a.append(writeFields(markerFields(), m));
        return a;
    };
    return f;
}();
constinit const Field<S> playIn = member<S, &S::playIn>(
    {.key = "playRange.in", .label = "Play from",
     .help = "The first frame the editor plays (the in point); unset with the out point, the whole shot "
         "plays.",
     .type = FieldType::Integer, .unit = "frames", .lo = 0, .hi = kMaxFrames, .optional = true,
     .section = kTimeline, .cosmetic = true});
constinit const Field<S> playOut = member<S, &S::playOut>(
    {.key = "playRange.out", .label = "Play up to",
     .help = "The last frame the editor plays (the out point, included); set together with the in point.",
     .type = FieldType::Integer, .unit = "frames", .lo = 0, .hi = kMaxFrames, .optional = true,
     .section = kTimeline, .cosmetic = true});

constexpr const char* kSound = "Sound";

constinit const Field<S> audioFile = member<S, &S::audioFile>(
    {.key = "audio.file", .label = "Soundtrack",
     .help = "A sound file (WAV, FLAC, Ogg, MP3) heard with the shot and muxed into exported video; "
         "relative to the document's folder.",
     .type = FieldType::Text, .section = kSound});

namespace {

bool hasAudio(const S& s)
{
    return !s.audioFile.isEmpty();
}

constinit const Field<S> audioOffsetFrames = [] {
    Field<S> f = member<S, &S::audioOffsetFrames>(
        {.key = "audio.offsetFrames", .label = "Sound starts at",
         .help = "The frame of the shot at which the sound's first sample plays; a negative frame cuts "
             "that much of its start.",
         .type = FieldType::Integer, .unit = "frames", .lo = -kMaxFrames, .hi = kMaxFrames, .section = kSound});
    f.applies = hasAudio;
    return f;
}();
constinit const Field<S> audioGain = [] {
    Field<S> f = member<S, &S::audioGain>(
        {.key = "audio.gain", .label = "Sound gain",
         .help = "How loud the soundtrack plays and is exported, as a factor of its own level (1: as it is).",
         .lo = 0, .hi = 16, .section = kSound});
    f.applies = hasAudio;
    return f;
}();

} // namespace

constinit const Field<S> audioLowHz = [] {
    Field<S> f = member<S, &S::audioLowHz>(
        {.key = "audio.lowHz", .label = "Low band below",
         .help = "The cut-off between the analysis's low and mid bands (what the \"low\" and \"mid\" audio "
             "drivers follow).",
         .unit = "Hz", .lo = 1, .hi = 20000, .section = kSound});
    f.applies = hasAudio;
    return f;
}();
constinit const Field<S> audioHighHz = [] {
    Field<S> f = member<S, &S::audioHighHz>(
        {.key = "audio.highHz", .label = "High band above",
         .help = "The cut-off between the analysis's mid and high bands; above the low cut-off.",
         .unit = "Hz", .lo = 1, .hi = 40000, .section = kSound});
    f.applies = hasAudio;
    return f;
}();

namespace {

/// The analysis's bands are in order.
void checkAudio(const S& s, const QString& path)
{
    if (hasAudio(s) && !(s.audioHighHz > s.audioLowHz))
        throw DocumentError(pathOf(path, audioHighHz.info),
                            QStringLiteral("must be above %1 (%2 Hz)").arg(QLatin1String(audioLowHz.info.key)).arg(s.audioLowHz));
}

/// Markers follow each other; the play range has both ends, in order.
void checkTimeline(const S& s, const QString& path)
{
    const QString markersPath = pathOf(path, markers.info);
    for (std::size_t i = 0; i < s.markers.size(); ++i) {
        const QString mp = pathAt(markersPath, static_cast<qsizetype>(i));
        checkFields(markerFields(), s.markers[i], mp, FieldContext{});
        if (i > 0 && s.markers[i].frame <= s.markers[i - 1].frame)
            throw DocumentError(pathOf(mp, markerFrame.info), QStringLiteral("must be after the marker before it (%1)")
                                                                  .arg(s.markers[i - 1].frame));
    }
    if (s.playIn.has_value() != s.playOut.has_value())
        throw DocumentError(pathOf(path, (s.playIn ? playOut : playIn).info),
                            QStringLiteral("must be set with %1").arg(QLatin1String((s.playIn ? playIn : playOut).info.key)));
    if (s.playIn && *s.playOut < *s.playIn)
        throw DocumentError(pathOf(path, playOut.info),
                            QStringLiteral("must not be before the in point (%1)").arg(*s.playIn));
}

const Field<S>* const kFields[] = {&fps,        &substeps, &durationFrames, &seed,     &width,          &height,
                                   &background, &viewCenter, &viewHeight,  &blend,    &softness,       &exposure,
                                   &sizeMultiplier, &minRadiusPx, &shading, &lights, &ambient, &absorption,
                                   &phaseG, &emission, &motionBlurShutter, &motionBlurSamples, &dofFocusDistance,
                                   &dofFStop, &glowThreshold, &glowRadius, &glowIntensity, &spriteKind,
                                   &spriteFile, &spriteData, &spriteRotationJitter, &spriteSpin,
                                   &cameraPosition, &cameraTarget, &cameraUp, &cameraProjection, &cameraFov,
                                   &cameraOrthoHeight, &cameraKeys, &markers, &playIn, &playOut, &audioFile,
                                   &audioOffsetFrames, &audioGain, &audioLowHz, &audioHighHz};

/// The camera must be usable at every frame of the shot: a moving camera can pass its own target
/// or turn its up into the view. The message names the camera field the problem is about.
void checkCamera(const S& s, const QString& path)
{
    if (!s.camera)
        return;
    const render::CameraMotion motion = cameraMotionOf(s);
    const std::int64_t frames = motion.empty() ? 1 : s.durationFrames;
    for (std::int64_t frame = 0; frame < frames; ++frame) {
        // Camera3D::validate says "field: reason"; the field becomes this table's key.
        const QString problem = motion.at(*s.camera, static_cast<double>(frame)).validate();
        if (problem.isEmpty())
            continue;
        const qsizetype colon = problem.indexOf(QLatin1Char(':'));
        const QString name = problem.left(colon);
        const Field<S>* field = &cameraPosition;
        for (const Field<S>* f : {&cameraTarget, &cameraUp, &cameraFov, &cameraOrthoHeight})
            if (QString::fromLatin1(f->info.key).endsWith(QLatin1Char('.') + name))
                field = f;
        const QString reason = problem.mid(colon + 2);
        throw DocumentError(pathOf(path, field->info),
                            motion.empty() ? reason : QStringLiteral("the camera at frame %1: %2").arg(frame).arg(reason));
    }
}

/// Each light's own rules: its fields' ranges, a direction that points somewhere.
void checkLights(const S& s, const QString& path)
{
    const QString listPath = pathOf(path, lights.info);
    if (s.lights.size() > static_cast<std::size_t>(render::kMaxLights))
        throw DocumentError(listPath, QStringLiteral("has too many lights (%1 > %2)")
                                          .arg(s.lights.size())
                                          .arg(render::kMaxLights));
    for (std::size_t i = 0; i < s.lights.size(); ++i) {
        const QString lp = pathAt(listPath, static_cast<qsizetype>(i));
        const render::Light& light = s.lights[i];
        checkFields(lightFields(), light, lp, FieldContext{});
        if (isDirectional(light) && !(light.direction.norm() > 1e-9))
            throw DocumentError(pathOf(lp, lightDirection.info), QStringLiteral("must not be zero"));
    }
}

} // namespace

std::span<const Field<Settings>* const> all()
{
    return kFields;
}

Settings read(const QJsonObject& json, const QString& path)
{
    Settings s;
    readFields(all(), json, path, FieldContext{}, s);
    check(s, path);
    return s;
}

QJsonObject write(const Settings& s)
{
    return writeFields(all(), s);
}

void check(const Settings& s, const QString& path)
{
    checkFields(all(), s, path, FieldContext{});
    checkTimeline(s, path);
    checkAudio(s, path);
    checkLights(s, path);
    checkCamera(s, path);
}

} // namespace ks::doc::settings_fields

namespace ks::doc::export_fields {

using E = ExportSettings;

constinit const Field<E> firstFrame = member<E, &E::firstFrame>(
    {.key = "firstFrame", .label = "First frame",
     .help = "The first frame an export writes; unset, from the start of the scene.",
     .type = FieldType::Integer, .lo = 0, .hi = kMaxFrames,
     .optional = true});
constinit const Field<E> lastFrame = member<E, &E::lastFrame>(
    {.key = "lastFrame", .label = "Last frame",
     .help = "The last frame an export writes (included); unset, to the end of the scene.",
     .type = FieldType::Integer, .lo = 0, .hi = kMaxFrames,
     .optional = true});

namespace {

constinit const Field<E> png = member<E, &E::png>({.key = "png", .label = "PNG frames",
                                                   .help = "Writes one PNG picture per frame, with alpha.",
                                                   .type = FieldType::Bool});
constinit const Field<E> ply = member<E, &E::ply>(
    {.key = "ply", .label = "PLY particle cache",
     .help = "Also writes every particle's position and colour per frame as a PLY file, for Blender and "
         "other tools.",
     .type = FieldType::Bool});
constinit const Field<E> csv = member<E, &E::csv>({.key = "csv", .label = "CSV particles",
                                                   .help = "Also writes every particle's state per frame as "
                                                       "a CSV table.",
                                                   .type = FieldType::Bool});
constinit const Field<E> exr = member<E, &E::exr>(
    {.key = "exr", .label = "EXR frames (linear, half float)",
     .help = "Also writes linear, premultiplied half-float OpenEXR frames for compositing.",
     .type = FieldType::Bool});
constinit const Field<E> vdb = member<E, &E::vdb>(
    {.key = "vdb", .label = "VDB volumes (density, Cd)",
     .help = "Also writes an OpenVDB fog volume per frame, with density and colour grids.",
     .type = FieldType::Bool});
constinit const Field<E> voxelSize = member<E, &E::voxelSize>(
    {.key = "voxelSize", .label = "Voxel size",
     .help = "The edge of one volume cell in scene units; unset, one pixel of the frame.",
     .type = FieldType::Real, .unit = "u", .lo = 0,
     .hi = kMaxCoordinate, .loOpen = true, .optional = true});
constinit const Field<E> video = member<E, &E::video>(
    {.key = "video", .label = "Preview video (.mp4 or .gif)",
     .help = "A file name ending in .mp4 or .gif: a preview video written next to the frames; empty, none.",
     .type = FieldType::Text});

const Field<E>* const kFields[] = {&png, &ply, &csv, &exr, &vdb, &voxelSize, &video, &firstFrame, &lastFrame};

} // namespace

std::span<const Field<ExportSettings>* const> all()
{
    return kFields;
}

ExportSettings read(const QJsonObject& json, const QString& path)
{
    ExportSettings e;
    readFields(all(), json, path, FieldContext{}, e);
    check(e, path);
    return e;
}

QJsonObject write(const ExportSettings& e)
{
    return writeFields(all(), e);
}

void check(const ExportSettings& e, const QString& path)
{
    checkFields(all(), e, path, FieldContext{});
    if (!e.video.isEmpty() && !e.video.endsWith(QLatin1String(".mp4")) && !e.video.endsWith(QLatin1String(".gif")))
        throw DocumentError(pathOf(path, video.info), QStringLiteral("must end in .mp4 or .gif"));
    if (e.firstFrame && e.lastFrame && *e.lastFrame < *e.firstFrame)
        throw DocumentError(pathOf(path, lastFrame.info), QStringLiteral("must not be before the first frame"));
}

} // namespace ks::doc::export_fields
