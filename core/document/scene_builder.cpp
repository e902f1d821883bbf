#include "document/scene_builder.h"

#include "document/document_error.h"
#include "document/fields/field_json.h"
#include "document/fields/force_fields.h"
#include "document/fields/keyframe_fields.h"
#include "document/fields/obstacle_fields.h"
#include "document/fields/shape_fields.h"
#include "document/fields/source_fields.h"
#include "document/json_reading.h"
#include "document/scene_format.h"
#include "document/soundtrack.h"
#include "geometry/extrusion.h"
#include "geometry/mesh.h"
#include "geometry/mesh_sampling.h"
#include "geometry/path_booleans.h"
#include "geometry/sampling.h"
#include "geometry/shape_error.h"
#include "geometry/shape_fit.h"
#include "geometry/ring_simplification.h"
#include "geometry/shape_validation.h"
#include "importers/image_targets.h"
#include "importers/import_error.h"
#include "importers/painter_path_shape.h"
#include "importers/svg_colors.h"
#include "importers/svg_shape.h"
#include "importers/text_shape.h"
#include "base/rng.h"
#include "sim/world.h"

#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QTemporaryFile>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

namespace ks::doc {

namespace {

QString L(const char* s)
{
    return QString::fromLatin1(s);
}

QString shapePath(std::size_t i)
{
    return pathAt(L(root_keys::kShapes), static_cast<qsizetype>(i));
}

/// The file an asset names, resolved against baseDir; DocumentError at `path` when it is missing.
QString resolveAssetFile(const Asset& asset, const QDir& baseDir, const QString& path)
{
    const QString resolved = QFileInfo(asset.file).isAbsolute() ? asset.file : baseDir.filePath(asset.file);
    if (!QFileInfo(resolved).isFile())
        throw DocumentError(path, QStringLiteral("%1: no such file (looked for %2)").arg(asset.file, resolved));
    return resolved;
}

struct PlacementTransform
{
    geometry::FitTransform fit;
    double scale = 1.0;
    double cosA = 1.0, sinA = 0.0;
    double dx = 0.0, dy = 0.0;

    geometry::Point apply(const geometry::Point& p) const
    {
        const geometry::Point q = fit.apply(p) * scale;
        return {cosA * q.x() - sinA * q.y() + dx, sinA * q.x() + cosA * q.y() + dy};
    }

