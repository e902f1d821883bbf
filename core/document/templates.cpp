#include "document/templates.h"

#include "document/document_error.h"
#include "document/examples.h"
#include "document/limits.h"

#include <QFile>
#include <algorithm>
#include <cmath>

namespace ks::doc {

namespace {

// Ids shared by the templates: each has at most one source, four forces, two shapes and three
// keyframes, numbered in that order so a file written from a template reads top to bottom.
constexpr std::uint32_t kSourceId = 1;
constexpr std::uint32_t kFirstForceId = 2;
constexpr std::uint32_t kShapeId = 5;
constexpr std::uint32_t kSecondShapeId = 9;
constexpr std::uint32_t kThirdKeyframeId = 8;

geometry::Bounds box(double x0, double y0, double x1, double y1)
{
    geometry::Bounds b;
    b.min = geometry::Point(x0, y0);
    b.max = geometry::Point(x1, y1);
    b.empty = false;
    return b;
}

Force force(std::uint32_t id, const char* name, sim::ForceKind kind)
{
    Force f;
    f.def.id = id;
    f.def.name = name;
    f.def.kind = kind;
    return f;
}

Force turbulence(std::uint32_t id, double strength, double frequency, int octaves)
{
    Force f = force(id, "turbulence", sim::ForceKind::Turbulence);
    f.def.strength = strength;
    f.def.frequency = frequency;
    f.def.octaves = octaves;
    f.def.speed = 0.4;
    return f;
}

Force drag(std::uint32_t id, double linear)
{
    Force f = force(id, "air drag", sim::ForceKind::Drag);
    f.def.linear = linear;
    return f;
}

Force gravity(std::uint32_t id, double strength)
{
    Force f = force(id, "gravity", sim::ForceKind::Gravity);
    f.def.strength = strength;
    return f;
}

Keyframe keyframe(std::uint32_t id, const char* name, sim::KeyframeKind kind, double activation,
                  double arrival)
{
    Keyframe k;
    k.id = id;
    k.name = name;
    k.kind = kind;
    k.activation = activation;
    k.arrival = arrival;
    return k;
}

/// Sprites about as wide as the spacing of `particles` points spread over `area` square units,
/// so a formed shape reads as one surface.
double spriteFor(std::uint64_t particles, double area, double factor)
{
    return std::clamp(factor * std::sqrt(area / static_cast<double>(particles)), 0.0015, 0.03);
}

void checkParticles(std::uint64_t particles)
{
    if (particles < 1 || particles > static_cast<std::uint64_t>(kMaxParticles))
        throw DocumentError(QStringLiteral("particles"),
                            QStringLiteral("must be in [1, %1] (got %2)").arg(kMaxParticles).arg(particles));
}

geometry::Shape polygon(std::initializer_list<geometry::Point> points)
{
    geometry::Shape s;
    s.parts.push_back({geometry::Ring{points}, {}});
    return s;
}

/// An annulus about (cx, cy): a ring of `segments` vertices with a hole.
geometry::Shape ring(double cx, double cy, double outer, double inner, int segments)
{
    geometry::Ring outside;
    geometry::Ring hole;
    for (int i = 0; i < segments; ++i) {
        const double a = 2.0 * M_PI * i / segments;
        outside.points.emplace_back(cx + outer * std::cos(a), cy + outer * std::sin(a));
        hole.points.emplace_back(cx + inner * std::cos(a), cy + inner * std::sin(a));
    }
    geometry::Shape s;
    s.parts.push_back({outside, {hole}});
    return s;
}

geometry::Shape star(double cx, double cy, double outer, double inner)
{
    geometry::Ring ring;
    for (int i = 0; i < 10; ++i) {
        const double a = M_PI / 2 + i * M_PI / 5;
        const double r = i % 2 == 0 ? outer : inner;
        ring.points.emplace_back(cx + r * std::cos(a), cy + r * std::sin(a));
    }
    geometry::Shape s;
    s.parts.push_back({ring, {}});
    return s;
}

/// Lit smoke (issue 24): volumetric shading with one warm key light from the upper right and the
/// front, a cool ambient fill, soft self-shadowing. The howdy example has the same look.
void smokeLook(Settings& s)
{
    s.shading = render::Shading::Volumetric;
    s.sizeMultiplier = 2.2; // bigger, overlapping sprites read as one cloud when lit
    render::Light key;
    key.direction = {-0.6, -0.5, -0.6};
    key.color = {1.0, 0.93, 0.82};
    key.intensity = 1.8;
    s.lights = {key};
    s.ambient = {0.08, 0.09, 0.12};
    s.absorption = 0.5;
}

/// Sand: small opaque grains under a hard low sun, deep shadows.
void sandLook(Settings& s)
{
    s.shading = render::Shading::Volumetric;
    render::Light sun;
    sun.direction = {-0.7, -0.6, -0.4};
    sun.color = {1.0, 0.92, 0.8};
    sun.intensity = 1.5;
    s.lights = {sun};
    s.ambient = {0.12, 0.12, 0.15};
    s.absorption = 4.0;
}

} // namespace

std::vector<TemplateInfo> templates()
{
    const std::uint64_t usual = TemplateOptions{}.particles;
    return {
        {TemplateKind::SmokeFormsText, QObject::tr("Smoke forms text"),
         QObject::tr("A ball of smoke rises, forms your word in colour, holds and drifts apart."), true, usual},
        {TemplateKind::SandPoursIntoShape, QObject::tr("Sand pours into a shape"),
         QObject::tr("Grains fall from a box under gravity and settle into a star."), false, usual},
        {TemplateKind::ImageDissolveAndReform, QObject::tr("Image dissolve and reform"),
         QObject::tr("A picture crumbles under gravity and wind, then reforms with its colours."), false, usual},
        {TemplateKind::MorphAToB, QObject::tr("Morph A \u2192 B"),
         QObject::tr("A square of smoke morphs into a triangle along the in-between outline."), false, usual},
        {TemplateKind::MillionParticles, QObject::tr("A million particles"),
         QObject::tr("A million smoke particles swirl and gather into a ring: the editor at full scale."), false,
         kMillionParticles},
        {TemplateKind::Empty, QObject::tr("Empty"), QObject::tr("Nothing yet: add items from the Add menu."),
         false, usual},
    };
}

Scene makeTemplate(TemplateKind kind, const TemplateOptions& options)
{
    switch (kind) {
    case TemplateKind::SmokeFormsText:
        return smokeFormsText(options);
    case TemplateKind::SandPoursIntoShape:
        return sandPoursIntoShape(options);
    case TemplateKind::ImageDissolveAndReform:
        return imageDissolveAndReform(options);
    case TemplateKind::MorphAToB:
        return morphAToB(options);
    case TemplateKind::MillionParticles:
        return millionParticles(options);
    case TemplateKind::Empty:
        break;
    }
    return emptyScene();
}

Scene emptyScene()
{
    return Scene{};
}

Scene smokeFormsText(const TemplateOptions& options)
{
    const QString text = options.text.trimmed();
    if (text.isEmpty())
        throw DocumentError(QStringLiteral("text"), QStringLiteral("type the text the smoke forms"));
    checkParticles(options.particles);
    Scene scene;
    scene.settings.durationFrames = 180;
    scene.settings.softness = 1.0;
    smokeLook(scene.settings);

    // Big faint sprites add up to a cloud while free; the colour keyframe makes them small and
    // bright as they form, so the word reads crisply.
    constexpr double kSmokeSize = 0.024;
    constexpr double kSmokeOpacity = 0.12;
    Source smoke;
    smoke.def.id = kSourceId;
    smoke.def.name = "smoke ball";
    smoke.def.center = sim::Vec3(0.0, -0.55, 0.0);
    smoke.def.radius = 0.3;
    smoke.def.count = options.particles;
    smoke.def.color = sim::Vec4(0.85, 0.88, 0.95, kSmokeOpacity);
    smoke.def.colorJitter = 0.05;
    smoke.def.size = kSmokeSize;
    smoke.def.sizeJitter = 0.3;
    smoke.def.velocity = sim::Vec3(0.0, 0.15, 0.0);
    smoke.def.velocityJitter = 0.05;
    scene.sources.push_back(smoke);

    // No gravity: hot smoke rises on buoyancy, the air slows it and stirs it.
    Force lift = force(kFirstForceId, "buoyancy", sim::ForceKind::Buoyancy);
    lift.def.strength = 0.25;
    lift.def.direction = sim::Vec3(0.0, 1.0, 0.0);
    lift.def.decay = 2.0;
    scene.forces.push_back(lift);
    scene.forces.push_back(drag(kFirstForceId + 1, 1.0));
    scene.forces.push_back(turbulence(kFirstForceId + 2, 1.2, 2.0, 3));

    Shape word;
    word.id = kShapeId;
    word.name = text.left(64).toStdString();
    word.origin = ShapeOrigin::Text;
    word.text.text = text;
    word.placement.fit = box(-1.55, -0.75, 1.55, 0.75);
    word.placement.fitMargin = 0.05;
    scene.shapes.push_back(word);

    Keyframe form = keyframe(kTemplateFormKeyframe, "", sim::KeyframeKind::Position, 20, 90);
    form.name = "form \"" + word.name + "\"";
    form.rMin = 0.4;
    form.target.kind = TargetKind::Shape;
    form.target.shape = kShapeId;
    form.target.sampling = geometry::SamplingMethod::BlueNoise;
    form.target.assignment = geometry::AssignmentMethod::LeastTravel;
    form.hold.durationFrames = 45;
    form.hold.stiffness = 60.0;
    form.hold.jitter = 0.02;
    form.release.kick = sim::Vec3(0.0, 0.1, 0.0);
    form.release.kickJitter = 0.1;
    scene.keyframes.push_back(form);

    Keyframe colour = keyframe(kTemplateColourKeyframe, "colour: warm and bright",
                               sim::KeyframeKind::Attribute, form.activation, form.arrival);
    colour.attributes.color = sim::Vec4(1.0, 0.42, 0.08, 0.5);
    colour.attributes.size = spriteFor(options.particles, 2.0, 0.55);
    scene.keyframes.push_back(colour);

    Keyframe disperse = keyframe(kThirdKeyframeId, "disperse: back to soft smoke",
                                 sim::KeyframeKind::Attribute, form.arrival + form.hold.durationFrames, 175);
    disperse.attributes.opacity = kSmokeOpacity;
    disperse.attributes.size = kSmokeSize;
    scene.keyframes.push_back(disperse);
    return scene;
}

Scene sandPoursIntoShape(const TemplateOptions& options)
{
    checkParticles(options.particles);
    Scene scene;
    scene.settings.durationFrames = 180;
    scene.settings.blend = render::BlendMode::Alpha;
    scene.settings.softness = 0.3;
    scene.settings.background = {0.03, 0.025, 0.02, 1.0};
    sandLook(scene.settings);

    Source sand;
    sand.def.id = kSourceId;
    sand.def.name = "sand box";
    sand.def.shape = sim::SourceShape::Rectangle;
    sand.def.center = sim::Vec3(0.0, 0.85, 0.0);
    sand.def.halfExtents = sim::Vec3(0.12, 0.04, 0.0);
    sand.def.count = options.particles;
    sand.def.emission = sim::EmissionMode::Rate;
    sand.def.rate = static_cast<double>(options.particles); // pours for one second
    sand.def.color = sim::Vec4(0.86, 0.68, 0.38, 1.0);
    sand.def.colorJitter = 0.06;
    sand.def.size = spriteFor(options.particles, 1.0, 0.6);
    sand.def.sizeJitter = 0.2;
    sand.def.velocityJitter = 0.05;
    scene.sources.push_back(sand);

    scene.forces.push_back(gravity(kFirstForceId, 2.0));
    scene.forces.push_back(drag(kFirstForceId + 1, 0.3));

    Shape target;
    target.id = kShapeId;
    target.name = "star";
    target.polygons = star(0.0, -0.2, 0.7, 0.3);
    scene.shapes.push_back(target);

    Keyframe settle =
        keyframe(kTemplateFormKeyframe, "settle into the star", sim::KeyframeKind::Position, 35, 120);
    settle.target.kind = TargetKind::Shape;
    settle.target.shape = kShapeId;
    settle.target.sampling = geometry::SamplingMethod::BlueNoise;
    settle.target.assignment = geometry::AssignmentMethod::LeastTravel;
    settle.arriveAtRest = true;
    settle.weight.function = sim::WeightFunction::EaseInOut;
    settle.hold.durationFrames = 60;
    settle.hold.stiffness = 120.0;
    scene.keyframes.push_back(settle);
    return scene;
}

Scene imageDissolveAndReform(const TemplateOptions& options)
{
    checkParticles(options.particles);
    QFile png(exampleDir().filePath(QStringLiteral("image-morph.png")));
    if (!png.open(QIODevice::ReadOnly))
        throw DocumentError(QStringLiteral("image"), QStringLiteral("the bundled emblem image is missing"));
    Scene scene;
    scene.settings.durationFrames = 240;
    scene.settings.seed = 7;
    scene.settings.background = {0.02, 0.02, 0.03, 1.0};
    scene.settings.blend = render::BlendMode::Alpha;
    scene.settings.softness = 0.5;

    Shape emblem;
    emblem.id = kShapeId;
    emblem.name = "emblem";
    emblem.origin = ShapeOrigin::Image;
    emblem.asset.data = png.readAll(); // embedded: the document needs no file beside it
    emblem.image.count = std::min<std::uint64_t>(options.particles, 20000);
    emblem.image.seed = 3;
    emblem.placement.fit = box(-1.2, -0.8, 1.2, 0.8);
    emblem.placement.fitMargin = 0.05;
    scene.shapes.push_back(emblem);

    Source pixels;
    pixels.def.id = kSourceId;
    pixels.def.name = "image pixels";
    pixels.def.shape = sim::SourceShape::Points;
    pixels.def.size = spriteFor(emblem.image.count, 2.0, 0.7);
    pixels.fromShape = kShapeId;
    scene.sources.push_back(pixels);

    scene.forces.push_back(gravity(kFirstForceId, 0.35));
    Force breeze = turbulence(kFirstForceId + 1, 0.8, 1.5, 2);
    breeze.def.name = "breeze";
    scene.forces.push_back(breeze);
    scene.forces.push_back(drag(kFirstForceId + 2, 0.6));

    Keyframe orange = keyframe(kTemplateFormKeyframe, "turn orange", sim::KeyframeKind::Attribute, 20, 70);
    orange.attributes.color = sim::Vec4(1.0, 0.45, 0.1, 1.0);
    scene.keyframes.push_back(orange);

    Keyframe reform =
        keyframe(kTemplateColourKeyframe, "reform the image", sim::KeyframeKind::Position, 75, 165);
    reform.target.kind = TargetKind::Snapshot;
    reform.target.snapshotFrame = 0;
    reform.hold.durationFrames = 60;
    reform.hold.stiffness = 80.0;
    reform.hold.jitter = 0.005;
    scene.keyframes.push_back(reform);

    Keyframe colours = keyframe(kThirdKeyframeId, "colours back", sim::KeyframeKind::Attribute, 100, 160);
    colours.colorsFromImage = kShapeId;
    scene.keyframes.push_back(colours);
    return scene;
}

Scene morphAToB(const TemplateOptions& options)
{
    checkParticles(options.particles);
    Scene scene;
    scene.settings.durationFrames = 120;
    scene.settings.seed = 9;
    scene.settings.blend = render::BlendMode::Alpha;
    scene.settings.softness = 1.0;

    Shape square;
    square.id = kShapeId;
    square.name = "A: square";
    square.polygons = polygon({{-1.45, -0.55}, {-0.35, -0.55}, {-0.35, 0.55}, {-1.45, 0.55}});
    scene.shapes.push_back(square);
    Shape triangle;
    triangle.id = kSecondShapeId;
    triangle.name = "B: triangle";
    triangle.polygons = polygon({{0.3, -0.55}, {1.5, -0.55}, {0.9, 0.6}});
    scene.shapes.push_back(triangle);

    Source smoke;
    smoke.def.id = kSourceId;
    smoke.def.name = "square of smoke";
    smoke.def.shape = sim::SourceShape::Points;
    smoke.def.count = options.particles;
    smoke.def.color = sim::Vec4(1.0, 0.93, 0.82, 0.45);
    smoke.def.colorJitter = 0.04;
    smoke.def.size = spriteFor(options.particles, 1.2, 1.0);
    smoke.def.sizeJitter = 0.25;
    smoke.fromShape = kShapeId;
    scene.sources.push_back(smoke);

    scene.forces.push_back(turbulence(kFirstForceId, 0.2, 2.5, 2));
    scene.forces.push_back(drag(kFirstForceId + 1, 1.0));

    // The example's measured settings (core/README, document): k 10 alone barely bends the paths.
    Keyframe morph = keyframe(kTemplateFormKeyframe, "morph A -> B", sim::KeyframeKind::Position, 10, 100);
    morph.weight.function = sim::WeightFunction::EaseInOut;
    morph.target.kind = TargetKind::Shape;
    morph.target.shape = kSecondShapeId;
    morph.target.morphFrom = kShapeId;
    morph.target.sampling = geometry::SamplingMethod::BlueNoise;
    morph.target.assignment = geometry::AssignmentMethod::LeastTravel;
    morph.hold.durationFrames = 20;
    morph.hold.stiffness = 60.0;
    morph.hold.jitter = 0.005;
    morph.plausibility.enabled = true;
    morph.plausibility.window = 20;
    morph.plausibility.cadence = 5;
    morph.plausibility.maxAttempts = 16;
    morph.plausibility.k = 500.0;
    morph.plausibility.detour = 40.0;
    scene.keyframes.push_back(morph);
    return scene;
}

Scene millionParticles(const TemplateOptions& options)
{
    checkParticles(options.particles);
    Scene scene;
    scene.settings.fps = 24;
    scene.settings.durationFrames = 120;
    scene.settings.seed = 14;
    scene.settings.softness = 1.0;
    scene.settings.background = {0.01, 0.012, 0.02, 1.0};

    // A million faint sprites add up: opacity and size scale with the count, so the ball and the
    // ring read as the same soft cloud at any count the gallery is given.
    const double density = std::sqrt(static_cast<double>(kMillionParticles) / static_cast<double>(options.particles));
    Source smoke;
    smoke.def.id = kSourceId;
    smoke.def.name = "million smoke";
    smoke.def.center = sim::Vec3(0.0, 0.0, 0.0);
    smoke.def.radius = 0.55;
    smoke.def.count = options.particles;
    smoke.def.color = sim::Vec4(0.55, 0.75, 1.0, std::min(0.5, 0.03 * density));
    smoke.def.colorJitter = 0.02; // below the opacity: jitter applies to alpha too, and none may vanish
    smoke.def.size = spriteFor(options.particles, 1.0, 1.2);
    smoke.def.sizeJitter = 0.3;
    smoke.def.velocityJitter = 0.1;
    scene.sources.push_back(smoke);

    // One octave: the step bench's forces, so the editor plays what keyswarm_bench step measures.
    scene.forces.push_back(turbulence(kFirstForceId, 1.0, 2.0, 1));
    scene.forces.push_back(drag(kFirstForceId + 1, 0.8));

    Shape target;
    target.id = kShapeId;
    target.name = "ring";
    target.polygons = ring(0.0, 0.0, 0.8, 0.5, 128);
    scene.shapes.push_back(target);

    Keyframe gather = keyframe(kTemplateFormKeyframe, "gather into the ring", sim::KeyframeKind::Position, 12, 60);
    gather.target.kind = TargetKind::Shape;
    gather.target.shape = kShapeId;
    gather.target.sampling = geometry::SamplingMethod::UniformRandom;
    // The paper's random assignment: least travel at a million is tens of seconds at activation.
    gather.target.assignment = geometry::AssignmentMethod::Random;
    gather.weight.function = sim::WeightFunction::EaseInOut;
    gather.hold.durationFrames = 36;
    gather.hold.stiffness = 40.0;
    gather.hold.jitter = 0.01;
    gather.release.kick = sim::Vec3(0.0, 0.05, 0.0);
    gather.release.kickJitter = 0.15;
    scene.keyframes.push_back(gather);
    return scene;
}

} // namespace ks::doc
