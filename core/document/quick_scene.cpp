#include "document/quick_scene.h"

#include "document/document_error.h"
#include "document/limits.h"
#include "importers/image_targets.h"
#include "importers/import_error.h"

#include <QImage>

#include <algorithm>
#include <cmath>

namespace ks::doc {

namespace {

constexpr std::uint32_t kSmokeId = 1;
constexpr std::uint32_t kTurbulenceId = 2;
constexpr std::uint32_t kDragId = 3;
constexpr std::uint32_t kLiftId = 4;
constexpr std::uint32_t kTargetShapeId = 5;
constexpr std::uint32_t kFormId = 6;
constexpr std::uint32_t kGatherId = 7;
constexpr std::uint32_t kDisperseId = 8;
// Free smoke is big faint sprites that add up to a cloud; formed, small bright ones that draw a
// crisp shape. Attribute keyframes blend between the two looks with the position keyframe.
constexpr double kSmokeOpacity = 0.12;
constexpr double kSmokeSize = 0.024;
constexpr std::uint64_t kDefaultParticles = 12000;
constexpr double kImageParticles = 24000.0;

// The frame shows [-1.78, 1.78] x [-1, 1]; the target fills the middle with a margin.
constexpr double kFitHalfWidth = 1.55;
constexpr double kFitHalfHeight = 0.75;
constexpr double kFitMargin = 0.05;

geometry::Bounds fitBox()
{
    geometry::Bounds box;
    box.min = geometry::Point(-kFitHalfWidth, -kFitHalfHeight);
    box.max = geometry::Point(kFitHalfWidth, kFitHalfHeight);
    box.empty = false;
    return box;
}

/// How an image target is sampled and how far apart its particles sit, in scene units.
struct ImageSampling
{
    int stride = 1;
    std::uint64_t count = 0; ///< 0: every stride-th inside pixel
    std::uint64_t particles = 0;
    double spacing = 0.0;
};

ImageSampling imageSampling(const QString& file, std::optional<std::uint64_t> particles)
{
    const QImage image = QImage(file).convertToFormat(QImage::Format_ARGB32);
    if (image.isNull())
        throw DocumentError(QStringLiteral("target.image"), QStringLiteral("%1: not a readable image").arg(file));
    std::uint64_t inside = 0; // the importer's default test: alpha >= 0.5
    for (int y = 0; y < image.height(); ++y) {
        const auto* row = reinterpret_cast<const QRgb*>(image.constScanLine(y));
        for (int x = 0; x < image.width(); ++x)
            inside += qAlpha(row[x]) >= 128 ? 1 : 0;
    }
    ImageSampling s;
    importers::ImageTargetDef def;
    def.file = file;
    def.sceneRect = fitBox();
    def.margin = kFitMargin;
    if (particles) {
        s.count = def.count = *particles;
    } else {
        s.stride = def.stride = std::max(
            1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(inside) / kImageParticles))));
    }
    try {
        const importers::ImageTargets targets = importers::imageTargets(def);
        s.particles = targets.positions.size();
        s.spacing = particles ? targets.pixelSize * std::sqrt(static_cast<double>(inside) / static_cast<double>(s.particles))
                              : targets.pixelSize * s.stride;
    } catch (const importers::ImportError& e) {
        throw DocumentError(QStringLiteral("target.image"), QString::fromStdString(e.what()));
    }
    return s;
}

} // namespace

