#include "item_bounds.h"

#include "document/document_error.h"
#include "document/scene_builder.h"
#include "geometry/mesh.h"

namespace ks::ui {

namespace {

using Box = std::array<Eigen::Vector3d, 2>;

std::optional<Box> shapeBounds(const doc::Scene& scene, std::uint32_t id, double z, const QDir& assetDir)
{
    for (std::size_t i = 0; i < scene.shapes.size(); ++i) {
        if (scene.shapes[i].id != id)
            continue;
        try {
            const doc::ResolvedShape resolved = doc::resolveShape(scene, i, assetDir);
            if (resolved.mesh) {
                const auto [lo, hi] = geometry::meshBounds(*resolved.mesh);
                return Box{lo, hi};
            }
            const geometry::Bounds b = geometry::bounds(resolved.shape);
            if (b.empty)
                return std::nullopt;
            return Box{Eigen::Vector3d(b.min.x(), b.min.y(), z), Eigen::Vector3d(b.max.x(), b.max.y(), z)};
        } catch (const doc::DocumentError&) {
            return std::nullopt; // a shape that does not resolve has no place to frame
        }
    }
    return std::nullopt;
}

} // namespace

std::optional<Box> itemBounds(const doc::Scene& scene, const ItemRef& item, const QDir& assetDir)
{
    switch (item.kind) {
    case doc::ItemKind::Shape:
        return shapeBounds(scene, item.id, 0.0, assetDir);
    case doc::ItemKind::Keyframe:
        if (const doc::Keyframe* k = scene.findKeyframe(item.id);
            k && (k->target.kind == doc::TargetKind::Shape || k->target.kind == doc::TargetKind::Image))
            return shapeBounds(scene, k->target.shape, k->target.z, assetDir);
        return std::nullopt;
    case doc::ItemKind::Source: {
        const doc::Source* s = scene.findSource(item.id);
        if (!s)
            return std::nullopt;
        if (s->fromShape)
            return shapeBounds(scene, *s->fromShape, 0.0, assetDir);
        const Eigen::Vector3d c = s->def.center;
        Eigen::Vector3d half = Eigen::Vector3d::Constant(s->def.radius);
        if (s->def.shape == sim::SourceShape::Rectangle)
            half = s->def.halfExtents;
        else if (s->def.shape == sim::SourceShape::Disk)
            half.z() = 0.0;
        else if (s->def.shape != sim::SourceShape::Ball)
            return std::nullopt;
        return Box{c - half, c + half};
    }
    default:
        return std::nullopt;
    }
}

} // namespace ks::ui
