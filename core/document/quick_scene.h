#pragma once

#include "document/scene.h"

#include <QString>

#include <cstdint>
#include <optional>

namespace ks::doc {

/// The target of `keyswarm quick`: exactly one of text / svgFile / imageFile / meshFile.
struct QuickTarget
{
    QString text{};
    QString fontFamily = QStringLiteral("DejaVu Sans");
    QString fontFile{}; ///< optional, overrides fontFamily
    QString svgFile{};
    QString imageFile{};
    QString meshFile{}; ///< OBJ, PLY, STL or OFF; filled by `meshFill`
    geometry::MeshFill meshFill = geometry::MeshFill::Surface;
    double depth = 0.0; ///< text and SVG: extruded this deep (scene units) when > 0
    geometry::MeshFill extrusionFill = geometry::MeshFill::Volume; ///< with depth
    /// How many particles. Unset: 12,000 for text, SVG and meshes; for an image, one particle per
    /// stride-th inside pixel with the stride chosen for about 24,000 (every pixel of a small
    /// image), so the picture reforms on a regular grid without gaps.
    std::optional<std::uint64_t> particles{};
};

/// The default smoke-to-shape scene around a target: a ball of smoke released into turbulence, a
/// boundary keyframe (an image keyframe for images) forms the target, holds, then releases. The
/// target is fitted into the view with margins, upright. Asset paths are stored as given (make
/// them absolute or relative to where the document will be saved). Throws DocumentError for a
/// bad target (none or several given, particles out of range).
Scene quickScene(const QuickTarget& target);

} // namespace ks::doc