    /// A raster's import-to-pixel mapping made a scene-to-pixel one (apply's inverse first).
    std::array<double, 6> pixelMapping(const std::array<double, 6>& importToPixel) const
    {
        // Scene q -> import p = (R^T (q - d) / s - fit.offset) / fit.scale = M q + c.
        const double k = 1.0 / (scale * fit.scale);
        const double m00 = cosA * k, m01 = sinA * k, m10 = -sinA * k, m11 = cosA * k;
        const double c0 = -(m00 * dx + m01 * dy) - fit.offset.x() / fit.scale;
        const double c1 = -(m10 * dx + m11 * dy) - fit.offset.y() / fit.scale;
        const auto& a = importToPixel;
        return {a[0] * m00 + a[1] * m10, a[0] * m01 + a[1] * m11, a[0] * c0 + a[1] * c1 + a[2],
                a[3] * m00 + a[4] * m10, a[3] * m01 + a[4] * m11, a[3] * c0 + a[4] * c1 + a[5]};
    }
};

/// The largest depth an extrusion may have, in multiples of the shape's longer side.
constexpr double kMaxDepthRatio = 100.0;
/// The smallest: a thinner solid is a flat shape drawn at great cost (1e-14 of the side took 14 s
/// and 5 GB for 3 frames; 1e-15 ran out of memory), docs/file-format.md "Limits and what they cost".
constexpr double kMinDepthRatio = 1e-4;

/// Some position keyframe forms shape `id` (its particles are sampled on it).
bool isTarget(const Scene& scene, std::uint32_t id)
{
    return std::any_of(scene.keyframes.begin(), scene.keyframes.end(), [&](const Keyframe& k) {
        return k.kind == sim::KeyframeKind::Position && k.target.kind == TargetKind::Shape && k.target.shape == id;
    });
}

/// Some position keyframe takes its particles' colours from shape `id`'s rendering.
bool coloursWanted(const Scene& scene, std::uint32_t id)
{
    return std::any_of(scene.keyframes.begin(), scene.keyframes.end(), [&](const Keyframe& k) {
        return keyframe_fields::targetColorsFromShape.appliesTo(k) && k.target.colorsFromShape && k.target.shape == id;
    });
}

PlacementTransform placementOf(const Placement& p, const geometry::Bounds& content, const QString& path)
{
    PlacementTransform t;
    if (p.fit) {
        try {
            t.fit = geometry::fitTransform(content, *p.fit, p.fitMargin);
        } catch (const geometry::ShapeError& e) {
            throw DocumentError(pathOf(path, shape_fields::fit.info), QString::fromStdString(e.what()));
        }
    }
    t.scale = p.scale;
    const double a = p.rotationDegrees * std::numbers::pi / 180.0;
    t.cosA = std::cos(a);
    t.sinA = std::sin(a);
    t.dx = p.offsetX;
    t.dy = p.offsetY;
    return t;
}

void transformShape(geometry::Shape& shape, const PlacementTransform& t)
{
    for (auto& part : shape.parts) {
        for (auto& q : part.outer.points)
            q = t.apply(q);
        for (auto& hole : part.holes)
            for (auto& q : hole.points)
                q = t.apply(q);
    }
}

/// Turns, fits, scales and moves a mesh as MeshOrigin and Placement say; the shape is the
/// rectangle of its placed xy bounds.
void placeMesh(geometry::Mesh& mesh, const Shape& s, const QString& path, geometry::Shape& outline)
{
    const auto [lo0, hi0] = geometry::meshBounds(mesh);
    const geometry::Point3 c = 0.5 * (lo0 + hi0);
    const double ax = s.mesh.rotationXDegrees * std::numbers::pi / 180.0;
    const double ay = s.mesh.rotationYDegrees * std::numbers::pi / 180.0;
    const double cx = std::cos(ax), sx = std::sin(ax), cy = std::cos(ay), sy = std::sin(ay);
    for (auto& v : mesh.vertices) {
        const geometry::Point3 q = v - c;
        const geometry::Point3 r(q.x(), cx * q.y() - sx * q.z(), sx * q.y() + cx * q.z());
        v = c + geometry::Point3(cy * r.x() + sy * r.z(), r.y(), -sy * r.x() + cy * r.z());
    }
    const auto [lo, hi] = geometry::meshBounds(mesh);
    geometry::Bounds content;
    content.min = lo.head<2>();
    content.max = hi.head<2>();
    content.empty = false;
    const PlacementTransform t = placementOf(s.placement, content, path);
    const double zScale = t.fit.scale * t.scale;
    const double zCentre = s.placement.fit ? 0.5 * (lo.z() + hi.z()) : 0.0;
    for (auto& v : mesh.vertices) {
        const geometry::Point q = t.apply(v.head<2>());
        v = geometry::Point3(q.x(), q.y(), (v.z() - zCentre) * zScale + s.mesh.offsetZ);
    }
    const auto [plo, phi] = geometry::meshBounds(mesh);
    geometry::PolygonWithHoles box;
    box.outer.points = {{plo.x(), plo.y()}, {phi.x(), plo.y()}, {phi.x(), phi.y()}, {plo.x(), phi.y()}};
    outline.parts = {box};
}

importers::ImageTargetDef imageDef(const Shape& s, const QDir& baseDir, const QString& path)
{
    importers::ImageTargetDef def;
    if (s.asset.embedded())
        def.data = s.asset.data;
    else
        def.file = resolveAssetFile(s.asset, baseDir, pathOf(path, shape_fields::imageFile.info));
    def.channel = s.image.channel == ImageChannel::Alpha ? importers::ImageChannel::Alpha
        : s.image.channel == ImageChannel::Luminance    ? importers::ImageChannel::Luminance
                                                        : importers::ImageChannel::Darkness;
    def.threshold = s.image.threshold;
    def.stride = s.image.stride;
    def.count = static_cast<std::size_t>(s.image.count);
    def.seed = s.image.seed;
    return def;
}

/// Maps the engine's field names onto the document's (the sim speaks steps, the document frames).
QString documentPath(const std::string& simField)
{
    QString f = QString::fromStdString(simField);
    static const std::pair<const char*, const char*> kRenames[] = {
        {"grid.", "settings."},
        {".hold.duration", ".hold.durationFrames"},
        {".snapshotStep", ".snapshotFrame"},
        {".startStep", ".startFrame"},
        {".windowStart", ".startFrame"},
        {".windowEnd", ".endFrame"},
        {".attributes.particleColors", ".attributes.colorsFromImage"},
        {".target.morphSource", ".target.morphFrom"},
        {".target.mesh", ".target.shape"},
        {".target.shapeColors", ".target.colorsFromShape"},
    };
    for (const auto& [from, to] : kRenames) {
        const QString fromS = L(from);
        const qsizetype at = f.indexOf(fromS);
        if (at >= 0 && (at + fromS.size() == f.size() || f[at + fromS.size()] == QLatin1Char('.')
                        || f[at + fromS.size()] == QLatin1Char('[') || fromS.endsWith(QLatin1Char('.'))))
            f.replace(at, fromS.size(), L(to));
    }
    // The engine names a Shape target's geometry "target.shape.parts[..]"; the document's shape
    // is a reference, so the reference is the place to point at.
    static const QRegularExpression kShapeGeometry(
        QStringLiteral("(\\.target\\.shape|\\.target\\.morphFrom|\\.areas\\[\\d+\\]\\.shape)\\..*$"));
    f.replace(kShapeGeometry, QStringLiteral("\\1"));
    // A density area's volume: its mesh is the shape it references, its sizes are the area's own.
    static const QRegularExpression kAreaMesh(QStringLiteral("(\\.areas\\[\\d+\\])\\.volume\\.mesh.*$"));
    f.replace(kAreaMesh, QStringLiteral("\\1.shape"));
    static const QRegularExpression kAreaVolume(QStringLiteral("(\\.areas\\[\\d+\\])\\.volume\\."));
    f.replace(kAreaVolume, QStringLiteral("\\1."));
    static const QRegularExpression kAreaVolumeEnd(QStringLiteral("(\\.areas\\[\\d+\\])\\.volume$"));
    f.replace(kAreaVolumeEnd, QStringLiteral("\\1"));
    static const QRegularExpression kHalfExtent(QStringLiteral("\\.halfExtents\\.[xyz]$"));
    f.replace(kHalfExtent, QStringLiteral(".halfExtents"));
    // An obstacle's polygon or mesh comes from the shape it references.
    static const QRegularExpression kObstacleShape(QStringLiteral("^(obstacles\\[\\d+\\])\\.(shape|mesh)(\\..*)?$"));
    f.replace(kObstacleShape, QStringLiteral("\\1.fromShape"));
    return f;
}

class Builder
{
public:
    Builder(const Scene& scene, const QDir& baseDir)
        : m_scene(scene), m_baseDir(baseDir), m_soundtrack(scene.settings, baseDir)
    {
        m_grid.fps = scene.settings.fps;
        m_grid.substeps = scene.settings.substeps;
    }

