#pragma once

#include "document/scene.h"
#include "item_ref.h"

#include <Eigen/Core>
#include <QDir>
#include <array>
#include <optional>

namespace ks::ui {

/// The scene box an item occupies, for View > Frame Selected: a shape's placed outline (a mesh's
/// placed 3D bounds; a flat shape at z = 0), a shape keyframe's target at its depth, a source's
/// region (or the shape it emits from). Nothing for items without a place (forces, attribute
/// keyframes) or shapes that do not resolve.
std::optional<std::array<Eigen::Vector3d, 2>> itemBounds(const doc::Scene& scene, const ItemRef& item,
                                                         const QDir& assetDir);

} // namespace ks::ui
