#include "document/scene.h"

#include <algorithm>
#include <tuple>

namespace ks::doc {

namespace {

template <typename T>
T* findById(std::vector<T>& items, std::uint32_t id)
{
    for (auto& item : items)
        if (item.id == id)
            return &item;
    return nullptr;
}

template <typename T>
T* findByDefId(std::vector<T>& items, std::uint32_t id)
{
    for (auto& item : items)
        if (item.def.id == id)
            return &item;
    return nullptr;
}

bool sameRing(const geometry::Ring& a, const geometry::Ring& b)
{
    return a.points == b.points;
}

bool sameShape(const geometry::Shape& a, const geometry::Shape& b)
{
    if (a.parts.size() != b.parts.size())
        return false;
    for (std::size_t p = 0; p < a.parts.size(); ++p) {
        const auto& pa = a.parts[p];
        const auto& pb = b.parts[p];
        if (!sameRing(pa.outer, pb.outer) || pa.holes.size() != pb.holes.size())
            return false;
        for (std::size_t h = 0; h < pa.holes.size(); ++h)
            if (!sameRing(pa.holes[h], pb.holes[h]))
                return false;
    }
    return true;
}

bool sameBounds(const std::optional<geometry::Bounds>& a, const std::optional<geometry::Bounds>& b)
{
    if (a.has_value() != b.has_value())
        return false;
    return !a || (a->min == b->min && a->max == b->max && a->empty == b->empty);
}

bool sameRegion(const sim::RegionDef& a, const sim::RegionDef& b)
{
    return a == b;
}

bool sameSource(const sim::SourceDef& a, const sim::SourceDef& b)
{
    return std::tie(a.id, a.name, a.shape, a.radius, a.points, a.pointColors, a.count, a.emission, a.rate,
                    a.startStep, a.colorJitter, a.size, a.sizeJitter, a.velocityJitter, a.positionJitter)
        == std::tie(b.id, b.name, b.shape, b.radius, b.points, b.pointColors, b.count, b.emission, b.rate,
                    b.startStep, b.colorJitter, b.size, b.sizeJitter, b.velocityJitter, b.positionJitter)
        && a.center == b.center && a.halfExtents == b.halfExtents && a.color == b.color
        && a.velocity == b.velocity;
}

bool sameForce(const sim::ForceDef& a, const sim::ForceDef& b)
{
    return std::tie(a.id, a.name, a.kind, a.enabled, a.strength, a.falloff, a.linear, a.quadratic, a.frequency,
                    a.octaves, a.speed, a.seed, a.decay, a.windowStart, a.windowEnd)
        == std::tie(b.id, b.name, b.kind, b.enabled, b.strength, b.falloff, b.linear, b.quadratic, b.frequency,
                    b.octaves, b.speed, b.seed, b.decay, b.windowStart, b.windowEnd)
        && a.direction == b.direction && a.center == b.center && a.axis == b.axis && a.velocity == b.velocity
        && sameRegion(a.region, b.region);
}

bool sameSelection(const sim::SelectionDef& a, const sim::SelectionDef& b)
{
    return std::tie(a.mode, a.fraction, a.count, a.idFirst, a.idLast, a.group, a.seed)
        == std::tie(b.mode, b.fraction, b.count, b.idFirst, b.idLast, b.group, b.seed)
        && sameRegion(a.region, b.region);
}

bool sameWeight(const sim::WeightDef& a, const sim::WeightDef& b)
{
    return a.function == b.function && a.value == b.value && a.curve == b.curve;
}

bool sameAttributes(const sim::AttributeDef& a, const sim::AttributeDef& b)
{
    return a.color == b.color && a.opacity == b.opacity && a.size == b.size && a.velocity == b.velocity
        && a.particleColors == b.particleColors;
}

bool samePlausibility(const sim::PlausibilityDef& a, const sim::PlausibilityDef& b)
{
    return std::tie(a.enabled, a.window, a.cadence, a.maxAttempts, a.threshold, a.level, a.sigmaD, a.k, a.c,
                    a.viability, a.detour)
        == std::tie(b.enabled, b.window, b.cadence, b.maxAttempts, b.threshold, b.level, b.sigmaD, b.k, b.c,
                    b.viability, b.detour);
}

bool sameMorph(const geometry::MorphDef& a, const geometry::MorphDef& b)
{
    return a.samples == b.samples && a.stretchWeight == b.stretchWeight && a.bendWeight == b.bendWeight;
}

bool sameObstacle(const sim::ObstacleDef& a, const sim::ObstacleDef& b)
{
    return std::tie(a.id, a.name, a.enabled, a.kind, a.radius, a.restitution, a.friction)
        == std::tie(b.id, b.name, b.enabled, b.kind, b.radius, b.restitution, b.friction)
        && a.center == b.center && sameShape(a.shape, b.shape);
}

} // namespace

Shape* Scene::findShape(std::uint32_t id) { return findById(shapes, id); }
const Shape* Scene::findShape(std::uint32_t id) const { return findById(const_cast<std::vector<Shape>&>(shapes), id); }
Keyframe* Scene::findKeyframe(std::uint32_t id) { return findById(keyframes, id); }
const Keyframe* Scene::findKeyframe(std::uint32_t id) const
{
    return findById(const_cast<std::vector<Keyframe>&>(keyframes), id);
}
Source* Scene::findSource(std::uint32_t id) { return findByDefId(sources, id); }
const Source* Scene::findSource(std::uint32_t id) const
{
    return findByDefId(const_cast<std::vector<Source>&>(sources), id);
}
Force* Scene::findForce(std::uint32_t id) { return findByDefId(forces, id); }
const Force* Scene::findForce(std::uint32_t id) const { return findByDefId(const_cast<std::vector<Force>&>(forces), id); }
Obstacle* Scene::findObstacle(std::uint32_t id) { return findByDefId(obstacles, id); }
const Obstacle* Scene::findObstacle(std::uint32_t id) const
{
    return findByDefId(const_cast<std::vector<Obstacle>&>(obstacles), id);
}

std::uint32_t Scene::nextId() const
{
    std::uint32_t next = 1;
    for (const auto& s : sources)
        next = std::max(next, s.def.id + 1);
    for (const auto& f : forces)
        next = std::max(next, f.def.id + 1);
    for (const auto& s : shapes)
        next = std::max(next, s.id + 1);
    for (const auto& k : keyframes)
        next = std::max(next, k.id + 1);
    for (const auto& o : obstacles)
        next = std::max(next, o.def.id + 1);
    return next;
}

render::Camera cameraOf(const Settings& settings)
{
    render::Camera camera;
    camera.centerX = settings.viewCenterX;
    camera.centerY = settings.viewCenterY;
    camera.visibleHeight = settings.viewHeight;
    camera.width = settings.width;
    camera.height = settings.height;
    return camera;
}

render::RenderSettings renderSettingsOf(const Settings& settings)
{
    render::RenderSettings r;
    for (int i = 0; i < 4; ++i)
        r.background[static_cast<std::size_t>(i)] = static_cast<float>(settings.background[static_cast<std::size_t>(i)]);
    r.blend = settings.blend;
    r.softness = static_cast<float>(settings.softness);
    r.exposure = static_cast<float>(settings.exposure);
    r.sizeMultiplier = static_cast<float>(settings.sizeMultiplier);
    r.minRadiusPx = static_cast<float>(settings.minRadiusPx);
    return r;
}

bool operator==(const Placement& a, const Placement& b)
{
    return sameBounds(a.fit, b.fit) && a.fitMargin == b.fitMargin && a.scale == b.scale
        && a.rotationDegrees == b.rotationDegrees && a.offsetX == b.offsetX && a.offsetY == b.offsetY;
}

bool operator==(const Shape& a, const Shape& b)
{
    return a.id == b.id && a.name == b.name && a.origin == b.origin && sameShape(a.polygons, b.polygons)
        && a.text == b.text && a.asset == b.asset && a.outlineStrokes == b.outlineStrokes && a.image == b.image
        && a.placement == b.placement;
}

bool operator==(const Source& a, const Source& b)
{
    return sameSource(a.def, b.def) && a.startFrame == b.startFrame && a.fromShape == b.fromShape;
}

bool operator==(const Force& a, const Force& b)
{
    return sameForce(a.def, b.def) && a.startFrame == b.startFrame && a.endFrame == b.endFrame;
}

bool operator==(const Target& a, const Target& b)
{
    return a.kind == b.kind && a.points == b.points && a.colors == b.colors && a.pairing == b.pairing
        && a.snapshotFrame == b.snapshotFrame && a.shape == b.shape && a.z == b.z && a.sampling == b.sampling
        && a.assignment == b.assignment && a.morphFrom == b.morphFrom && sameMorph(a.morph, b.morph);
}

bool operator==(const Hold& a, const Hold& b)
{
    return a.durationFrames == b.durationFrames && a.stiffness == b.stiffness && a.jitter == b.jitter;
}

bool operator==(const DensityArea& a, const DensityArea& b)
{
    return a.shape == b.shape && a.z == b.z && a.count == b.count && a.fraction == b.fraction;
}

bool operator==(const Density& a, const Density& b)
{
    return a.areas == b.areas && a.method == b.method && a.maxDepth == b.maxDepth;
}

bool operator==(const Keyframe& a, const Keyframe& b)
{
    return a.id == b.id && a.name == b.name && a.kind == b.kind && a.enabled == b.enabled
        && a.activation == b.activation && a.arrival == b.arrival && sameWeight(a.weight, b.weight)
        && a.rMin == b.rMin && sameSelection(a.selection, b.selection) && a.target == b.target
        && a.hold == b.hold && a.release.kick == b.release.kick && a.release.kickJitter == b.release.kickJitter
        && sameAttributes(a.attributes, b.attributes) && a.colorsFromImage == b.colorsFromImage
        && a.density == b.density && samePlausibility(a.plausibility, b.plausibility);
}

bool operator==(const Obstacle& a, const Obstacle& b)
{
    return sameObstacle(a.def, b.def) && a.fromShape == b.fromShape;
}

bool operator==(const Scene& a, const Scene& b)
{
    return a.settings == b.settings && a.sources == b.sources && a.forces == b.forces && a.shapes == b.shapes
        && a.keyframes == b.keyframes && a.obstacles == b.obstacles && a.exportSettings == b.exportSettings;
}

} // namespace ks::doc