    std::int64_t step(double frame, const QString& path) const
    {
        checkFrame(frame, path, m_grid.substeps);
        const auto s = m_grid.stepOfFrame(frame);
        if (!s)
            throw DocumentError(path, L("is off the step grid"));
        return *s;
    }

    const ResolvedShape& shape(std::uint32_t id, const QString& refPath)
    {
        for (std::size_t i = 0; i < m_scene.shapes.size(); ++i) {
            if (m_scene.shapes[i].id != id)
                continue;
            auto it = m_resolved.find(id);
            if (it == m_resolved.end())
                it = m_resolved.emplace(id, resolveShape(m_scene, i, m_baseDir)).first;
            return it->second;
        }
        throw DocumentError(refPath, QStringLiteral("names no shape (%1)").arg(id));
    }

    /// What the importers left out of the shapes build() imported, one line each, named by the
    /// shape's file (or its name when the asset is embedded), in shape id order.
    QStringList notes() const
    {
        QStringList out;
        for (const auto& [id, resolved] : m_resolved) {
            if (resolved.notes.isEmpty())
                continue;
            QString name;
            for (const Shape& s : m_scene.shapes)
                if (s.id == id)
                    name = s.asset.embedded() || s.asset.file.isEmpty() ? QString::fromStdString(s.name)
                                                                         : QFileInfo(s.asset.file).fileName();
            for (const QString& note : resolved.notes)
                out << name + QStringLiteral(": ") + note;
        }
        return out;
    }

    /// A shape used as an area in the plane: not a mesh.
    const ResolvedShape& planarShape(std::uint32_t id, const QString& refPath)
    {
        const ResolvedShape& r = shape(id, refPath);
        if (r.mesh)
            throw DocumentError(refPath, QStringLiteral("shape %1 is a mesh; only a position keyframe's target can be a mesh").arg(id));
        return r;
    }

    /// A mesh shape that bounds a volume (a density area's or an obstacle's solid).
    const geometry::Mesh& closedMesh(std::uint32_t id, const QString& refPath)
    {
        const ResolvedShape& r = shape(id, refPath);
        if (!r.mesh)
            throw DocumentError(refPath, QStringLiteral("shape %1 is not a mesh").arg(id));
        if (!r.mesh->closed)
            throw DocumentError(refPath, QStringLiteral("shape %1 is an open mesh (it has border edges), so it has no inside").arg(id));
        return *r.mesh;
    }

    const ResolvedShape& imageShape(std::uint32_t id, const QString& refPath)
    {
        const ResolvedShape& r = shape(id, refPath);
        if (r.pixels.empty())
            throw DocumentError(refPath, QStringLiteral("shape %1 is not an image").arg(id));
        return r;
    }