Scene quickScene(const QuickTarget& target)
{
    const int given = int(!target.text.isEmpty()) + int(!target.svgFile.isEmpty()) + int(!target.imageFile.isEmpty())
        + int(!target.meshFile.isEmpty());
    if (given != 1)
        throw DocumentError(QStringLiteral("target"), QStringLiteral("give exactly one of text, svg, image or mesh (got %1)").arg(given));
    if (target.particles && (*target.particles < 1 || *target.particles > static_cast<std::uint64_t>(kMaxParticles)))
        throw DocumentError(QStringLiteral("particles"),
                            QStringLiteral("must be in [1, %1] (got %2)").arg(kMaxParticles).arg(*target.particles));
    const bool isImage = !target.imageFile.isEmpty();
    const ImageSampling image = isImage ? imageSampling(target.imageFile, target.particles) : ImageSampling{};
    const std::uint64_t particles = isImage ? image.particles : target.particles.value_or(kDefaultParticles);

    Scene scene;
    Settings& st = scene.settings;
    st.fps = 30;
    st.substeps = 4;
    st.durationFrames = 240;
    st.seed = 1;
    st.width = 1280;
    st.height = 720;
    st.viewHeight = 2.0; // the view is 3.56 x 2 scene units
    // A picture keeps its colours only when sprites cover rather than add up.
    st.blend = isImage ? render::BlendMode::Alpha : render::BlendMode::Additive;
    st.softness = 1.0;

    // Sprites shrink as the count grows so the formed shape stays crisp: about the spacing of
    // `particles` points over the target's area (~2 square units), scaled for soft overlap.
    // An image's particles sit on its pixel grid and must cover it edge to edge.
    const double spacing = isImage ? image.spacing : std::sqrt(2.0 / static_cast<double>(particles));
    const double sprite = std::clamp((isImage ? 0.8 : 0.55) * spacing, 0.0015, 0.02);

    Source smoke;
    smoke.def.id = kSmokeId;
    smoke.def.name = "smoke ball";
    smoke.def.shape = sim::SourceShape::Ball;
    smoke.def.center = sim::Vec3(0.0, -0.55, 0.0);
    smoke.def.radius = 0.3;
    smoke.def.count = particles;
    smoke.def.color = sim::Vec4(0.85, 0.88, 0.95, kSmokeOpacity);
    smoke.def.colorJitter = 0.05;
    smoke.def.size = kSmokeSize;
    smoke.def.sizeJitter = 0.3;
    smoke.def.velocity = sim::Vec3(0.0, 0.15, 0.0);
    smoke.def.velocityJitter = 0.05;
    scene.sources.push_back(smoke);

    Force turbulence;
    turbulence.def.id = kTurbulenceId;
    turbulence.def.name = "turbulence";
    turbulence.def.kind = sim::ForceKind::Turbulence;
    turbulence.def.strength = 1.2;
    turbulence.def.frequency = 2.0;
    turbulence.def.octaves = 3;
    turbulence.def.speed = 0.4;
    scene.forces.push_back(turbulence);

    Force drag;
    drag.def.id = kDragId;
    drag.def.name = "air drag";
    drag.def.kind = sim::ForceKind::Drag;
    drag.def.linear = 1.0;
    scene.forces.push_back(drag);

    Force lift;
    lift.def.id = kLiftId;
    lift.def.name = "buoyancy";
    lift.def.kind = sim::ForceKind::Buoyancy;
    lift.def.strength = 0.25;
    lift.def.direction = sim::Vec3(0.0, 1.0, 0.0);
    lift.def.decay = 2.0;
    scene.forces.push_back(lift);

    Shape shape;
    shape.id = kTargetShapeId;
    shape.placement.fit = fitBox();
    shape.placement.fitMargin = kFitMargin;
    Keyframe form;
    form.id = kFormId;
    form.kind = sim::KeyframeKind::Position;
    form.activation = 55; // the smoke has spread by then: least travel saves half the way
    form.arrival = 130;
    form.rMin = 0.4;
    form.hold.durationFrames = 60;
    form.hold.stiffness = 60.0;
    form.hold.jitter = 0.02;
    form.release.kick = sim::Vec3(0.0, 0.1, 0.0);
    form.release.kickJitter = 0.1;
    form.target.shape = kTargetShapeId;
    form.target.sampling = geometry::SamplingMethod::BlueNoise;
    form.target.assignment = geometry::AssignmentMethod::LeastTravel;
    if (!target.text.isEmpty()) {
        shape.name = target.text.left(64).toStdString();
        shape.origin = ShapeOrigin::Text;
        shape.text.text = target.text;
        shape.text.fontFamily = target.fontFamily;
        shape.text.fontFile.file = target.fontFile;
        form.name = "form \"" + shape.name + "\"";
        form.target.kind = TargetKind::Shape;
    } else if (!target.svgFile.isEmpty()) {
        shape.name = target.svgFile.toStdString();
        shape.origin = ShapeOrigin::Svg;
        shape.asset.file = target.svgFile;
        form.name = "form the SVG";
        form.target.kind = TargetKind::Shape;
    } else if (!target.meshFile.isEmpty()) {
        shape.name = target.meshFile.toStdString();
        shape.origin = ShapeOrigin::Mesh;
        shape.asset.file = target.meshFile;
        shape.mesh.fill = target.meshFill;
        form.name = target.meshFill == geometry::MeshFill::Volume ? "fill the mesh" : "cover the mesh";
        form.target.kind = TargetKind::Shape;
    } else {
        shape.name = target.imageFile.toStdString();
        shape.origin = ShapeOrigin::Image;
        shape.asset.file = target.imageFile;
        shape.image.channel = ImageChannel::Alpha;
        shape.image.stride = image.stride;
        shape.image.count = image.count;
        form.name = "form the image";
        form.target.kind = TargetKind::Image;
    }
    if (target.depth > 0.0) {
        shape.extrusion.depth = target.depth;
        shape.extrusion.fill = target.extrusionFill;
    }
    scene.shapes.push_back(shape);
    scene.keyframes.push_back(form);

    Keyframe gather;
    gather.id = kGatherId;
    gather.name = "gather: small bright sprites";
    gather.kind = sim::KeyframeKind::Attribute;
    gather.activation = form.activation;
    gather.arrival = form.arrival;
    gather.attributes.opacity = isImage ? 1.0 : 0.55;
    gather.attributes.size = sprite;
    scene.keyframes.push_back(gather);

    Keyframe disperse;
    disperse.id = kDisperseId;
    disperse.name = "disperse: back to soft smoke";
    disperse.kind = sim::KeyframeKind::Attribute;
    disperse.activation = form.arrival + form.hold.durationFrames;
    disperse.arrival = static_cast<double>(st.durationFrames) - 5.0;
    disperse.attributes.opacity = kSmokeOpacity;
    disperse.attributes.size = kSmokeSize;
    scene.keyframes.push_back(disperse);
    return scene;
}

} // namespace ks::doc