    sim::SceneDef build()
    {
        const Settings& st = m_scene.settings;
        sim::SceneDef def;
        def.grid = m_grid;
        def.seed = st.seed;
        for (std::size_t i = 0; i < m_scene.sources.size(); ++i)
            def.sources.push_back(source(m_scene.sources[i], pathAt(L(root_keys::kSources), static_cast<qsizetype>(i))));
        for (std::size_t i = 0; i < m_scene.forces.size(); ++i) {
            const Force& f = m_scene.forces[i];
            const QString p = pathAt(L(root_keys::kForces), static_cast<qsizetype>(i));
            sim::ForceDef d = f.def;
            d.windowStart = step(f.startFrame, pathOf(p, force_fields::startFrame.info));
            d.windowEnd = f.endFrame ? step(*f.endFrame, pathOf(p, force_fields::endFrame.info)) : sim::kForever;
            // Animated fields (issue 25): key times from frames to steps.
            for (const auto& [key, animation] : f.animations) {
                sim::ForceAnimation a;
                if (key == force_fields::strength.info.key)
                    a.param = sim::ForceParam::Strength;
                else if (key == force_fields::direction.info.key)
                    a.param = sim::ForceParam::Direction;
                else if (key == force_fields::falloff.info.key)
                    a.param = sim::ForceParam::Falloff;
                else if (key == force_fields::frequency.info.key)
                    a.param = sim::ForceParam::Frequency;
                else if (key == force_fields::speed.info.key)
                    a.param = sim::ForceParam::Speed;
                else if (key == force_fields::regionCenter.info.key)
                    a.param = sim::ForceParam::RegionCenter;
                else if (key == force_fields::regionRadius.info.key)
                    a.param = sim::ForceParam::RegionRadius;
                else if (key == force_fields::regionHalfExtents.info.key)
                    a.param = sim::ForceParam::RegionHalfExtents;
                else
                    throw DocumentError(pathOf(p, QString::fromStdString(key)), QStringLiteral("cannot be animated"));
                a.curve = m_soundtrack.resolve(animation, pathOf(p, QString::fromStdString(key)))
                              .scaledTime(static_cast<double>(st.substeps));
                d.animations.push_back(std::move(a));
            }
            def.forces.push_back(std::move(d));
        }
        for (std::size_t i = 0; i < m_scene.keyframes.size(); ++i)
            def.keyframes.push_back(keyframe(m_scene.keyframes[i], pathAt(L(root_keys::kKeyframes), static_cast<qsizetype>(i))));
        for (std::size_t i = 0; i < m_scene.obstacles.size(); ++i)
            def.obstacles.push_back(obstacle(m_scene.obstacles[i], pathAt(L(root_keys::kObstacles), static_cast<qsizetype>(i))));
        return def;
    }

private:
    sim::SourceDef source(const Source& s, const QString& p)
    {
        sim::SourceDef d = s.def;
        d.startStep = step(s.startFrame, pathOf(p, source_fields::startFrame.info));
        // Animated fields (issue 25): key times from frames to steps.
        for (const auto& [key, animation] : s.animations) {
            sim::SourceAnimation a;
            if (key == source_fields::rate.info.key)
                a.param = sim::SourceParam::Rate;
            else if (key == source_fields::velocity.info.key)
                a.param = sim::SourceParam::Velocity;
            else if (key == source_fields::color.info.key)
                a.param = sim::SourceParam::Color;
            else if (key == source_fields::size.info.key)
                a.param = sim::SourceParam::Size;
            else if (key == source_fields::colorJitter.info.key)
                a.param = sim::SourceParam::ColorJitter;
            else if (key == source_fields::sizeJitter.info.key)
                a.param = sim::SourceParam::SizeJitter;
            else if (key == source_fields::velocityJitter.info.key)
                a.param = sim::SourceParam::VelocityJitter;
            else if (key == source_fields::positionJitter.info.key)
                a.param = sim::SourceParam::PositionJitter;
            else
                throw DocumentError(pathOf(p, QString::fromStdString(key)), QStringLiteral("cannot be animated"));
            a.curve = m_soundtrack.resolve(animation, pathOf(p, QString::fromStdString(key)))
                          .scaledTime(static_cast<double>(m_scene.settings.substeps));
            d.animations.push_back(std::move(a));
        }
        if (!s.fromShape)
            return d;
        const ResolvedShape& r = planarShape(*s.fromShape, pathOf(p, source_fields::fromShape.info));
        d.shape = sim::SourceShape::Points;
        d.points.clear();
        d.pointColors.clear();
        if (!r.pixels.empty()) {
            for (std::size_t k = 0; k < r.pixels.size(); ++k) {
                d.points.emplace_back(r.pixels[k].x(), r.pixels[k].y(), d.center.z());
                const auto& c = r.colours[k];
                d.pointColors.emplace_back(c[0], c[1], c[2], c[3]);
            }
            return d;
        }
        try {
            const geometry::ShapeSampler sampler(r.shape);
            const auto pts = sampler.sample(static_cast<std::size_t>(d.count), geometry::SamplingMethod::BlueNoise,
                                            sim::mix64(m_scene.settings.seed ^ (0x5eedULL + d.id)));
            for (const auto& q : pts)
                d.points.emplace_back(q.x(), q.y(), d.center.z());
        } catch (const geometry::ShapeError& e) {
            throw DocumentError(pathOf(p, source_fields::fromShape.info), QString::fromStdString(e.what()));
        }
        return d;
    }

    sim::ObstacleDef obstacle(const Obstacle& o, const QString& p)
    {
        sim::ObstacleDef d = o.def;
        d.shape = {};
        d.mesh = {};
        if (d.kind == sim::ObstacleKind::Polygon) {
            if (!o.fromShape)
                throw DocumentError(pathOf(p, obstacle_fields::fromShape.info), L("is missing (a polygon obstacle needs a shape)"));
            d.shape = planarShape(*o.fromShape, pathOf(p, obstacle_fields::fromShape.info)).shape;
        }
        if (d.kind == sim::ObstacleKind::Mesh) {
            const QString at = pathOf(p, obstacle_fields::fromShape.info);
            if (!o.fromShape)
                throw DocumentError(at, L("is missing (a mesh obstacle needs a mesh shape)"));
            d.mesh = closedMesh(*o.fromShape, at);
        }
        return d;
    }

    sim::KeyframeDef keyframe(const Keyframe& k, const QString& p)
    {
        sim::KeyframeDef d;
        d.id = k.id;
        d.name = k.name;
        d.kind = k.kind;
        d.enabled = k.enabled;
        d.activation = step(k.activation, pathOf(p, keyframe_fields::activation.info));
        d.arrival = step(k.arrival, pathOf(p, keyframe_fields::arrival.info));
        d.weight = k.weight;
        d.rMin = k.rMin;
        d.arriveAtRest = k.arriveAtRest;
        d.selection = k.selection;
        d.hold.duration = step(k.hold.durationFrames, pathOf(p, keyframe_fields::holdDuration.info));
        d.hold.stiffness = k.hold.stiffness;
        d.hold.jitter = k.hold.jitter;
        d.release = k.release;
        d.attributes = k.attributes;
        // Animated attribute targets (issue 25): key times from frames to steps.
        for (const auto& [key, animation] : k.animations) {
            const QString where = pathOf(p, QString::fromStdString(key));
            sim::AttributeAnimation a;
            if (key == keyframe_fields::attrColor.info.key)
                a.param = sim::AttributeParam::Color;
            else if (key == keyframe_fields::attrOpacity.info.key)
                a.param = sim::AttributeParam::Opacity;
            else if (key == keyframe_fields::attrSize.info.key)
                a.param = sim::AttributeParam::Size;
            else if (key == keyframe_fields::attrVelocity.info.key)
                a.param = sim::AttributeParam::Velocity;
            else
                throw DocumentError(where, QStringLiteral("cannot be animated"));
            a.curve = m_soundtrack.resolve(animation, where).scaledTime(static_cast<double>(m_scene.settings.substeps));
            d.attributes.animations.push_back(std::move(a));
        }
        d.plausibility = k.plausibility;
        if (k.kind == sim::KeyframeKind::Attribute && k.colorsFromImage) {
            const ResolvedShape& r = imageShape(*k.colorsFromImage, pathOf(p, keyframe_fields::colorsFromImage.info));
            d.attributes.particleColors.clear();
            for (const auto& c : r.colours)
                d.attributes.particleColors.emplace_back(c[0], c[1], c[2], c[3]);
        }
        if (k.kind == sim::KeyframeKind::Density) {
            for (std::size_t a = 0; a < k.density.areas.size(); ++a) {
                const DensityArea& area = k.density.areas[a];
                const QString ap = pathAt(pathOf(p, keyframe_fields::densityAreas.info), static_cast<qsizetype>(a));
                sim::DensityAreaDef ad;
                ad.z = area.z;
                if (area.kind == AreaKind::Box || area.kind == AreaKind::Sphere) {
                    geometry::VolumeDef v;
                    v.kind = area.kind == AreaKind::Box ? geometry::VolumeKind::Box : geometry::VolumeKind::Sphere;
                    v.center = area.center;
                    v.halfExtents = area.halfExtents;
                    v.radius = area.radius;
                    ad.volume = std::move(v);
                } else if (const QString sp = pathOf(ap, keyframe_fields::areaShape.info); shape(area.shape, sp).mesh) {
                    geometry::VolumeDef v;
                    v.kind = geometry::VolumeKind::Mesh;
                    v.mesh = closedMesh(area.shape, sp);
                    ad.volume = std::move(v);
                } else {
                    ad.shape = planarShape(area.shape, sp).shape;
                }
                ad.count = area.count;
                ad.fraction = area.fraction;
                d.density.areas.push_back(std::move(ad));
            }
            d.density.method = k.density.method;
            d.density.maxDepth = k.density.maxDepth;
        }
        if (k.kind != sim::KeyframeKind::Position)
            return d;
        const Target& t = k.target;
        d.target.pairing = t.pairing;
        d.target.z = t.z;
        d.target.sampling = t.sampling;
        d.target.assignment = t.assignment;
        switch (t.kind) {
        case TargetKind::Points:
            d.target.kind = sim::TargetKind::Points;
            d.target.points = t.points;
            d.target.colors = t.colors;
            break;
        case TargetKind::Snapshot:
            d.target.kind = sim::TargetKind::Snapshot;
            d.target.snapshotStep = step(t.snapshotFrame, pathOf(p, keyframe_fields::targetSnapshotFrame.info));
            break;
        case TargetKind::Shape: {
            const ResolvedShape& r = shape(t.shape, pathOf(p, keyframe_fields::targetShape.info));
            if (t.colorsFromShape) {
                if (!r.colors)
                    throw DocumentError(pathOf(p, keyframe_fields::targetColorsFromShape.info),
                                        QStringLiteral("shape %1 is not an SVG; only an SVG carries its own colours").arg(t.shape));
                d.target.shapeColors = *r.colors;
            }
            if (r.extrusion) {
                if (t.morphFrom)
                    throw DocumentError(pathOf(p, keyframe_fields::targetMorphFrom.info),
                                        L("cannot morph onto an extruded shape (its depth is not 0)"));
                d.target.kind = sim::TargetKind::Mesh;
                d.target.mesh = *r.extrusion;
                for (auto& v : d.target.mesh.vertices)
                    v.z() += t.z;
                d.target.fill = r.extrusionFill;
                break;
            }
            if (r.mesh) {
                if (t.morphFrom)
                    throw DocumentError(pathOf(p, keyframe_fields::targetMorphFrom.info), L("cannot morph onto a mesh"));
                d.target.kind = sim::TargetKind::Mesh;
                d.target.mesh = *r.mesh;
                d.target.fill = r.fill;
                break;
            }
            d.target.kind = sim::TargetKind::Shape;
            d.target.shape = r.shape;
            if (t.morphFrom)
                d.target.morphSource = planarShape(*t.morphFrom, pathOf(p, keyframe_fields::targetMorphFrom.info)).shape;
            d.target.morph = t.morph;
            break;
        }
        case TargetKind::Image: {
            const ResolvedShape& r = imageShape(t.shape, pathOf(p, keyframe_fields::targetShape.info));
            d.target.kind = sim::TargetKind::Points;
            for (std::size_t c = 0; c < r.pixels.size(); ++c) {
                d.target.points.emplace_back(r.pixels[c].x(), r.pixels[c].y(), t.z);
                d.target.colors.emplace_back(r.colours[c][0], r.colours[c][1], r.colours[c][2], r.colours[c][3]);
            }
            break;
        }
        }
        return d;
    }

    const Scene& m_scene;
    QDir m_baseDir;
    Soundtrack m_soundtrack; ///< decoded and analysed once, when a driven field needs it
    sim::TimeGrid m_grid;
    std::map<std::uint32_t, ResolvedShape> m_resolved;
};

} // namespace

namespace {

/// What a text shape asks the importer for; an embedded font is written to `fontTemp` (the platform
/// font database loads files), which must outlive the import.
importers::TextDef textDefOf(const Shape& s, const QString& p, const QDir& baseDir, QTemporaryFile& fontTemp)
{
    importers::TextDef def;
    def.text = s.text.text;
    def.fontFamily = s.text.fontFamily;
    def.pixelSize = s.text.pixelSize;
    def.weight = s.text.weight;
    def.italic = s.text.italic;
    if (s.text.fontFile.embedded()) {
        if (!fontTemp.open() || fontTemp.write(s.text.fontFile.data) != s.text.fontFile.data.size())
            throw DocumentError(pathOf(p, shape_fields::fontData.info), L("cannot write the embedded font to a temporary file"));
        fontTemp.close();
        def.fontFile = fontTemp.fileName();
    } else if (!s.text.fontFile.file.isEmpty()) {
        def.fontFile = resolveAssetFile(s.text.fontFile, baseDir, pathOf(p, shape_fields::fontFile.info));
    }
    return def;
}

} // namespace

ResolvedShape resolveShape(const Scene& scene, std::size_t shapeIndex, const QDir& baseDir)
{
    const Shape& s = scene.shapes.at(shapeIndex);
    const QString p = shapePath(shapeIndex);
    ResolvedShape out;
    QString where = p; // where import errors are reported
    try {
        switch (s.origin) {
        case ShapeOrigin::Drawn:
            where = pathOf(p, shape_fields::paths.info);
            out.shape = geometry::fillOf(s.paths);
            break;
        case ShapeOrigin::Text: {
            where = groupPathOf(p, shape_fields::text.info);
            QTemporaryFile fontTemp;
            out.shape = importers::textShape(textDefOf(s, p, baseDir, fontTemp));
            break;
        }
        case ShapeOrigin::Svg: {
            where = groupPathOf(p, shape_fields::svgFile.info);
            importers::SvgDef def;
            if (s.asset.embedded())
                def.data = s.asset.data;
            else
                def.file = resolveAssetFile(s.asset, baseDir, pathOf(p, shape_fields::svgFile.info));
            def.outlineStrokes = s.outlineStrokes;
            def.minOpacity = s.svgMinOpacity;
            importers::SvgImport imported = importers::svgImport(def);
            out.shape = std::move(imported.shape);
            out.notes = std::move(imported.notes);
            if (coloursWanted(scene, s.id))
                out.colors = importers::svgColorRaster(def);
            break;
        }
        case ShapeOrigin::Mesh: {
            where = groupPathOf(p, shape_fields::meshFile.info);
            QByteArray bytes = s.asset.data;
            QString format = s.mesh.format;
            if (!s.asset.embedded()) {
                // Through QFile, so meshes in Qt resources (the bundled examples) read too.
                QFile file(resolveAssetFile(s.asset, baseDir, pathOf(p, shape_fields::meshFile.info)));
                if (file.size() > static_cast<qint64>(geometry::kMaxMeshFileBytes))
                    throw geometry::ShapeError(QStringLiteral("%1: mesh file is %2 bytes, more than the limit of %3 bytes (%4 MB)")
                                                   .arg(s.asset.file).arg(file.size()).arg(geometry::kMaxMeshFileBytes)
                                                   .arg(geometry::kMaxMeshFileBytes >> 20)
                                                   .toStdString());
                if (!file.open(QIODevice::ReadOnly))
                    throw geometry::ShapeError(QStringLiteral("%1: cannot open (%2)").arg(s.asset.file, file.errorString()).toStdString());
                bytes = file.readAll();
                format = QFileInfo(s.asset.file).suffix();
            }
            geometry::Mesh mesh = geometry::readMesh(
                std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())), format.toStdString());
            if (s.mesh.fill == geometry::MeshFill::Volume && !mesh.closed)
                throw geometry::ShapeError("mesh is open (it has border edges), so it has no volume to fill; use the surface fill");
            placeMesh(mesh, s, p, out.shape);
            // Found here, before frame 0, not at the keyframe mid-render (issue 29).
            if (isTarget(scene, s.id))
                geometry::MeshSampler::check(mesh, s.mesh.fill);
            out.mesh = std::move(mesh);
            out.fill = s.mesh.fill;
            return out;
        }
        case ShapeOrigin::Image: {
            where = groupPathOf(p, shape_fields::imageFile.info);
            const importers::ImageTargetDef def = imageDef(s, baseDir, p);
            out.shape = importers::imageShape(def);
            const importers::ImageTargets targets = importers::imageTargets(def);
            out.pixels = targets.positions;
            out.colours = targets.colours;
            break;
        }
        }
    } catch (const importers::ImportError& e) {
        throw DocumentError(where, QString::fromStdString(e.what()));
    } catch (const geometry::ShapeError& e) {
        throw DocumentError(where, QString::fromStdString(e.what()));
    }
    // Detail no particle count could show costs sampling, morphs and obstacle tests for nothing.
    out.shape = geometry::simplifiedForSampling(out.shape);

    // Images are placed by their pixel rectangle's content bounds like any other shape, so the
    // pixels and the contour stay in the same frame.
    geometry::Bounds content = geometry::bounds(out.shape);
    for (const auto& q : out.pixels) {
        content.min = content.empty ? q : content.min.cwiseMin(q);
        content.max = content.empty ? q : content.max.cwiseMax(q);
        content.empty = false;
    }
    const PlacementTransform t = placementOf(s.placement, content, p);
    transformShape(out.shape, t);
    // apply(q) = R (scale (fit.scale q + fit.offset)) + d.
    const double k = t.scale * t.fit.scale;
    const geometry::Point o = t.apply({0.0, 0.0});
    out.toScene = {t.cosA * k, -t.sinA * k, o.x(), t.sinA * k, t.cosA * k, o.y()};
    for (auto& q : out.pixels)
        q = t.apply(q);
    if (out.colors)
        out.colors->toPixel = t.pixelMapping(out.colors->toPixel);
    if (shape_fields::extrusionDepth.appliesTo(s) && s.extrusion.depth > 0.0) {
        const QString depthPath = pathOf(p, shape_fields::extrusionDepth.info);
        const geometry::Bounds b = geometry::bounds(out.shape);
        const double size = std::max(b.max.x() - b.min.x(), b.max.y() - b.min.y());
        if (!(s.extrusion.depth <= kMaxDepthRatio * size))
            throw DocumentError(depthPath, QStringLiteral("is %1, more than %2 times the shape's size (%3)")
                                               .arg(s.extrusion.depth).arg(kMaxDepthRatio).arg(size));
        if (!(s.extrusion.depth >= kMinDepthRatio * size))
            throw DocumentError(depthPath, QStringLiteral("is %1, less than %2 of the shape's size (%3); "
                                                          "use no extrusion (depth 0) for a flat shape")
                                               .arg(s.extrusion.depth).arg(kMinDepthRatio).arg(size));
        try {
            out.extrusion = geometry::extrude(out.shape, s.extrusion.depth);
            if (isTarget(scene, s.id))
                geometry::MeshSampler::check(*out.extrusion, s.extrusion.fill);
        } catch (const geometry::ShapeError& e) {
            throw DocumentError(depthPath, QString::fromStdString(e.what()));
        }
        out.extrusionFill = s.extrusion.fill;
    }
    return out;
}

sim::SceneDef toSceneDef(const Scene& scene, const QDir& baseDir, QStringList* notes)
{
    Builder builder(scene, baseDir);
    sim::SceneDef def = builder.build();
    try {
        sim::World::validate(def);
    } catch (const sim::ValidationError& e) {
        const QString what = QString::fromStdString(e.what());
        const QString field = QString::fromStdString(e.field());
        const QString message = what.mid(field.size() + 2);
        throw DocumentError(documentPath(e.field()), message);
    }
    if (notes)
        *notes = builder.notes();
    return def;
}

geometry::BezierShape outlineOf(const Scene& scene, std::size_t shapeIndex, const QDir& baseDir)
{
    const ResolvedShape resolved = resolveShape(scene, shapeIndex, baseDir);
    const Shape& s = scene.shapes.at(shapeIndex);
    const geometry::Affine& m = resolved.toScene;
    switch (s.origin) {
    case ShapeOrigin::Drawn:
        return geometry::mapped(s.paths, m);
    case ShapeOrigin::Text: {
        const QString p = shapePath(shapeIndex);
        try {
            QTemporaryFile fontTemp;
            // The import frame is the glyph path's with y turned up (textShape's own flip).
            return geometry::mapped(importers::bezierShapeOf(importers::textOutline(textDefOf(s, p, baseDir, fontTemp))), m);
        } catch (const importers::ImportError& e) {
            throw DocumentError(groupPathOf(p, shape_fields::text.info), QString::fromStdString(e.what()));
        }
    }
    case ShapeOrigin::Svg: {
        const QString p = shapePath(shapeIndex);
        importers::SvgDef def;
        if (s.asset.embedded())
            def.data = s.asset.data;
        else
            def.file = resolveAssetFile(s.asset, baseDir, pathOf(p, shape_fields::svgFile.info));
        def.outlineStrokes = s.outlineStrokes;
        def.minOpacity = s.svgMinOpacity;
        try {
            // Each element under its own fill rule, united: an element that overlaps no other
            // keeps its curves (booleanOf), the rest are their exact union's corner paths.
            const importers::SvgAreas areas = importers::svgAreas(def);
            std::vector<geometry::BezierShape> elements;
            for (const QPainterPath& path : areas.paths) {
                geometry::BezierShape element = importers::bezierShapeOf(path, areas.yFlip);
                if (!element.paths.empty())
                    elements.push_back(std::move(element));
            }
            return geometry::mapped(geometry::booleanOf(geometry::BooleanOp::Union, elements), m);
        } catch (const importers::ImportError& e) {
            throw DocumentError(groupPathOf(p, shape_fields::svgFile.info), QString::fromStdString(e.what()));
        } catch (const geometry::ShapeError& e) {
            throw DocumentError(groupPathOf(p, shape_fields::svgFile.info), QString::fromStdString(e.what()));
        }
    }
    default:
        return geometry::pathsFrom(resolved.shape);
    }
}

} // namespace ks::doc
